// Column indicators S, R, D and the per-run regime (see indicators.hpp).
#include "analysis/transitions/indicators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gs::analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double overlap(double y, double cell, double lo, double hi) {
    return std::max(0.0, std::min(hi, y + 0.5 * cell) - std::max(lo, y - 0.5 * cell));
}

double normal_cdf(double z) {
    return 0.5 * std::erfc(-z / std::numbers::sqrt2);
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

ColumnIndicators column_indicators(const FoldedColumn& sc, const FoldedColumn& bc, double cell,
                                   const IndicatorSpec& spec) {
    ColumnIndicators ci;
    const double k = spec.significance;
    ci.h_surface_col = sc.h;
    ci.h_bulk_col = bc.h;

    // S: the top band of the surface column.
    const Profile& ps = sc.folded;
    const double top_lo = std::max(spec.bottom, sc.h - spec.surface_band);
    const BandMean s = band_mean(ps, cell, top_lo, sc.h);
    ci.S = s.mean;
    ci.S_se = s.se;

    // R: below the positive top layer, a band as thick as that layer (at least the top band).
    ci.R = ci.R_se = ci.R_lo = ci.R_hi = nan;
    const std::vector<double> us = smooth3(ps.u);
    double y0 = nan;
    for (std::size_t r = ps.y.size(); r-- > 0;) {
        if (ps.y[r] >= top_lo) continue;
        if (ps.y[r] <= spec.bottom) break;
        if (!(us[r] > 0)) {
            y0 = std::min(top_lo, ps.y[r] + 0.5 * cell);
            break;
        }
    }
    if (std::isfinite(y0)) {
        const double t = std::max(sc.h - y0, spec.surface_band);
        ci.R_hi = y0;
        ci.R_lo = std::max(spec.bottom, y0 - t);
        const BandMean rb = band_mean(ps, cell, ci.R_lo, ci.R_hi);
        ci.R = rb.mean;
        ci.R_se = rb.se;
    }

    // D: downward flow at the bulk column over (bottom, h - band), debiased.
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

    // Presences.
    if (!std::isfinite(ci.S) || !std::isfinite(ci.S_se))
        ci.surface = Presence::unclear;
    else if (!(ci.S > k * ci.S_se))
        ci.surface = Presence::absent;
    else if (std::isfinite(ci.R) && std::isfinite(ci.R_se) && ci.R < -k * ci.R_se)
        ci.surface = Presence::present;
    else
        ci.surface = Presence::unclear;
    if (!std::isfinite(ci.D) || !std::isfinite(ci.D_se))
        ci.bulk = Presence::unclear;
    else
        ci.bulk = ci.D < -k * ci.D_se ? Presence::present : Presence::absent;
    ci.regime = regime_name(ci.bulk, ci.surface);
    return ci;
}

} // namespace gs::analysis
