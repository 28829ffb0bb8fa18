// Column indicators S, R, D_ho (and the former D) and the per-run regime (see indicators.hpp).
//
// Why D_ho and not a better-corrected D: D estimates (1/H) int min(mu(y), 0) dy from rows
// u_r ~ N(mu_r, se_r^2). For one normal observation X ~ N(mu, s^2) with s known, an unbiased
// estimator T(X) of g(mu) has E T = (T * phi_s)(mu), a convolution with the Gaussian, which is a
// real-analytic function of mu; min(mu, 0) has a kink at 0 and is not analytic, so no unbiased
// estimator of it exists, whatever correction is added. The former D adds the floor
// s / sqrt(2 pi), which makes E D = mu Phi(-mu/s) - s phi(mu/s) + s phi(0): exact at mu = 0,
// mu + 0.399 s for mu << -s (clear downward flow pushed towards zero, i.e. "absent") and
// +0.399 s for mu >> s. D_ho changes the estimand instead: the signed integral of u_y over a
// region fixed independently of the values averaged (chosen on the mirror column), which a
// linear mean estimates without bias.
#include "analysis/flow/indicators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>

namespace gs::analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double overlap(double y, double cell, double lo, double hi) {
    return std::max(0.0, std::min(hi, y + 0.5 * cell) - std::max(lo, y - 0.5 * cell));
}

double normal_cdf(double z) {
    return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

/// One-sided p-value P(Z >= z) of a normal statistic m with standard error se (se = 0: 0 or 1).
double upper_p(double m, double se) {
    if (!std::isfinite(m) || !std::isfinite(se)) return nan;
    if (se > 0) return normal_cdf(-m / se);
    return m > 0 ? 0.0 : 1.0;
}

/// 3-row running mean over the finite values (NaN where none).
std::vector<double> smooth3(const std::vector<double>& u) {
    std::vector<double> s(u.size(), nan);
    for (std::size_t r = 0; r < u.size(); ++r) {
        double a = 0;
        int n = 0;
        for (std::size_t k = r == 0 ? 0 : r - 1; k <= std::min(u.size() - 1, r + 1); ++k)
            if (std::isfinite(u[k])) {
                a += u[k];
                ++n;
            }
        if (n > 0) s[r] = a / n;
    }
    return s;
}

} // namespace

const char* presence_name(Presence p) {
    switch (p) {
    case Presence::present:
        return "present";
    case Presence::absent:
        return "absent";
    case Presence::unclear:
        break;
    }
    return "unclear";
}

std::string regime_name(Presence bulk, Presence surface) {
    if (bulk == Presence::unclear || surface == Presence::unclear) return "unclear";
    if (bulk == Presence::present)
        return surface == Presence::present ? "coexisting" : "bulk rolls only";
    return surface == Presence::present ? "surface rolls only" : "none";
}

BandMean band_mean(const Profile& p, double cell, double lo, double hi) {
    double w = 0, s = 0, v = 0, wse = 0;
    for (std::size_t r = 0; r < p.y.size(); ++r) {
        const double a = overlap(p.y[r], cell, lo, hi);
        if (!(a > 0) || !std::isfinite(p.u[r])) continue;
        w += a;
        s += a * p.u[r];
        if (std::isfinite(p.se[r])) {
            v += a * a * p.se[r] * p.se[r];
            wse += a;
        }
    }
    if (!(w > 0)) return {nan, nan, 0.0};
    return {s / w, wse > 0 ? std::sqrt(v) / wse : nan, w};
}

std::pair<double, double> return_lobe(const Profile& p, double cell, double bottom, double top) {
    const std::vector<double> us = smooth3(p.u);
    // Rows strictly inside (bottom, top), from the top down.
    std::vector<std::size_t> rows;
    for (std::size_t r = p.y.size(); r-- > 0;)
        if (p.y[r] < top && p.y[r] > bottom) rows.push_back(r);
    std::size_t k = 0;
    while (k < rows.size() && us[rows[k]] > 0) // the positive top layer continues down
        ++k;
    double best = 0, lo = nan, hi = nan;
    while (k < rows.size()) {
        if (!(us[rows[k]] < 0)) {
            ++k;
            continue;
        }
        double area = 0;
        const std::size_t first = k;
        while (k < rows.size() && us[rows[k]] < 0) {
            area += us[rows[k]] * cell;
            ++k;
        }
        if (area < best) {
            best = area;
            hi = std::min(top, p.y[rows[first]] + 0.5 * cell);
            lo = std::max(bottom, p.y[rows[k - 1]] - 0.5 * cell);
        }
    }
    return {lo, hi};
}

