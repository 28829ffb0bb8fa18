// Crossing location and seed bootstrap (see crossing.hpp).
#include "analysis/transitions/crossing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "engine/core/rng.hpp"

namespace gs::analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool present(double v, PresentWhen w) {
    return w == PresentWhen::positive ? v > 0 : v < 0;
}

/// Uniform integer in [0, n): rejection of the top partial range, so the result is fixed by
/// this code and the generator alone.
std::uint64_t draw(engine::Rng& rng, std::uint64_t n) {
    const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t limit = max - max % n;
    for (;;) {
        const std::uint64_t x = rng.bits();
        if (x < limit) return x % n;
    }
}

/// Type-7 quantile of sorted values.
double quantile(const std::vector<double>& s, double q) {
    if (s.empty()) return nan;
    const double h = (static_cast<double>(s.size()) - 1.0) * q;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(s.size() - 1, lo + 1);
    return s[lo] + (h - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

/// Four significant digits, for warnings a person reads.
std::string g4(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

} // namespace

std::pair<double, double> mean_and_se(const std::vector<double>& v) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (v.empty()) return {nan, nan};
    double m = 0;
    for (double x : v)
        m += x;
    m /= static_cast<double>(v.size());
    if (v.size() < 2) return {m, nan};
    double ss = 0;
    for (double x : v)
        ss += (x - m) * (x - m);
    const double n = static_cast<double>(v.size());
    return {m, std::sqrt(ss / (n - 1) / n)};
}

Crossing locate_crossing(const std::vector<double>& lg, const std::vector<double>& v,
                         PresentWhen when) {
    Crossing c;
    const std::size_t n = lg.size();
    if (n < 2) return c;
    std::vector<bool> p(n);
    for (std::size_t i = 0; i < n; ++i)
        p[i] = present(v[i], when);
    // Prefix counts of present points.
    std::vector<int> pre(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        pre[i + 1] = pre[i] + (p[i] ? 1 : 0);
    const int total = pre[n];
    std::vector<std::size_t> best;
    int best_score = -1;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        if (p[i] == p[i + 1]) continue;
        ++c.sign_changes;
        const int left = static_cast<int>(i + 1);
        const int right = static_cast<int>(n) - left;
        // present below (p[i] true): present on the left, absent on the right
        const int score = p[i] ? pre[i + 1] + (right - (total - pre[i + 1]))
                               : (left - pre[i + 1]) + (total - pre[i + 1]);
        if (score > best_score) {
            best_score = score;
            best.clear();
        }
        if (score == best_score) best.push_back(i);
    }
    if (best.empty()) return c;
    const std::size_t i = best[(best.size() - 1) / 2];
    const double a = v[i], b = v[i + 1];
    double t = a == b ? 0.5 : a / (a - b);
    t = std::clamp(t, 0.0, 1.0);
    c.found = true;
    c.lo = static_cast<int>(i);
    c.hi = static_cast<int>(i + 1);
    c.log_gamma = lg[i] + t * (lg[i + 1] - lg[i]);
    c.present_below = p[i];
    return c;
}

Transition find_transition(const std::vector<SeriesPoint>& points, PresentWhen when,
                           const BootstrapSpec& boot) {
    Transition tr;
    tr.estimate = tr.median = tr.q16 = tr.q84 = tr.total_lo = tr.total_hi = nan;
    tr.bracket_lo = tr.bracket_hi = tr.half_spacing_log = nan;
    tr.bootstrap_count = boot.count;
    tr.bootstrap_seed = boot.seed;
    // Ascending grid with the finite values of each point.
    std::vector<SeriesPoint> pts;
    for (const SeriesPoint& sp : points) {
        SeriesPoint q;
        q.gamma_n = sp.gamma_n;
        for (std::size_t k = 0; k < sp.values.size(); ++k) {
            if (!std::isfinite(sp.values[k])) continue;
            q.values.push_back(sp.values[k]);
            if (k < sp.runs.size()) q.runs.push_back(sp.runs[k]);
        }
        if (!q.values.empty() && sp.gamma_n > 0) pts.push_back(std::move(q));
    }
    std::sort(pts.begin(), pts.end(),
              [](const SeriesPoint& a, const SeriesPoint& b) { return a.gamma_n < b.gamma_n; });
    for (const SeriesPoint& sp : pts)
        tr.runs.insert(tr.runs.end(), sp.runs.begin(), sp.runs.end());
    if (pts.empty()) {
        tr.status = "insufficient data";
        tr.range_min = tr.range_max = nan;
        tr.note = "no indicator values";
        return tr;
    }
    tr.range_min = pts.front().gamma_n;
    tr.range_max = pts.back().gamma_n;
    if (pts.size() < 2) {
        tr.status = "insufficient data";
        tr.note = "fewer than two gamma_n values with data";
        return tr;
    }
    std::vector<double> lg(pts.size()), mean(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        lg[i] = std::log(pts[i].gamma_n);
        double s = 0;
        for (double x : pts[i].values)
            s += x;
        mean[i] = s / static_cast<double>(pts[i].values.size());
    }
    const Crossing c = locate_crossing(lg, mean, when);
    tr.sign_changes = c.sign_changes;

    // Bootstrap over seeds.
    engine::Rng rng(boot.seed);
    std::vector<double> located;
    std::vector<double> m(pts.size());
    for (int b = 0; b < boot.count; ++b) {
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const std::vector<double>& x = pts[i].values;
            double s = 0;
            for (std::size_t k = 0; k < x.size(); ++k)
                s += x[draw(rng, x.size())];
            m[i] = s / static_cast<double>(x.size());
        }
        const Crossing cb = locate_crossing(lg, m, when);
        if (cb.found) located.push_back(cb.log_gamma);
    }
    tr.located_fraction = boot.count > 0 ? static_cast<double>(located.size()) / boot.count : 0.0;
    std::sort(located.begin(), located.end());

    if (!c.found) {
        tr.status = "absent";
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "the indicator does not change sign over [%g, %g] (%.1f %% of the bootstrap "
                      "resamples do)",
                      tr.range_min, tr.range_max, 100.0 * tr.located_fraction);
        tr.note = buf;
        return tr;
    }
    tr.status = "located";
    tr.present_below = c.present_below;
    tr.estimate = std::exp(c.log_gamma);
    tr.bracket_lo = pts[static_cast<std::size_t>(c.lo)].gamma_n;
    tr.bracket_hi = pts[static_cast<std::size_t>(c.hi)].gamma_n;
    tr.half_spacing_log =
        0.5 * (lg[static_cast<std::size_t>(c.hi)] - lg[static_cast<std::size_t>(c.lo)]);
    double centre = c.log_gamma, dlo = 0, dhi = 0;
    if (!located.empty()) {
        centre = quantile(located, 0.5);
        tr.median = std::exp(centre);
        tr.q16 = std::exp(quantile(located, 0.16));
        tr.q84 = std::exp(quantile(located, 0.84));
        dlo = centre - quantile(located, 0.16);
        dhi = quantile(located, 0.84) - centre;
    }
    const double hs = tr.half_spacing_log;
    tr.total_lo = std::exp(centre - std::sqrt(dlo * dlo + hs * hs));
    tr.total_hi = std::exp(centre + std::sqrt(dhi * dhi + hs * hs));
    if (c.sign_changes > 1)
        tr.note = "non-monotonic: " + std::to_string(c.sign_changes) +
                  " sign changes; the best-separating one is reported";
    if (tr.located_fraction < 0.5)
        tr.note += std::string(tr.note.empty() ? "" : "; ") +
                   "unstable: most bootstrap resamples show no crossing";
    return tr;
}

