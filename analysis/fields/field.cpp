// Field re-binning and seed pooling (see field.hpp).
#include "analysis/fields/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "engine/core/errors.hpp"

namespace gs::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

void Field::allocate(const Grid& g) {
    grid = g;
    const std::size_t n = g.size();
    for (auto* v : {&ux, &uy, &ux_se, &uy_se, &phi, &jx, &jy, &jx_se})
        v->assign(n, nan);
    samples.assign(n, 0.0);
    blocks.assign(n, 0.0);
}

std::vector<std::pair<int, double>> column_weights(const Grid& g, double x, double width) {
    std::vector<std::pair<int, double>> w;
    if (g.nx < 1) return w;
    if (!(width > 0)) {
        const int ix = std::clamp(static_cast<int>(std::floor(x / g.cell)), 0, g.nx - 1);
        w.emplace_back(ix, 1.0);
        return w;
    }
    const double a = x - 0.5 * width, b = x + 0.5 * width;
    for (int ix = 0; ix < g.nx; ++ix) {
        const double lo = std::max(a, ix * g.cell), hi = std::min(b, (ix + 1) * g.cell);
        if (hi - lo > 1e-12 * g.cell) w.emplace_back(ix, hi - lo);
    }
    return w;
}

namespace {

// Sums the fine face values of one field layout onto the coarse faces (see rebin()).
void coarsen_faces(const Grid& fine, const Grid& g, int k, const double* fx, const double* fy,
                   double* cx, double* cy) {
    const auto fxa = [&](int i, int iy) {
        return static_cast<std::size_t>(iy) * static_cast<std::size_t>(fine.nx + 1) +
               static_cast<std::size_t>(i);
    };
    const auto fya = [&](int ix, int j) {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(fine.nx) +
               static_cast<std::size_t>(ix);
    };
    for (int iy = 0; iy < g.ny; ++iy)
        for (int i = 0; i <= g.nx; ++i) {
            double s = 0;
            for (int d = 0; d < k; ++d)
                s += fx[fxa(i * k, iy * k + d)];
            cx[static_cast<std::size_t>(iy) * static_cast<std::size_t>(g.nx + 1) +
               static_cast<std::size_t>(i)] = s;
        }
    for (int j = 0; j <= g.ny; ++j)
        for (int ix = 0; ix < g.nx; ++ix) {
            double s = 0;
            for (int d = 0; d < k; ++d)
                s += fy[fya(ix * k + d, j * k)];
            cy[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx) +
               static_cast<std::size_t>(ix)] = s;
        }
}

std::shared_ptr<const FaceFluxes> rebin_faces(const FaceFluxes& f, const Grid& g, int k) {
    auto r = std::make_shared<FaceFluxes>();
    r->grid = g;
    r->intervals = f.intervals;
    r->fx.assign(r->nfx(), 0.0);
    r->fy.assign(r->nfy(), 0.0);
    coarsen_faces(f.grid, g, k, f.fx.data(), f.fy.data(), r->fx.data(), r->fy.data());
    for (auto [src, dst] :
         {std::pair{&f.mass_start, &r->mass_start}, std::pair{&f.mass_end, &r->mass_end},
          std::pair{&f.mass_mean, &r->mass_mean}}) {
        dst->assign(g.size(), 0.0);
        for (int iy = 0; iy < g.ny; ++iy)
            for (int ix = 0; ix < g.nx; ++ix)
                for (int dy = 0; dy < k; ++dy)
                    for (int dx = 0; dx < k; ++dx)
                        (*dst)[g.at(ix, iy)] += (*src)[f.grid.at(ix * k + dx, iy * k + dy)];
    }
    r->blocks = f.blocks;
    r->block_intervals = f.block_intervals;
    r->block_fx.assign(f.blocks * r->nfx(), 0.0);
    r->block_fy.assign(f.blocks * r->nfy(), 0.0);
    for (std::size_t b = 0; b < f.blocks; ++b)
        coarsen_faces(f.grid, g, k, f.block_fx.data() + b * f.nfx(),
                      f.block_fy.data() + b * f.nfy(), r->block_fx.data() + b * r->nfx(),
                      r->block_fy.data() + b * r->nfy());
    return r;
}

} // namespace

