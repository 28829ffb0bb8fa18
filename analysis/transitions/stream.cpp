// Stream function of the mass flux and its circulation cells (see stream.hpp).
#include "analysis/transitions/stream.hpp"

#include <algorithm>
#include <cmath>

namespace gs::analysis {

std::vector<double> stream_function(const Field& f) {
    const Grid& g = f.grid;
    std::vector<double> psi(g.size(), 0.0);
    for (int ix = 0; ix < g.nx; ++ix) {
        double acc = 0;
        for (int iy = 0; iy < g.ny; ++iy) {
            const double j = f.jx[g.at(ix, iy)];
            const double jd = std::isfinite(j) ? j * g.cell : 0.0;
            psi[g.at(ix, iy)] = acc + 0.5 * jd;
            acc += jd;
        }
    }
    return psi;
}

Pattern stream_pattern(const Field& f, double surface, const PatternSpec& spec) {
    const Grid& g = f.grid;
    Pattern p;
    p.psi = stream_function(f);
    p.half = Grid{g.nx / 2, g.ny, g.cell};
    const Grid& h = p.half;
    // Variance of psi from the flux errors (rows independent), per column.
    std::vector<double> var(g.size(), 0.0);
    for (int ix = 0; ix < g.nx; ++ix) {
        double acc = 0;
        for (int iy = 0; iy < g.ny; ++iy) {
            const double e = f.jx_se[g.at(ix, iy)];
            const double ed = std::isfinite(e) ? e * g.cell : 0.0;
            var[g.at(ix, iy)] = acc + 0.25 * ed * ed;
            acc += ed * ed;
        }
    }
    std::vector<double> raw(h.size()), se(h.size());
    for (int iy = 0; iy < h.ny; ++iy)
        for (int ix = 0; ix < h.nx; ++ix) {
            const std::size_t l = g.at(ix, iy), r = g.at(g.nx - 1 - ix, iy);
            raw[h.at(ix, iy)] = 0.5 * (p.psi[l] - p.psi[r]);
            se[h.at(ix, iy)] = 0.5 * std::sqrt(var[l] + var[r]);
        }
    p.psi_fold_se = se;
    if (spec.smooth && h.nx >= 1) {
        p.psi_fold.assign(h.size(), 0.0);
        const double wk[3] = {1, 2, 1};
        for (int iy = 0; iy < h.ny; ++iy)
            for (int ix = 0; ix < h.nx; ++ix) {
                double s = 0, w = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int jx = std::clamp(ix + dx, 0, h.nx - 1);
                        const int jy = std::clamp(iy + dy, 0, h.ny - 1);
                        const double a = wk[dx + 1] * wk[dy + 1];
                        s += a * raw[h.at(jx, jy)];
                        w += a;
                    }
                p.psi_fold[h.at(ix, iy)] = s / w;
            }
    } else {
        p.psi_fold = raw;
    }

    // Cells inside the bed.
    auto inside = [&](int ix, int iy) {
        return ix >= 0 && ix < h.nx && iy >= 0 && iy < h.ny && h.y(iy) > spec.bottom &&
               h.y(iy) < surface;
    };
    double mx = 0;
    for (int iy = 0; iy < h.ny; ++iy)
        for (int ix = 0; ix < h.nx; ++ix)
            if (inside(ix, iy)) {
                const double v = p.psi_fold[h.at(ix, iy)];
                p.ccw_max = std::max(p.ccw_max, v);
                p.cw_max = std::max(p.cw_max, -v);
                mx = std::max(mx, std::abs(v));
            }
    p.threshold = spec.rel_threshold * mx;

    // Connected regions (4-neighbour) of significant cells of one sign.
    std::vector<int> label(h.size(), 0);
    for (int iy = 0; iy < h.ny; ++iy)
        for (int ix = 0; ix < h.nx; ++ix) {
            if (!inside(ix, iy) || label[h.at(ix, iy)] != 0) continue;
            auto sig = [&](int jx, int jy) {
                const double v = p.psi_fold[h.at(jx, jy)];
                const double t = std::max(spec.significance * se[h.at(jx, jy)], p.threshold);
                return std::abs(v) > t && std::abs(v) > 0 ? (v > 0 ? 1 : -1) : 0;
            };
            const int s0 = sig(ix, iy);
            if (s0 == 0) continue;
            Roll roll;
            roll.sign = s0;
            std::vector<std::pair<int, int>> stack{{ix, iy}};
            label[h.at(ix, iy)] = 1;
            while (!stack.empty()) {
                const auto [cx, cy] = stack.back();
                stack.pop_back();
                ++roll.cells;
                const double v = p.psi_fold[h.at(cx, cy)];
                if (std::abs(v) > std::abs(roll.psi)) {
                    roll.psi = v;
                    roll.x = h.x(cx);
                    roll.y = h.y(cy);
                }
                const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
                for (const auto& d : nb) {
                    const int nx = cx + d[0], ny = cy + d[1];
                    if (!inside(nx, ny) || label[h.at(nx, ny)] != 0) continue;
                    if (sig(nx, ny) != s0) continue;
                    label[h.at(nx, ny)] = 1;
                    stack.emplace_back(nx, ny);
                }
            }
            if (roll.cells >= spec.min_cells) p.rolls.push_back(roll);
        }
    std::sort(p.rolls.begin(), p.rolls.end(),
              [](const Roll& a, const Roll& b) { return std::abs(a.psi) > std::abs(b.psi); });

    const Roll* top_ccw = nullptr;
    const Roll* top_cw = nullptr;
    for (const Roll& r : p.rolls) {
        if (r.sign > 0 && !top_ccw) top_ccw = &r;
        if (r.sign < 0 && !top_cw) top_cw = &r;
    }
    p.ccw = top_ccw != nullptr;
    p.cw = top_cw != nullptr;
    if (p.ccw && p.cw)
        p.regime = top_cw->y > top_ccw->y ? "coexisting" : "unclear";
    else if (p.ccw)
        p.regime = "bulk rolls only";
    else if (p.cw)
        p.regime = "surface rolls only";
    else
        p.regime = "none";
    return p;
}

} // namespace gs::analysis