/// Warnings on one transition: located at the grid's edge, from fewer than three seeds, or resting
/// on seed means within their standard error at the bracketing grid points.
void add_transition_warnings(Transition& t, const std::vector<SeriesPoint>& pts) {
    if (t.status != "located") return;
    // pts are in descending gamma_n (as the groups); the bracket names ascending-grid neighbours.
    const std::size_t n = pts.size();
    const double lo = std::min(t.bracket_lo, t.bracket_hi),
                 hi = std::max(t.bracket_lo, t.bracket_hi);
    if (n >= 2 && (lo <= t.range_min * (1 + 1e-9) || hi >= t.range_max * (1 - 1e-9)))
        t.warnings.push_back("located between the two " +
                             std::string(lo <= t.range_min * (1 + 1e-9) ? "lowest" : "highest") +
                             " grid values (" + g4(lo) + ", " + g4(hi) +
                             "): at the edge of the grid, so the other side is seen at one point "
                             "only; extend the grid past it");
    if (t.total_lo < t.range_min || t.total_hi > t.range_max)
        t.warnings.push_back("the total interval [" + g4(t.total_lo) + ", " + g4(t.total_hi) +
                             "] reaches beyond the grid [" + g4(t.range_min) + ", " +
                             g4(t.range_max) + "]");
    for (const SeriesPoint& p : pts) {
        const bool at_bracket =
            std::abs(p.gamma_n - lo) <= 1e-9 * lo || std::abs(p.gamma_n - hi) <= 1e-9 * hi;
        if (!at_bracket) continue;
        std::vector<double> v;
        for (double x : p.values)
            if (std::isfinite(x)) v.push_back(x);
        if (v.size() < 3)
            t.warnings.push_back("from " + std::to_string(v.size()) + " seed(s) at gamma_n " +
                                 g4(p.gamma_n) + " (fewer than three)");
        const auto [m, se] = mean_and_se(v);
        if (v.size() >= 2 && std::isfinite(se) && std::abs(m) <= se)
            t.warnings.push_back("rests on " + t.indicator + " = " + g4(m) + " ± " + g4(se) +
                                 " at gamma_n " + g4(p.gamma_n) +
                                 ": the seed mean is within one standard error of zero, so its "
                                 "sign is not resolved");
    }
}

} // namespace gs::analysis
