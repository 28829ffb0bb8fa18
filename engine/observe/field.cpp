// Displacement-field accumulation (see field.hpp).
#include "engine/observe/field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

namespace gs::engine {

void DisplacementField::setup(double width, double height, double cell, int block_intervals,
                              long max_intervals) {
    width_ = width;
    nx_ = std::max(1, static_cast<int>(std::lround(width / cell)));
    cell_ = width / nx_;
    // height/cell_ may land an ulp below a whole number (cell_ is width/nx, rounded): allow it.
    ny_ = std::max(1, static_cast<int>(std::floor(height / cell_ * (1 + 1e-12))));
    height_ = ny_ * cell_;
    block_intervals_ = std::max(1, block_intervals);
    const auto nc = static_cast<std::size_t>(nx_ * ny_);
    for (auto* v : {&sx_, &sy_, &n_, &mx_, &my_, &area_, &bx_, &by_, &bn_, &mbx_, &mby_, &mbx2_,
                    &mby2_, &nb_, &mass_sum_, &mass_start_, &mass_now_})
        v->assign(nc, 0.0);
    const auto nfx = static_cast<std::size_t>((nx_ + 1) * ny_);
    const auto nfy = static_cast<std::size_t>(nx_ * (ny_ + 1));
    fx_.assign(nfx, 0.0);
    bfx_.assign(nfx, 0.0);
    fy_.assign(nfy, 0.0);
    bfy_.assign(nfy, 0.0);
    const auto nblocks = static_cast<std::size_t>(std::max(0L, max_intervals) / block_intervals_);
    for (auto* v : {&blk_fx_, &blk_fy_, &blk_ux_, &blk_uy_, &blk_n_})
        v->clear();
    blk_fx_.reserve(nblocks * nfx);
    blk_fy_.reserve(nblocks * nfy);
    for (auto* v : {&blk_ux_, &blk_uy_, &blk_n_})
        v->reserve(nblocks * nc);
    intervals_ = snapshots_ = outside_ = in_block_ = blocks_done_ = 0;
}

int DisplacementField::cell_index(double xc, double y) const {
    if (!(xc >= 0 && xc < width_ && y >= 0 && y < height_)) return -1;
    const int ix = std::min(nx_ - 1, static_cast<int>(xc / cell_));
    const int iy = std::min(ny_ - 1, static_cast<int>(y / cell_));
    return iy * nx_ + ix;
}

int DisplacementField::mass_cell(double xc, double y) const {
    // Same floor(x / cell) as add_path(), so that the flux balance of every cell is exact.
    const double fx = std::floor(xc / cell_), fy = std::floor(y / cell_);
    if (!(fx >= 0 && fx < nx_ && fy >= 0 && fy < ny_)) return -1;
    return static_cast<int>(fy) * nx_ + static_cast<int>(fx);
}

// Walks the straight path cell by cell (the order of crossings from the path parameter t of
// each line), adding m to each crossed face inside the grid. The number of vertical and
// horizontal steps comes from the floor indices of the two end points alone, so the walk ends in
// the end point's cell whatever the rounding of t: every cell's inflow minus outflow is exactly
// [end in cell] - [start in cell] times m. Path parts outside the grid cross no grid face.
void DisplacementField::add_path(double x0, double y0, double x1, double y1, double m) {
    if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))) return;
    const double fx0 = std::floor(x0 / cell_), fy0 = std::floor(y0 / cell_);
    const double fx1 = std::floor(x1 / cell_), fy1 = std::floor(y1 / cell_);
    if (fx0 == fx1 && fy0 == fy1) return;
    // Grains are within a few box sizes of the grid: the indices fit in a long.
    long ix = static_cast<long>(fx0), iy = static_cast<long>(fy0);
    long nxs = std::labs(static_cast<long>(fx1) - ix), nys = std::labs(static_cast<long>(fy1) - iy);
    const long sx = fx1 > fx0 ? 1 : -1, sy = fy1 > fy0 ? 1 : -1;
    const double dx = x1 - x0, dy = y1 - y0;
    const double inf = std::numeric_limits<double>::infinity();
    const long nx = nx_, ny = ny_;
    while (nxs > 0 || nys > 0) {
        // Parameter of the next vertical / horizontal line on the path.
        const double tx =
            nxs > 0 ? (static_cast<double>(sx > 0 ? ix + 1 : ix) * cell_ - x0) / dx : inf;
        const double ty =
            nys > 0 ? (static_cast<double>(sy > 0 ? iy + 1 : iy) * cell_ - y0) / dy : inf;
        if (tx <= ty) {
            const long line = sx > 0 ? ix + 1 : ix;
            if (line >= 0 && line <= nx && iy >= 0 && iy < ny) {
                const auto f = static_cast<std::size_t>(iy * (nx + 1) + line);
                const double v = static_cast<double>(sx) * m;
                fx_[f] += v;
                bfx_[f] += v;
            }
            ix += sx;
            --nxs;
        } else {
            const long line = sy > 0 ? iy + 1 : iy;
            if (line >= 0 && line <= ny && ix >= 0 && ix < nx) {
                const auto f = static_cast<std::size_t>(line * nx + ix);
                const double v = static_cast<double>(sy) * m;
                fy_[f] += v;
                bfy_[f] += v;
            }
            iy += sy;
            --nys;
        }
    }
}

