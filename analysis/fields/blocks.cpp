// The first K averaging blocks of a run's field (see blocks.hpp).
#include "analysis/fields/blocks.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "engine/core/errors.hpp"

namespace gs::analysis {

Field leading_blocks(const Field& f, std::size_t k, double mean_grain_mass, const char* what) {
    const std::string where = what ? what : "field";
    const FaceFluxes* src = f.faces.get();
    if (!src || src->blocks == 0 || src->block_ux.empty())
        throw InputError(where + ": no block means (/fields/block_means): the first blocks of its "
                                 "averaging window cannot be read");
    if (k < 1 || k > src->blocks)
        throw InputError(where + ": averaging blocks " + std::to_string(k) +
                         " requested, the run stores " + std::to_string(src->blocks));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double intervals = static_cast<double>(k) * src->block_intervals;
    if (k == src->blocks && std::abs(intervals - src->intervals) < 0.5) return f;

    const Grid& g = f.grid;
    const std::size_t nc = g.size();
    Field r;
    r.allocate(g);
    r.phi = f.phi; // not stored per block: the whole window's packing
    const double area = g.cell * g.cell;
    for (std::size_t c = 0; c < nc; ++c) {
        double n = 0, sx = 0, sy = 0, mx = 0, my = 0, mx2 = 0, my2 = 0, nb = 0;
        for (std::size_t b = 0; b < k; ++b) {
            const std::size_t i = b * nc + c;
            const double nbk = src->block_samples[i];
            if (!(nbk > 0)) continue;
            const double ux = src->block_ux[i], uy = src->block_uy[i];
            n += nbk;
            sx += nbk * ux;
            sy += nbk * uy;
            mx += ux;
            my += uy;
            mx2 += ux * ux;
            my2 += uy * uy;
            nb += 1;
        }
        r.samples[c] = n;
        r.blocks[c] = nb;
        if (n > 0) {
            r.ux[c] = sx / n;
            r.uy[c] = sy / n;
            r.jx[c] = mean_grain_mass * sx / (area * intervals);
            r.jy[c] = mean_grain_mass * sy / (area * intervals);
        } else {
            r.jx[c] = r.jy[c] = 0.0;
        }
        if (nb >= 2) { // as the engine's DisplacementField::result
            const double vx = std::max(0.0, (mx2 - mx * mx / nb) / (nb - 1));
            const double vy = std::max(0.0, (my2 - my * my / nb) / (nb - 1));
            r.ux_se[c] = std::sqrt(vx / nb);
            r.uy_se[c] = std::sqrt(vy / nb);
        }
        r.jx_se[c] = std::isfinite(r.ux_se[c])
                         ? mean_grain_mass * n * r.ux_se[c] / (area * intervals)
                         : (n > 0 ? nan : 0.0);
    }
    r.method = f.method + ", first " + std::to_string(k) + " of " + std::to_string(src->blocks) +
               " blocks";

    auto ff = std::make_shared<FaceFluxes>();
    ff->grid = g;
    ff->intervals = intervals;
    ff->fx.assign(src->nfx(), 0.0);
    ff->fy.assign(src->nfy(), 0.0);
    for (std::size_t b = 0; b < k; ++b) {
        for (std::size_t i = 0; i < src->nfx(); ++i)
            ff->fx[i] += src->block_fx[b * src->nfx() + i];
        for (std::size_t i = 0; i < src->nfy(); ++i)
            ff->fy[i] += src->block_fy[b * src->nfy() + i];
    }
    for (double& v : ff->fx)
        v /= static_cast<double>(k);
    for (double& v : ff->fy)
        v /= static_cast<double>(k);
    ff->mass_start = src->mass_start;
    ff->mass_mean = src->mass_mean; // not stored per block
    ff->mass_end.assign(nc, 0.0);
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix)
            ff->mass_end[g.at(ix, iy)] =
                ff->mass_start[g.at(ix, iy)] - intervals * ff->divergence(ix, iy);
    ff->blocks = k;
    ff->block_intervals = src->block_intervals;
    const auto keep = [](const std::vector<double>& v, std::size_t n) {
        return std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
    };
    ff->block_fx = keep(src->block_fx, k * src->nfx());
    ff->block_fy = keep(src->block_fy, k * src->nfy());
    ff->block_ux = keep(src->block_ux, k * nc);
    ff->block_uy = keep(src->block_uy, k * nc);
    ff->block_samples = keep(src->block_samples, k * nc);
    r.faces = std::move(ff);
    return r;
}

} // namespace gs::analysis
