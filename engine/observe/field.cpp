// Displacement-field accumulation (see field.hpp).
#include "engine/observe/field.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace gs::engine {

void DisplacementField::setup(double width, double height, double cell, int block_intervals) {
    width_ = width;
    nx_ = std::max(1, static_cast<int>(std::lround(width / cell)));
    cell_ = width / nx_;
    // height/cell_ may land an ulp below a whole number (cell_ is width/nx, rounded): allow it.
    ny_ = std::max(1, static_cast<int>(std::floor(height / cell_ * (1 + 1e-12))));
    height_ = ny_ * cell_;
    block_intervals_ = std::max(1, block_intervals);
    const auto nc = static_cast<std::size_t>(nx_ * ny_);
    for (auto* v : {&sx_, &sy_, &n_, &mx_, &my_, &area_, &bx_, &by_, &bn_, &mbx_, &mby_, &mbx2_,
                    &mby2_, &nb_})
        v->assign(nc, 0.0);
    intervals_ = snapshots_ = outside_ = in_block_ = 0;
}

int DisplacementField::cell_index(double xc, double y) const {
    if (!(xc >= 0 && xc < width_ && y >= 0 && y < height_)) return -1;
    const int ix = std::min(nx_ - 1, static_cast<int>(xc / cell_));
    const int iy = std::min(ny_ - 1, static_cast<int>(y / cell_));
    return iy * nx_ + ix;
}

void DisplacementField::snapshot(const Particles& p, double x_box) {
    const auto ng = static_cast<std::size_t>(p.ng);
    for (std::size_t i = 0; i < ng; ++i) {
        const int c = cell_index(p.x[i] - x_box, p.y[i]);
        if (c >= 0)
            area_[static_cast<std::size_t>(c)] += std::numbers::pi * p.radius[i] * p.radius[i];
    }
    if (snapshots_ > 0) {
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
    return r;
}

} // namespace gs::engine
