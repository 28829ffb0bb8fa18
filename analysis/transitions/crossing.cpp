// Crossing location and seed bootstrap (see crossing.hpp).
#include "analysis/transitions/crossing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include <gsl/gsl_cdf.h>

#include "analysis/order/family.hpp"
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
                         PresentWhen when, int want_present_below) {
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
        if (want_present_below >= 0 && p[i] != (want_present_below == 1)) continue;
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

double t_quantile(double p, double nu) {
    if (!(nu > 0)) return std::numeric_limits<double>::quiet_NaN();
    if (!std::isfinite(nu) || nu > 1e6) return gsl_cdf_ugaussian_Pinv(p);
    return gsl_cdf_tdist_Pinv(p, nu);
}

double distinct_resamples(int n) {
    // C(2n - 1, n), as a double (exact below 2^53).
    double c = 1;
    for (int k = 1; k <= n; ++k)
        c = c * (n - 1 + k) / k;
    return std::round(c);
}

PointTest point_test(double g, const std::vector<double>& values, PresentWhen when, double alpha,
                     bool sign_test) {
    PointTest pt;
    pt.gamma_n = g;
    std::vector<double> v;
    for (double x : values)
        if (std::isfinite(x)) v.push_back(x);
    pt.n = static_cast<int>(v.size());
    const auto [m, se] = mean_and_se(v);
    pt.mean = m;
    pt.se = se;
    const double sgn = when == PresentWhen::positive ? 1.0 : -1.0;
    pt.t = pt.p_present = pt.p_absent = nan;
    pt.state = "undetermined";
    if (sign_test) {
        // An undetermined run (0) is in n but towards neither side: it counts against both.
        unsigned k = 0, a = 0;
        const unsigned n = static_cast<unsigned>(v.size());
        for (double x : v) {
            if (sgn * x > 0) ++k;
            if (sgn * x < 0) ++a;
        }
        if (n == 0) return pt;
        pt.p_present = k == 0 ? 1.0 : gsl_cdf_binomial_Q(k - 1, 0.5, n); // P(X >= k)
        pt.p_absent = a == 0 ? 1.0 : gsl_cdf_binomial_Q(a - 1, 0.5, n);  // P(X >= a)
        if (pt.p_present < alpha)
            pt.state = "present";
        else if (pt.p_absent < alpha)
            pt.state = "absent";
        return pt;
    }
    if (pt.n < 2 || !std::isfinite(se)) return pt;
    if (se > 0) {
        pt.t = sgn * m / se;
        const double nu = pt.n - 1.0;
        pt.p_present = gsl_cdf_tdist_Q(pt.t, nu);
        pt.p_absent = gsl_cdf_tdist_P(pt.t, nu);
    } else { // every seed equal: the sign is certain unless it is zero
        pt.t = sgn * m > 0 ? HUGE_VAL : sgn * m < 0 ? -HUGE_VAL : 0.0;
        pt.p_present = sgn * m > 0 ? 0.0 : 1.0;
        pt.p_absent = sgn * m < 0 ? 0.0 : 1.0;
    }
    if (pt.p_present < alpha)
        pt.state = "present";
    else if (pt.p_absent < alpha)
        pt.state = "absent";
    return pt;
}

void control_grid(std::vector<PointTest>& tests, double alpha) {
    std::vector<double> p;
    for (const PointTest& t : tests) {
        p.push_back(std::isfinite(t.p_present) ? t.p_present : 1.0);
        p.push_back(std::isfinite(t.p_absent) ? t.p_absent : 1.0);
    }
    const std::vector<bool> rej = holm(p, alpha);
    for (std::size_t i = 0; i < tests.size(); ++i)
        tests[i].state = rej[2 * i] ? "present" : (rej[2 * i + 1] ? "absent" : "undetermined");
}

Transition find_transition(const std::vector<SeriesPoint>& points, PresentWhen when,
                           const BootstrapSpec& boot) {
    DecisionSpec d;
    d.significance = false;
    return find_transition(points, when, boot, d);
}

Transition find_transition(const std::vector<SeriesPoint>& points, PresentWhen when,
                           const BootstrapSpec& boot, const DecisionSpec& ds) {
    Transition tr;
    tr.estimate = tr.median = tr.q16 = tr.q84 = tr.total_lo = tr.total_hi = nan;
    tr.bracket_lo = tr.bracket_hi = tr.half_spacing_log = nan;
    tr.ci_lo = tr.ci_hi = tr.ci_dof = nan;
    tr.expected = ds.expect == Expect::present_below   ? "present below"
                  : ds.expect == Expect::present_above ? "present above"
                                                       : "either";
    if (ds.significance) {
        char b[300];
        if (ds.sign_test && ds.grid_control == DecisionSpec::GridControl::holm)
            std::snprintf(b, sizeof b,
                          "significance: exact sign test of the seeds per grid value (k of n "
                          "towards present against Binomial(n, 1/2), undetermined runs counted "
                          "against), Holm over the grid at family-wise alpha = %.4g",
                          ds.alpha);
        else if (ds.sign_test)
            std::snprintf(b, sizeof b,
                          "significance: exact sign test of the seeds per grid value (k of n "
                          "towards present against Binomial(n, 1/2), undetermined runs counted "
                          "against) at alpha = %.4g per grid value",
                          ds.alpha);
        else if (ds.grid_control == DecisionSpec::GridControl::holm)
            std::snprintf(b, sizeof b,
                          "significance: one-sided t-test of the seed mean per grid value (seed "
                          "scatter, n - 1 dof), Holm over the grid at family-wise alpha = %.4g",
                          ds.alpha);
        else
            std::snprintf(b, sizeof b,
                          "significance: one-sided t-test of the seed mean per grid value (seed "
                          "scatter, n - 1 dof) at alpha = %.4g per grid value",
                          ds.alpha);
        tr.decision = b;
    } else {
        tr.decision = "sign of the seed-mean curve only";
    }
    const int want = ds.expect == Expect::present_below   ? 1
                     : ds.expect == Expect::present_above ? 0
                                                          : -1;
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
    tr.min_seeds = std::numeric_limits<int>::max();
    for (const SeriesPoint& sp : pts) {
        tr.tests.push_back(point_test(sp.gamma_n, sp.values, when, ds.alpha, ds.sign_test));
        tr.min_seeds = std::min(tr.min_seeds, static_cast<int>(sp.values.size()));
        tr.max_seeds = std::max(tr.max_seeds, static_cast<int>(sp.values.size()));
    }
    const bool holm_grid = ds.significance && ds.grid_control == DecisionSpec::GridControl::holm;
    if (holm_grid) control_grid(tr.tests, ds.alpha);
    if (ds.significance && ds.sign_test) {
        // n agreeing seeds give p = 2^-n: the smallest n below the first level of the rule.
        const double first =
            holm_grid ? ds.alpha / (2.0 * static_cast<double>(pts.size())) : ds.alpha;
        tr.sign_test_min_seeds = 1;
        while (tr.sign_test_min_seeds < 1100 && std::ldexp(1.0, -tr.sign_test_min_seeds) >= first)
            ++tr.sign_test_min_seeds;
    }
    Crossing c = locate_crossing(lg, mean, when, want);
    tr.sign_changes = c.sign_changes;
    // The decision by significance: where the significant points lie.
    std::vector<std::size_t> P, A;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (tr.tests[i].state == "present") P.push_back(i);
        if (tr.tests[i].state == "absent") A.push_back(i);
    }
    std::string sig_status; // empty: located by the sign rule alone
    if (ds.significance) {
        const std::string sym = ds.symbol;
        char ev[320];
        std::snprintf(ev, sizeof ev,
                      "%zu of %zu grid values significantly present, %zu significantly absent "
                      "(%s at %salpha = %.3g, %d-%d seeds)",
                      P.size(), pts.size(), A.size(),
                      holm_grid && ds.sign_test ? "sign test, Holm over the grid"
                      : holm_grid               ? "one-sided t, Holm over the grid"
                      : ds.sign_test            ? "sign test"
                                                : "one-sided t",
                      holm_grid ? "family-wise " : "", ds.alpha, tr.min_seeds, tr.max_seeds);
        tr.evidence = ev;
        const bool below_ok = !P.empty() && !A.empty() && P.back() < A.front();
        const bool above_ok = !P.empty() && !A.empty() && A.back() < P.front();
        const bool ordered = want == 1 ? below_ok : want == 0 ? above_ok : (below_ok || above_ok);
        if (ordered) {
            // The crossing between the last significant point of one side and the first of the
            // other, in the direction the points give.
            const bool pb = below_ok;
            const std::size_t a = pb ? P.back() : A.back(), b = pb ? A.front() : P.front();
            const std::vector<double> sl(lg.begin() + static_cast<long>(a),
                                         lg.begin() + static_cast<long>(b) + 1),
                sv(mean.begin() + static_cast<long>(a), mean.begin() + static_cast<long>(b) + 1);
            Crossing w = locate_crossing(sl, sv, when, pb ? 1 : 0);
            if (w.found) {
                w.lo += static_cast<int>(a);
                w.hi += static_cast<int>(a);
                w.sign_changes = c.sign_changes;
                c = w;
            }
        } else {
            c.found = false;
            const bool any_p = !P.empty(), any_a = !A.empty();
            // "present below" means the feature is present at low gamma_n: the absent end is the
            // top of the grid. With no expectation, an end-to-end one-sided result has no side.
            const bool exp_below = want == 1, exp_above = want == 0;
            const std::size_t last = pts.size() - 1;
            if (any_p && any_a) {
                sig_status = "undetermined";
                tr.note = (want >= 0 && (want == 1 ? above_ok : below_ok))
                              ? "the significant points change in the opposite direction to "
                                "the expected one (" +
                                    tr.expected + ")"
                              : "significantly present and absent grid values interleave";
            } else if (any_p) {
                // Present wherever decided: the transition lies beyond the absent end.
                const std::size_t far = exp_below ? P.back() : P.front();
                const bool at_end = exp_below ? far == last : exp_above ? far == 0 : false;
                const std::string op = exp_below ? " > " : " < ";
                if (want >= 0) tr.bound = sym + op + g4(pts[far].gamma_n);
                if (at_end) {
                    sig_status = "absent";
                    tr.side = exp_below ? "above" : "below";
                } else {
                    sig_status = want >= 0 ? "undetermined" : "absent";
                }
                tr.note = "present at every decided grid value";
            } else if (any_a) {
                const std::size_t far = exp_below ? A.front() : A.back();
                const bool at_end = exp_below ? far == 0 : exp_above ? far == last : false;
                const std::string op = exp_below ? " < " : " > ";
                if (want >= 0) tr.bound = sym + op + g4(pts[far].gamma_n);
                if (at_end) {
                    sig_status = "absent";
                    tr.side = exp_below ? "below" : "above";
                } else {
                    sig_status = want >= 0 ? "undetermined" : "absent";
                }
                tr.note = "absent at every decided grid value";
            } else {
                sig_status = "undetermined";
                tr.note = "no grid value is significant either way";
            }
        }
    }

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
        const Crossing cb =
            locate_crossing(lg, m, when, c.found ? (c.present_below ? 1 : 0) : want);
        if (cb.found) located.push_back(cb.log_gamma);
    }
    tr.located_fraction = boot.count > 0 ? static_cast<double>(located.size()) / boot.count : 0.0;
    tr.unlocated_fraction = boot.count > 0 ? 1.0 - tr.located_fraction : 0.0;
    std::sort(located.begin(), located.end());

    if (!c.found) {
        char buf[200];
        if (ds.significance) {
            tr.status = sig_status.empty() ? "undetermined" : sig_status;
            std::snprintf(buf, sizeof buf, "; %.1f %% of the bootstrap resamples cross%s",
                          100.0 * tr.located_fraction,
                          want >= 0 ? " in the expected direction" : "");
            tr.note += buf;
            return tr;
        }
        tr.status = "absent";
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
    // Expanded percentile interval: the crossing is linear in the two bracketing means a, b,
    // ln g = lg_lo + a / (a - b) (lg_hi - lg_lo), with coefficients c_a = -b D / (a - b)^2,
    // c_b = a D / (a - b)^2; its variance sum c^2 s^2 / n has Welch-Satterthwaite dof nu. A
    // resample mean has the plug-in variance (n - 1)/n s^2 / n, so the bootstrap quantile at
    // Phi(sqrt(n / (n - 1)) t_{0.84, nu}) estimates the t interval's end (Hesterberg's expanded
    // percentile interval).
    double elo = dlo, ehi = dhi;
    {
        const std::size_t ia = static_cast<std::size_t>(c.lo), ib = static_cast<std::size_t>(c.hi);
        const auto [ma, sa] = mean_and_se(pts[ia].values);
        const auto [mb, sb] = mean_and_se(pts[ib].values);
        const double na = static_cast<double>(pts[ia].values.size()),
                     nb = static_cast<double>(pts[ib].values.size());
        const double den = (ma - mb) * (ma - mb);
        if (na >= 2 && nb >= 2 && den > 0 && std::isfinite(sa) && std::isfinite(sb) &&
            !located.empty()) {
            const double va = mb * mb / (den * den) * sa * sa, vb = ma * ma / (den * den) * sb * sb;
            const double nu =
                (va + vb) * (va + vb) / (va * va / (na - 1) + vb * vb / (nb - 1) + 1e-300);
            tr.ci_dof = std::max(1.0, std::min(nu, na + nb - 2));
            // The resamples' variance of the crossing is va (na - 1)/na + vb (nb - 1)/nb, the
            // t interval's va + vb: their ratio is the expansion, n / (n - 1) when na = nb = n
            // (a refined sweep's topped-up bracket ends have more seeds than their neighbours).
            const double boot_var = va * (na - 1) / na + vb * (nb - 1) / nb;
            const double expand = boot_var > 0 ? std::sqrt((va + vb) / boot_var) : 1.0;
            const double z = expand * t_quantile(0.84134, tr.ci_dof);
            const double q = 0.5 * std::erfc(z / std::sqrt(2.0)); // Phi(-z)
            tr.ci_lo = std::exp(quantile(located, q));
            tr.ci_hi = std::exp(quantile(located, 1.0 - q));
            if (ds.significance) {
                elo = centre - quantile(located, q);
                ehi = quantile(located, 1.0 - q) - centre;
            }
        }
    }
    const double hs = tr.half_spacing_log;
    tr.total_lo = std::exp(centre - std::sqrt(elo * elo + hs * hs));
    tr.total_hi = std::exp(centre + std::sqrt(ehi * ehi + hs * hs));
    if (c.sign_changes > 1)
        tr.note = "non-monotonic: " + std::to_string(c.sign_changes) +
                  " sign changes; the best-separating one is reported";
    if (tr.located_fraction < 0.5)
        tr.note += std::string(tr.note.empty() ? "" : "; ") +
                   "unstable: most bootstrap resamples show no crossing";
    if (tr.unlocated_fraction > 0) {
        char b[200];
        std::snprintf(b, sizeof b,
                      "the intervals are from the %.1f %% of the resamples that cross; %.1f %% "
                      "do not",
                      100.0 * tr.located_fraction, 100.0 * tr.unlocated_fraction);
        tr.note += std::string(tr.note.empty() ? "" : "; ") + b;
    }
    {
        const int n = std::min(static_cast<int>(pts[static_cast<std::size_t>(c.lo)].values.size()),
                               static_cast<int>(pts[static_cast<std::size_t>(c.hi)].values.size()));
        if (n <= 5) {
            char b[200];
            std::snprintf(b, sizeof b,
                          "with %d seed(s) at a bracketing grid value the bootstrap draws only "
                          "%.0f distinct resamples there: its quantiles are coarse",
                          n, distinct_resamples(n));
            tr.note += std::string(tr.note.empty() ? "" : "; ") + b;
        }
    }
    return tr;
}

/// Warnings on one transition: located at the grid's edge, from fewer than three seeds, or resting
/// on seed means within their standard error at the bracketing grid points.
void add_transition_warnings(Transition& t, const std::vector<SeriesPoint>& pts) {
    if (t.sign_test_min_seeds > 0) {
        if (t.min_seeds > 0 && t.min_seeds < t.sign_test_min_seeds)
            t.warnings.push_back("the sign test has as few as " + std::to_string(t.min_seeds) +
                                 " seeds at a grid value, which it cannot decide (fewer than " +
                                 std::to_string(t.sign_test_min_seeds) +
                                 " agreeing seeds: p = 2^-n above the rule's first level)");
    } else if (t.decision.rfind("significance", 0) == 0 && t.min_seeds > 0 && t.min_seeds < 6) {
        t.warnings.push_back("the decision rests on the seed scatter with as few as " +
                             std::to_string(t.min_seeds) +
                             " seeds per grid value (t-quantiles with n - 1 dof are used; at "
                             "least 6 seeds are needed for a claim to rest on them)");
    }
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