namespace {

/// (1/H) sum over the region of a u_r, the region chosen on `sel` (rows of running mean < 0
/// inside [lo, hi]; none: the one row of smallest running mean), evaluated on `val`. Returns
/// {value, variance, region length}.
struct Signed {
    double value = nan, var = nan, length = 0;
};
Signed signed_downward(const Profile& sel, const Profile& val, double cell, double lo, double hi) {
    Signed out;
    const double H = hi - lo;
    if (!(H > 0)) return out;
    const std::vector<double> ms = smooth3(sel.u);
    std::vector<std::size_t> region;
    std::size_t arg = sel.y.size();
    for (std::size_t r = 0; r < sel.y.size(); ++r) {
        if (!(overlap(sel.y[r], cell, lo, hi) > 0) || !std::isfinite(ms[r])) continue;
        if (ms[r] < 0) region.push_back(r);
        if (arg == sel.y.size() || ms[r] < ms[arg]) arg = r;
    }
    if (region.empty() && arg < sel.y.size()) region.push_back(arg);
    double s = 0, v = 0, len = 0;
    bool any = false, any_se = false;
    for (std::size_t r : region) {
        if (r >= val.y.size() || !std::isfinite(val.u[r])) continue;
        const double a = overlap(val.y[r], cell, lo, hi);
        any = true;
        s += a * val.u[r];
        len += a;
        if (std::isfinite(val.se[r])) {
            any_se = true;
            v += a * a * val.se[r] * val.se[r];
        }
    }
    if (!any) return out;
    out.value = s / H;
    out.var = any_se ? v / (H * H) : nan;
    out.length = len;
    return out;
}

/// Mean of a band evaluated on `val` with the lobe chosen on `sel`: {mean, variance, lo, hi}.
struct Lobe {
    double mean = nan, var = nan, lo = nan, hi = nan;
};
Lobe lobe_mean(const Profile& sel, const Profile& val, double cell, double bottom, double top) {
    Lobe out;
    const auto [lo, hi] = return_lobe(sel, cell, bottom, top);
    if (!std::isfinite(lo)) return out;
    const BandMean b = band_mean(val, cell, lo, hi);
    out.mean = b.mean;
    out.var = b.se * b.se;
    out.lo = lo;
    out.hi = hi;
    return out;
}

/// The average of the two cross-fits a (region from left, values right) and b (the reverse):
/// {mean, se}; one of them alone if the other is NaN. The two are correlated through the
/// selection (b's region depends on the values a averages, and vice versa): for zero flow and
/// regions of rows whose 3-row running mean m_r < 0, E[1(m_r < 0) u_s] = -sigma phi(0) / sqrt 3
/// for |r - s| <= 1, which gives the correlation rho = 2 phi(0)^2 = 1/pi; for flow of
/// standardised size z it is phi(z)^2 / Phi(-z), up to 0.40, and it vanishes where the regions
/// are certain. The lobe of R correlates differently. se = (sd_a + sd_b) / 2 is the
/// Cauchy-Schwarz bound, valid for any correlation: the tests keep their level everywhere and
/// are conservative under zero flow (rate Phi(-2 / sqrt((1 + 1/pi) / 2)) = 0.7 % at k = 2).
std::pair<double, double> combine(double ma, double va, double mb, double vb) {
    const bool fa = std::isfinite(ma), fb = std::isfinite(mb);
    if (fa && fb) return {0.5 * (ma + mb), 0.5 * (std::sqrt(va) + std::sqrt(vb))};
    if (fa) return {ma, std::sqrt(va)};
    if (fb) return {mb, std::sqrt(vb)};
    return {nan, nan};
}

} // namespace

double one_sided_level(double k) {
    return normal_cdf(-k);
}