Field rebin(const Field& f, int factor) {
    if (factor < 1) throw InputError("re-binning factor must be >= 1");
    if (factor == 1) return f;
    if (f.grid.nx % factor != 0)
        throw InputError("cell " + std::to_string(factor * f.grid.cell) +
                         " cm: " + std::to_string(f.grid.nx) + " stored columns of " +
                         std::to_string(f.grid.cell) + " cm do not group by " +
                         std::to_string(factor));
    Grid g{f.grid.nx / factor, f.grid.ny / factor, f.grid.cell * factor};
    if (g.ny < 1) throw InputError("re-binning leaves no rows");
    Field r;
    r.allocate(g);
    r.method = f.method + " re-binned x" + std::to_string(factor);
    if (f.faces) r.faces = rebin_faces(*f.faces, g, factor);
    const double k2 = static_cast<double>(factor * factor);
    for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
            double n = 0, sx = 0, sy = 0, vx = 0, vy = 0, ph = 0, jx = 0, jy = 0, vj = 0;
            double bmin = std::numeric_limits<double>::infinity(), nse = 0;
            for (int dy = 0; dy < factor; ++dy) {
                for (int dx = 0; dx < factor; ++dx) {
                    const std::size_t c = f.grid.at(ix * factor + dx, iy * factor + dy);
                    const double nc = f.samples[c];
                    ph += std::isfinite(f.phi[c]) ? f.phi[c] : 0.0;
                    jx += std::isfinite(f.jx[c]) ? f.jx[c] : 0.0;
                    jy += std::isfinite(f.jy[c]) ? f.jy[c] : 0.0;
                    if (std::isfinite(f.jx_se[c])) vj += f.jx_se[c] * f.jx_se[c];
                    if (!(nc > 0)) continue;
                    n += nc;
                    sx += nc * f.ux[c];
                    sy += nc * f.uy[c];
                    bmin = std::min(bmin, f.blocks[c]);
                    if (std::isfinite(f.ux_se[c]) && std::isfinite(f.uy_se[c])) {
                        nse += nc;
                        vx += nc * nc * f.ux_se[c] * f.ux_se[c];
                        vy += nc * nc * f.uy_se[c] * f.uy_se[c];
                    }
                }
            }
            const std::size_t o = g.at(ix, iy);
            r.phi[o] = ph / k2;
            r.jx[o] = jx / k2;
            r.jy[o] = jy / k2;
            r.jx_se[o] = std::sqrt(vj) / k2;
            r.samples[o] = n;
            if (n > 0) {
                r.ux[o] = sx / n;
                r.uy[o] = sy / n;
                r.blocks[o] = bmin;
                if (nse > 0) {
                    r.ux_se[o] = std::sqrt(vx) / nse;
                    r.uy_se[o] = std::sqrt(vy) / nse;
                }
            }
        }
    }
    return r;
}

Field pool(const std::vector<const Field*>& fields) {
    if (fields.empty()) throw std::invalid_argument("pool: no fields");
    const Grid g = fields.front()->grid;
    for (const Field* f : fields)
        if (f->grid.nx != g.nx || f->grid.ny != g.ny || std::abs(f->grid.cell - g.cell) > 1e-9)
            throw std::invalid_argument("pool: fields on different grids");
    Field r;
    r.allocate(g);
    r.method = fields.front()->method;
    const double k = static_cast<double>(fields.size());
    bool all_faces = true;
    for (const Field* f : fields)
        all_faces = all_faces && f->faces && f->faces->grid.nx == g.nx && f->faces->grid.ny == g.ny;
    if (all_faces) {
        auto pf = std::make_shared<FaceFluxes>();
        pf->grid = g;
        pf->fx.assign(pf->nfx(), 0.0);
        pf->fy.assign(pf->nfy(), 0.0);
        for (auto* v : {&pf->mass_start, &pf->mass_end, &pf->mass_mean})
            v->assign(g.size(), 0.0);
        // The balance of the mean: intervals * div(mean F) = mean(intervals_k div F_k) only for
        // equal windows; with unequal ones the storage term is mean((M0 - M1) / intervals_k), kept
        // exact by storing mass_start - mass_end scaled to the common `intervals` below.
        pf->intervals = fields.front()->faces->intervals;
        for (const Field* f : fields) {
            const FaceFluxes& s = *f->faces;
            for (std::size_t i = 0; i < pf->fx.size(); ++i)
                pf->fx[i] += s.fx[i] / k;
            for (std::size_t i = 0; i < pf->fy.size(); ++i)
                pf->fy[i] += s.fy[i] / k;
            const double scale = pf->intervals / s.intervals;
            for (std::size_t c = 0; c < g.size(); ++c) {
                pf->mass_start[c] += s.mass_start[c] * scale / k;
                pf->mass_end[c] += s.mass_end[c] * scale / k;
                pf->mass_mean[c] += s.mass_mean[c] / k;
            }
        }
        r.faces = pf;
    }
    for (std::size_t c = 0; c < g.size(); ++c) {
        double n = 0, sx = 0, sy = 0, vx = 0, vy = 0, ph = 0, jx = 0, jy = 0, vj = 0, b = 0;
        double nse = 0;
        for (const Field* f : fields) {
            ph += std::isfinite(f->phi[c]) ? f->phi[c] : 0.0;
            jx += std::isfinite(f->jx[c]) ? f->jx[c] : 0.0;
            jy += std::isfinite(f->jy[c]) ? f->jy[c] : 0.0;
            if (std::isfinite(f->jx_se[c])) vj += f->jx_se[c] * f->jx_se[c];
            const double nc = f->samples[c];
            if (!(nc > 0)) continue;
            n += nc;
            b += f->blocks[c];
            sx += nc * f->ux[c];
            sy += nc * f->uy[c];
            if (std::isfinite(f->ux_se[c]) && std::isfinite(f->uy_se[c])) {
                nse += nc;
                vx += nc * nc * f->ux_se[c] * f->ux_se[c];
                vy += nc * nc * f->uy_se[c] * f->uy_se[c];
            }
        }
        r.phi[c] = ph / k;
        r.jx[c] = jx / k;
        r.jy[c] = jy / k;
        r.jx_se[c] = std::sqrt(vj) / k;
        r.samples[c] = n;
        r.blocks[c] = b;
        if (n > 0) {
            r.ux[c] = sx / n;
            r.uy[c] = sy / n;
            if (nse > 0) {
                r.ux_se[c] = std::sqrt(vx) / nse;
                r.uy_se[c] = std::sqrt(vy) / nse;
            }
        }
    }
    return r;
}

} // namespace gs::analysis