void DisplacementField::snapshot(const Particles& p, double x_box) {
    const auto ng = static_cast<std::size_t>(p.ng);
    for (std::size_t i = 0; i < ng; ++i) {
        const int c = cell_index(p.x[i] - x_box, p.y[i]);
        if (c >= 0)
            area_[static_cast<std::size_t>(c)] += std::numbers::pi * p.radius[i] * p.radius[i];
    }
    std::fill(mass_now_.begin(), mass_now_.end(), 0.0);
    for (std::size_t i = 0; i < ng; ++i) {
        const int c = mass_cell(p.x[i] - x_box, p.y[i]);
        if (c >= 0) mass_now_[static_cast<std::size_t>(c)] += p.mass[i];
    }
    for (std::size_t c = 0; c < mass_now_.size(); ++c)
        mass_sum_[c] += mass_now_[c];
    if (snapshots_ == 0) mass_start_ = mass_now_; // same size: no allocation
    if (snapshots_ > 0) {
        for (std::size_t i = 0; i < ng; ++i)
            add_path(px_[i], py_[i], p.x[i] - x_box, p.y[i], p.mass[i]);
        for (std::size_t i = 0; i < ng; ++i) {
            const int c = cell_index(px_[i], py_[i]);
            if (c < 0) {
                ++outside_;
                continue;
            }
            const auto u = static_cast<std::size_t>(c);
            const double ux = (p.x[i] - x_box) - px_[i];
            const double uy = p.y[i] - py_[i];
            sx_[u] += ux;
            sy_[u] += uy;
            n_[u] += 1;
            mx_[u] += p.mass[i] * ux;
            my_[u] += p.mass[i] * uy;
            bx_[u] += ux;
            by_[u] += uy;
            bn_[u] += 1;
        }
        ++intervals_;
        if (++in_block_ == block_intervals_) close_block();
    }
    px_.resize(ng);
    py_.resize(ng);
    for (std::size_t i = 0; i < ng; ++i) {
        px_[i] = p.x[i] - x_box;
        py_[i] = p.y[i];
    }
    ++snapshots_;
}

void DisplacementField::close_block() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double per = 1.0 / block_intervals_;
    for (std::size_t f = 0; f < bfx_.size(); ++f) {
        blk_fx_.push_back(bfx_[f] * per);
        bfx_[f] = 0;
    }
    for (std::size_t f = 0; f < bfy_.size(); ++f) {
        blk_fy_.push_back(bfy_[f] * per);
        bfy_[f] = 0;
    }
    for (std::size_t c = 0; c < bn_.size(); ++c) {
        blk_ux_.push_back(bn_[c] > 0 ? bx_[c] / bn_[c] : nan);
        blk_uy_.push_back(bn_[c] > 0 ? by_[c] / bn_[c] : nan);
        blk_n_.push_back(bn_[c]);
    }
    ++blocks_done_;
    for (std::size_t c = 0; c < bn_.size(); ++c) {
        if (bn_[c] > 0) {
            const double mx = bx_[c] / bn_[c], my = by_[c] / bn_[c];
            mbx_[c] += mx;
            mby_[c] += my;
            mbx2_[c] += mx * mx;
            mby2_[c] += my * my;
            nb_[c] += 1;
        }
        bx_[c] = by_[c] = bn_[c] = 0;
    }
    in_block_ = 0;
}

DisplacementField::Result DisplacementField::result() const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::size_t nc = n_.size();
    Result r;
    for (auto* v :
         {&r.ux, &r.uy, &r.ux_se, &r.uy_se, &r.samples, &r.blocks, &r.area_fraction, &r.jx, &r.jy})
        v->assign(nc, nan);
    const double area = cell_ * cell_;
    for (std::size_t c = 0; c < nc; ++c) {
        r.samples[c] = n_[c];
        r.blocks[c] = nb_[c];
        r.area_fraction[c] =
            snapshots_ > 0 ? area_[c] / (area * static_cast<double>(snapshots_)) : nan;
        if (intervals_ > 0) {
            r.jx[c] = mx_[c] / (area * static_cast<double>(intervals_));
            r.jy[c] = my_[c] / (area * static_cast<double>(intervals_));
        }
        if (n_[c] > 0) {
            r.ux[c] = sx_[c] / n_[c];
            r.uy[c] = sy_[c] / n_[c];
        }
        if (nb_[c] >= 2) {
            const double k = nb_[c];
            const double vx = std::max(0.0, (mbx2_[c] - mbx_[c] * mbx_[c] / k) / (k - 1));
            const double vy = std::max(0.0, (mby2_[c] - mby_[c] * mby_[c] / k) / (k - 1));
            r.ux_se[c] = std::sqrt(vx / k);
            r.uy_se[c] = std::sqrt(vy / k);
        }
    }
    const double ni = intervals_ > 0 ? static_cast<double>(intervals_) : nan;
    r.flux_x.resize(fx_.size());
    r.flux_y.resize(fy_.size());
    for (std::size_t f = 0; f < fx_.size(); ++f)
        r.flux_x[f] = fx_[f] / ni;
    for (std::size_t f = 0; f < fy_.size(); ++f)
        r.flux_y[f] = fy_[f] / ni;
    r.mass_mean.assign(nc, nan);
    if (snapshots_ > 0) {
        for (std::size_t c = 0; c < nc; ++c)
            r.mass_mean[c] = mass_sum_[c] / static_cast<double>(snapshots_);
        r.mass_start = mass_start_;
        r.mass_end = mass_now_;
    } else {
        r.mass_start.assign(nc, nan);
        r.mass_end.assign(nc, nan);
    }
    return r;
}

} // namespace gs::engine