ColumnIndicators column_indicators(const FoldedColumn& sc, const FoldedColumn& bc, double cell,
                                   const IndicatorSpec& spec) {
    ColumnIndicators ci;
    const double alpha = one_sided_level(spec.significance);
    ci.h_surface_col = sc.h;
    ci.h_bulk_col = bc.h;
    // A column on the centre line has no independent mirror: its regions come from itself.
    ci.cross_fitted = std::abs(sc.x - sc.x_mirror) > 1e-9 && std::abs(bc.x - bc.x_mirror) > 1e-9;

    // S: the top band of the surface column.
    const Profile& ps = sc.folded;
    const double top_lo = std::max(spec.bottom, sc.h - spec.surface_band);
    const BandMean s = band_mean(ps, cell, top_lo, sc.h);
    ci.S = s.mean;
    ci.S_se = s.se;

    // R: the return-flow lobe; its extent from the folded column, its value cross-fitted.
    const auto [rlo, rhi] = return_lobe(ps, cell, spec.bottom, top_lo);
    ci.R_lo = rlo;
    ci.R_hi = rhi;
    {
        const Lobe a =
            lobe_mean(sc.left, ci.cross_fitted ? sc.right : sc.left, cell, spec.bottom, top_lo);
        const Lobe b =
            lobe_mean(sc.right, ci.cross_fitted ? sc.left : sc.right, cell, spec.bottom, top_lo);
        std::tie(ci.R, ci.R_se) = combine(a.mean, a.var, b.mean, b.var);
    }

    // D (former): downward flow at the bulk column over (bottom, h - band), noise floor added.
    const Profile& pb = bc.folded;
    ci.D_lo = spec.bottom;
    ci.D_hi = bc.h - spec.surface_band;
    const double H = ci.D_hi - ci.D_lo;
    double dmin = 0, floor_sum = 0, var = 0, covered = 0;
    bool any_se = false;
    if (H > 0) {
        for (std::size_t r = 0; r < pb.y.size(); ++r) {
            const double a = overlap(pb.y[r], cell, ci.D_lo, ci.D_hi);
            if (!(a > 0) || !std::isfinite(pb.u[r])) continue;
            covered += a;
            dmin += a * std::min(pb.u[r], 0.0);
            const double e = pb.se[r];
            if (!std::isfinite(e)) continue;
            any_se = true;
            floor_sum += a * e / std::sqrt(2.0 * std::numbers::pi);
            const double p_neg = e > 0 ? normal_cdf(-pb.u[r] / e) : (pb.u[r] < 0 ? 1.0 : 0.0);
            var += a * a * e * e * p_neg;
        }
    }
    if (covered > 0) {
        ci.D_raw = dmin / H;
        ci.D = (dmin + floor_sum) / H;
        ci.D_se = any_se ? std::sqrt(var) / H : nan;
    } else {
        ci.D_raw = ci.D = ci.D_se = nan;
    }

    // D_ho: cross-fitted signed downward flow.
    {
        const Signed a =
            signed_downward(bc.left, ci.cross_fitted ? bc.right : bc.left, cell, ci.D_lo, ci.D_hi);
        const Signed b =
            signed_downward(bc.right, ci.cross_fitted ? bc.left : bc.right, cell, ci.D_lo, ci.D_hi);
        std::tie(ci.D_ho, ci.D_ho_se) = combine(a.value, a.var, b.value, b.var);
        const int nl = (std::isfinite(a.value) ? 1 : 0) + (std::isfinite(b.value) ? 1 : 0);
        ci.D_ho_length = nl > 0 ? (a.length + b.length) / nl : 0.0;
    }

    // One-sided p-values and the single-test presences.
    ci.p_S = upper_p(ci.S, ci.S_se);
    ci.p_R = upper_p(-ci.R, ci.R_se);
    ci.p_D = upper_p(-ci.D_ho, ci.D_ho_se);
    const bool rs = ci.p_S < alpha, rr = ci.p_R < alpha, rd = ci.p_D < alpha;
    if (std::isnan(ci.p_S))
        ci.surface = Presence::unclear;
    else if (!rs)
        ci.surface = Presence::absent;
    else
        ci.surface = rr ? Presence::present : Presence::unclear;
    ci.bulk = std::isnan(ci.p_D) ? Presence::unclear : rd ? Presence::present : Presence::absent;
    ci.regime = regime_name(ci.bulk, ci.surface);
    return ci;
}

std::vector<bool> benjamini_hochberg(const std::vector<double>& p, double q) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!std::isnan(p[i])) idx.push_back(i);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
    // m counts every test, the NaN ones too (they could not be rejected, but were made).
    const double m = static_cast<double>(p.size());
    std::size_t last = 0; // number rejected: the largest i with p_(i) <= i q / m
    for (std::size_t i = 0; i < idx.size(); ++i)
        if (p[idx[i]] <= static_cast<double>(i + 1) * q / m) last = i + 1;
    std::vector<bool> out(p.size(), false);
    for (std::size_t i = 0; i < last; ++i)
        out[idx[i]] = true;
    return out;
}

double control_presences(const std::vector<ColumnIndicators*>& runs, double alpha) {
    std::vector<double> p;
    for (const ColumnIndicators* c : runs) {
        p.push_back(c->p_S);
        p.push_back(c->p_R);
        p.push_back(c->p_D);
    }
    const std::vector<bool> rej = benjamini_hochberg(p, alpha);
    double threshold = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (rej[i]) threshold = std::max(threshold, p[i]);
    for (std::size_t k = 0; k < runs.size(); ++k) {
        ColumnIndicators& c = *runs[k];
        const bool rs = rej[3 * k], rr = rej[3 * k + 1], rd = rej[3 * k + 2];
        if (std::isnan(c.p_S))
            c.surface = Presence::unclear;
        else if (!rs)
            c.surface = Presence::absent;
        else
            c.surface = rr ? Presence::present : Presence::unclear;
        c.bulk = std::isnan(c.p_D) ? Presence::unclear : rd ? Presence::present : Presence::absent;
        c.regime = regime_name(c.bulk, c.surface);
    }
    return threshold;
}

} // namespace gs::analysis
