// Kernel coarse-graining (see kernel.hpp).
#include "analysis/fields/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "engine/core/errors.hpp"

namespace gs::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

std::string KernelSpec::describe() const {
    if (type == KernelType::none) return "binning";
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s width %g cm cutoff %g cm", kernel_type_name(type), width,
                  type == KernelType::lucy ? width : cutoff);
    return buf;
}

KernelType parse_kernel_type(const std::string& name) {
    if (name == "none" || name == "binning") return KernelType::none;
    if (name == "gaussian") return KernelType::gaussian;
    if (name == "lucy") return KernelType::lucy;
    throw InputError("kernel: expected binning, gaussian or lucy, got '" + name + "'");
}

const char* kernel_type_name(KernelType t) {
    switch (t) {
    case KernelType::gaussian:
        return "gaussian";
    case KernelType::lucy:
        return "lucy";
    case KernelType::none:
        break;
    }
    return "binning";
}

double kernel_weight(const KernelSpec& k, double r) {
    switch (k.type) {
    case KernelType::gaussian: {
        if (r >= k.cutoff) return 0.0;
        const double s2 = k.width * k.width;
        const double norm =
            2.0 * std::numbers::pi * s2 * (1.0 - std::exp(-k.cutoff * k.cutoff / (2.0 * s2)));
        return std::exp(-r * r / (2.0 * s2)) / norm;
    }
    case KernelType::lucy: {
        const double h = k.width;
        if (r >= h) return 0.0;
        const double q = r / h;
        return 5.0 / (std::numbers::pi * h * h) * (1.0 + 3.0 * q) * std::pow(1.0 - q, 3);
    }
    case KernelType::none:
        break;
    }
    return 0.0;
}

Field coarse_grain(const Frames& fr, const Grid& g, const KernelSpec& k) {
    if (k.type == KernelType::none) throw InputError("coarse_grain: no kernel selected");
    const double rc = k.type == KernelType::lucy ? k.width : k.cutoff;
    const std::size_t nc = g.size();
    const double area = g.cell * g.cell;
    std::vector<double> rho(nc, 0), jx(nc, 0), jy(nc, 0), wsum(nc, 0), phi(nc, 0);
    std::vector<double> brho(nc, 0), bjx(nc, 0), bjy(nc, 0);
    // Block-mean sums, shifted by each cell's first block mean (no cancellation in the variance).
    std::vector<double> su(nc, 0), su2(nc, 0), sv(nc, 0), sv2(nc, 0), sj(nc, 0), sj2(nc, 0),
        nb(nc, 0), ku(nc, 0), kv(nc, 0), kj(nc, 0);
    long in_block = 0, pairs = 0;

    // Calls fn(cell, weight) for every node within the cutoff of (x, y).
    auto visit = [&](double x, double y, auto&& fn) {
        const int ix0 = std::max(0, static_cast<int>(std::floor((x - rc) / g.cell - 0.5)));
        const int ix1 = std::min(g.nx - 1, static_cast<int>(std::ceil((x + rc) / g.cell - 0.5)));
        const int iy0 = std::max(0, static_cast<int>(std::floor((y - rc) / g.cell - 0.5)));
        const int iy1 = std::min(g.ny - 1, static_cast<int>(std::ceil((y + rc) / g.cell - 0.5)));
        for (int iy = iy0; iy <= iy1; ++iy)
            for (int ix = ix0; ix <= ix1; ++ix) {
                const double w = kernel_weight(k, std::hypot(g.x(ix) - x, g.y(iy) - y));
                if (w > 0) fn(g.at(ix, iy), w);
            }
    };
    auto close_block = [&]() {
        for (std::size_t c = 0; c < nc; ++c) {
            if (brho[c] > 0) {
                double u = bjx[c] / brho[c], v = bjy[c] / brho[c];
                double j = bjx[c] / static_cast<double>(in_block);
                if (nb[c] == 0) {
                    ku[c] = u;
                    kv[c] = v;
                    kj[c] = j;
                }
                u -= ku[c];
                v -= kv[c];
                j -= kj[c];
                su[c] += u;
                su2[c] += u * u;
                sv[c] += v;
                sv2[c] += v * v;
                sj[c] += j;
                sj2[c] += j * j;
                nb[c] += 1;
            }
            brho[c] = bjx[c] = bjy[c] = 0;
        }
        in_block = 0;
    };

    const std::size_t n = fr.grains;
    for (std::size_t f = 0; f < fr.count(); ++f) {
        const double* p0 = fr.xy.data() + f * n * 2;
        for (std::size_t i = 0; i < n; ++i) {
            const double a = std::numbers::pi * fr.radius[i] * fr.radius[i];
            visit(p0[2 * i], p0[2 * i + 1], [&](std::size_t c, double w) { phi[c] += a * w; });
        }
        if (f + 1 == fr.count()) break;
        const double* p1 = p0 + n * 2;
        const double steps = std::max(1.0, std::round((fr.time[f + 1] - fr.time[f]) / fr.interval));
        for (std::size_t i = 0; i < n; ++i) {
            const double dx = (p1[2 * i] - p0[2 * i]) / steps;
            const double dy = (p1[2 * i + 1] - p0[2 * i + 1]) / steps;
            const double m = fr.mass[i];
            visit(p0[2 * i], p0[2 * i + 1], [&](std::size_t c, double w) {
                rho[c] += m * w;
                jx[c] += m * dx * w;
                jy[c] += m * dy * w;
                wsum[c] += w;
                brho[c] += m * w;
                bjx[c] += m * dx * w;
                bjy[c] += m * dy * w;
            });
        }
        ++pairs;
        if (++in_block == fr.block_pairs) close_block();
    }
    if (in_block > 0 && in_block * 2 >= fr.block_pairs) close_block(); // keep a near-full tail

    Field out;
    out.allocate(g);
    out.method = "kernel " + k.describe();
    const double np = static_cast<double>(std::max(1L, pairs));
    const double nf = static_cast<double>(fr.count());
    for (std::size_t c = 0; c < nc; ++c) {
        out.phi[c] = phi[c] / nf;
        out.samples[c] = wsum[c] * area;
        out.blocks[c] = nb[c];
        out.jx[c] = jx[c] / np;
        out.jy[c] = jy[c] / np;
        if (out.samples[c] >= 1e-6 && rho[c] > 0) {
            out.ux[c] = jx[c] / rho[c];
            out.uy[c] = jy[c] / rho[c];
        }
        if (nb[c] >= 2) {
            const double b = nb[c];
            auto se = [b](double s, double s2) {
                return std::sqrt(std::max(0.0, (s2 - s * s / b) / (b - 1)) / b);
            };
            out.ux_se[c] = se(su[c], su2[c]);
            out.uy_se[c] = se(sv[c], sv2[c]);
            out.jx_se[c] = se(sj[c], sj2[c]);
        } else if (out.samples[c] < 1e-6) {
            out.jx_se[c] = 0.0;
        }
    }
    return out;
}

} // namespace gs::analysis
