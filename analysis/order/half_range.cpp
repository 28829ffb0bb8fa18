// The half-way crossing of a monotone fit of a curve and its Monte Carlo interval (see
// half_range.hpp).
#include "analysis/order/half_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace gs::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Reading {
    double at = kNaN;  // the crossing (NaN: flat)
    double level = 0;  // half-way between the ends
    double rise_z = 0; // the ends' difference over its standard error
    int blocks = 0;
};

struct Acc {
    double wx, wy, w;
    std::size_t n; // points pooled
};

/// Pool adjacent violators on s * y (s = -1 for a decreasing fit); equal neighbours are pooled
/// too (>=), so the blocks are strictly monotone.
std::vector<Acc> pava(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& w, double s) {
    std::vector<Acc> st;
    for (std::size_t i = 0; i < x.size(); ++i) {
        st.push_back({w[i] * x[i], w[i] * s * y[i], w[i], 1});
        while (st.size() > 1) {
            const Acc& top = st.back();
            const Acc& below = st[st.size() - 2];
            if (below.wy / below.w < top.wy / top.w) break;
            const Acc merged{below.wx + top.wx, below.wy + top.wy, below.w + top.w,
                             below.n + top.n};
            st.pop_back();
            st.back() = merged;
        }
    }
    return st;
}

double weighted_sse(const std::vector<double>& x, const std::vector<double>& y,
                    const std::vector<double>& w, bool increasing) {
    const double s = increasing ? 1.0 : -1.0;
    double sse = 0;
    std::size_t i = 0;
    for (const Acc& b : pava(x, y, w, s)) {
        const double fit = s * b.wy / b.w;
        for (std::size_t k = 0; k < b.n; ++k, ++i)
            sse += w[i] * (y[i] - fit) * (y[i] - fit);
    }
    return sse;
}

/// The data's (or a draw's) reading in the given direction.
Reading read(const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<double>& w, bool increasing) {
    Reading r;
    const std::vector<IsoBlock> b = centred_isotonic(x, y, w, increasing);
    r.blocks = static_cast<int>(b.size());
    if (b.size() < 2) return r;
    const IsoBlock &first = b.front(), &last = b.back();
    r.level = 0.5 * (first.y + last.y);
    r.rise_z = std::abs(last.y - first.y) / std::sqrt(1 / first.w + 1 / last.w);
    if (r.rise_z < 3) return r;
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
        const double a = b[i].y - r.level, c = b[i + 1].y - r.level;
        if ((a < 0) == (c < 0)) continue; // a block exactly on the level counts as above
        r.at = b[i].x + (b[i + 1].x - b[i].x) * a / (a - c);
        break; // strictly monotone blocks: the only crossing
    }
    return r;
}

int raw_crossings(const std::vector<double>& y, double level) {
    int n = 0;
    for (std::size_t i = 0; i + 1 < y.size(); ++i)
        n += (y[i] - level < 0) != (y[i + 1] - level < 0);
    return n;
}

} // namespace

std::vector<IsoBlock> centred_isotonic(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& w, bool increasing) {
    const double s = increasing ? 1.0 : -1.0;
    std::vector<IsoBlock> out;
    for (const Acc& a : pava(x, y, w, s))
        out.push_back({a.wx / a.w, s * a.wy / a.w, a.w});
    return out;
}

HalfRange fit_half_range(const std::vector<CurvePoint>& points, const StepFitSpec& spec) {
    HalfRange r;
    const std::vector<CurvePoint> pts = usable_points(points);
    r.crossing = {kNaN, kNaN, kNaN};
    if (pts.size() < 3) {
        r.note = std::to_string(pts.size()) + " usable points; the half-way reading needs 3";
        return r;
    }
    r.ok = true;
    r.x_min = pts.front().x;
    r.x_max = pts.back().x;
    std::vector<double> x, y, w;
    for (const CurvePoint& p : pts) {
        x.push_back(p.x);
        y.push_back(p.y);
        w.push_back(1 / (p.se * p.se));
    }
    r.increasing = weighted_sse(x, y, w, true) <= weighted_sse(x, y, w, false);
    const Reading data = read(x, y, w, r.increasing);
    r.crossing.value = data.at;
    r.level = data.level;
    r.rise_z = data.rise_z;
    r.blocks = data.blocks;
    r.raw_crossings = raw_crossings(y, data.level);
    std::mt19937_64 rng(spec.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<double> draws;
    std::vector<double> yd(y.size());
    for (int k = 0; k < spec.draws; ++k) {
        for (std::size_t i = 0; i < pts.size(); ++i)
            yd[i] = pts[i].y + pts[i].se * normal(rng);
        const double c = read(x, yd, w, r.increasing).at;
        if (std::isfinite(c)) draws.push_back(c);
    }
    r.located = spec.draws > 0 ? static_cast<double>(draws.size()) / spec.draws : 0.0;
    const double tail = 0.5 * (1 - spec.confidence);
    r.crossing.lo = sample_quantile(draws, tail);
    r.crossing.hi = sample_quantile(draws, 1 - tail);
    if (!std::isfinite(r.crossing.value))
        r.note = data.blocks < 2
                     ? "the monotone fit is one flat block"
                     : "the monotone fit's ends differ by " + std::to_string(data.rise_z) +
                           " standard errors, under 3: flat";
    return r;
}

} // namespace gs::analysis
