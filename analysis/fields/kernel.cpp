// Kernel coarse-graining (see kernel.hpp).
#include "analysis/fields/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include "engine/core/errors.hpp"

namespace gs::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

std::string KernelSpec::describe() const {
    if (type == KernelType::none) return "binning";
    char buf[200];
    if (type == KernelType::lucy) {
        if (width > 0)
            std::snprintf(buf, sizeof buf, "lucy width %g cm cutoff %g cm", width, width);
        else
            std::snprintf(buf, sizeof buf, "lucy width auto (%g cells)", kLucyAutoCells);
    } else if (width > 0) {
        if (cutoff > 0)
            std::snprintf(buf, sizeof buf, "gaussian width %g cm cutoff %g cm", width, cutoff);
        else
            std::snprintf(buf, sizeof buf, "gaussian width %g cm cutoff auto (%g widths)", width,
                          kGaussAutoCutoff);
    } else {
        std::snprintf(buf, sizeof buf, "gaussian width auto (%g cells) cutoff %s", kGaussAutoCells,
                      cutoff > 0 ? (std::to_string(cutoff) + " cm").c_str() : "auto (3 widths)");
    }
    return std::string(buf) + " (mass-weighted; binning: number-weighted)";
}

KernelSpec resolve_kernel(const KernelSpec& k, double cell) {
    KernelSpec r = k;
    if (k.type == KernelType::lucy) {
        if (!(r.width > 0)) r.width = kLucyAutoCells * cell;
        r.cutoff = r.width;
    } else if (k.type == KernelType::gaussian) {
        if (!(r.width > 0)) r.width = kGaussAutoCells * cell;
        if (!(r.cutoff > 0)) r.cutoff = kGaussAutoCutoff * r.width;
    }
    return r;
}

std::pair<double, double> node_sum_range(const KernelSpec& k0, double c) {
    const KernelSpec k = resolve_kernel(k0, c);
    const double rc = k.type == KernelType::lucy ? k.width : k.cutoff;
    const int reach = static_cast<int>(std::ceil(rc / c)) + 1;
    double lo = HUGE_VAL, hi = 0;
    const int n = 16; // points per cell edge (a 17 x 17 lattice over one cell, corners included)
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const double x = c * i / n, y = c * j / n; // node at (0, 0) and its neighbours
            double s = 0;
            for (int a = -reach; a <= reach + 1; ++a)
                for (int b = -reach; b <= reach + 1; ++b)
                    s += kernel_weight(k, std::hypot(x - a * c, y - b * c));
            lo = std::min(lo, s * c * c);
            hi = std::max(hi, s * c * c);
        }
    return {lo, hi};
}

KernelCoverage kernel_coverage(const Frames& fr, const Grid& g, const KernelSpec& k0) {
    const KernelSpec k = resolve_kernel(k0, g.cell);
    const double rc = k.type == KernelType::lucy ? k.width : k.cutoff;
    KernelCoverage out;
    out.min_support = g.cell / std::numbers::sqrt2;
    std::tie(out.node_sum_min, out.node_sum_max) = node_sum_range(k, g.cell);
    const std::size_t n = fr.grains;
    double total = 0, beyond = 0;
    for (std::size_t f = 0; f < fr.count(); ++f)
        for (std::size_t i = 0; i < n; ++i) {
            const double x = fr.xy[(f * n + i) * 2], y = fr.xy[(f * n + i) * 2 + 1];
            // The nearest node: the cell centre nearest to (x, y), clamped to the grid.
            const int ix = std::clamp(static_cast<int>(std::floor(x / g.cell)), 0, g.nx - 1);
            const int iy = std::clamp(static_cast<int>(std::floor(y / g.cell)), 0, g.ny - 1);
            total += 1;
            if (!(std::hypot(g.x(ix) - x, g.y(iy) - y) < rc)) beyond += 1;
        }
    out.uncovered = total > 0 ? beyond / total : 0.0;
    return out;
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

Field coarse_grain(const Frames& fr, const Grid& g, const KernelSpec& k0) {
    if (k0.type == KernelType::none) throw InputError("coarse_grain: no kernel selected");
    const KernelSpec k = resolve_kernel(k0, g.cell);
    const double rc = k.type == KernelType::lucy ? k.width : k.cutoff;
    if (!(rc > g.cell / std::numbers::sqrt2)) {
        char b[320];
        std::snprintf(b, sizeof b,
                      "%s: %g cm leaves the corners of every %g cm cell beyond the reach of all "
                      "nodes (%.0f %% of the area for a disc support); expected > cell / sqrt 2 "
                      "= %.4g cm (the default, 'auto', derives it from the cell)",
                      k.type == KernelType::lucy ? "kernel.width" : "kernel.cutoff", rc, g.cell,
                      100.0 * std::max(0.0, 1.0 - std::numbers::pi * rc * rc / (g.cell * g.cell)),
                      g.cell / std::numbers::sqrt2);
        throw InputError(b);
    }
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
    {
        // Grains beyond every node's reach (e.g. above the grid) contribute nothing: say so.
        const KernelCoverage cov = kernel_coverage(fr, g, k);
        if (cov.uncovered > 0) {
            char b[96];
            std::snprintf(b, sizeof b, "; %.3g %% of grain positions beyond every node",
                          100.0 * cov.uncovered);
            out.method += b;
        }
    }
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
