// The smooth-step fit of an order parameter against ln gamma_n (step_fit.hpp).
#include "analysis/order/step_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace gs::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The width is bounded to [w_min, w_max] through a logistic map of the free parameter u: a step
// much narrower than the grid spacing cannot be told from a jump between two grid values, and
// one much wider than the data is a straight line; unbounded, either sends the fit to the edge.
struct Bounds {
    double w_min = 0, w_max = 0;
    double width(double u) const { return w_min + (w_max - w_min) / (1 + std::exp(-u)); }
    double dwidth(double u) const {
        const double s = 1 / (1 + std::exp(-u));
        return (w_max - w_min) * s * (1 - s);
    }
};

struct Data {
    const std::vector<CurvePoint>* pts = nullptr;
    std::vector<double> y; // the values being fitted (the data or a Monte Carlo draw)
    Bounds bounds;
};

int residuals(const gsl_vector* p, void* params, gsl_vector* f) {
    const Data& d = *static_cast<const Data*>(params);
    const double m = gsl_vector_get(p, 0), a = gsl_vector_get(p, 1), x0 = gsl_vector_get(p, 2);
    const double w = d.bounds.width(gsl_vector_get(p, 3));
    for (std::size_t i = 0; i < d.y.size(); ++i)
        gsl_vector_set(f, i, step_value(m, a, x0, w, (*d.pts)[i].x) - d.y[i]);
    return GSL_SUCCESS;
}

int jacobian(const gsl_vector* p, void* params, gsl_matrix* J) {
    const Data& d = *static_cast<const Data*>(params);
    const double a = gsl_vector_get(p, 1), x0 = gsl_vector_get(p, 2), u = gsl_vector_get(p, 3);
    const double w = d.bounds.width(u), dw = d.bounds.dwidth(u);
    for (std::size_t i = 0; i < d.y.size(); ++i) {
        const double z = ((*d.pts)[i].x - x0) / w;
        const double t = std::tanh(z), sech2 = 1 - t * t;
        gsl_matrix_set(J, i, 0, 1);
        gsl_matrix_set(J, i, 1, t);
        gsl_matrix_set(J, i, 2, -a * sech2 / w);
        gsl_matrix_set(J, i, 3, -a * sech2 * z / w * dw);
    }
    return GSL_SUCCESS;
}

struct Params {
    double m = 0, a = 0, x0 = 0, u = 0;
    double chi2 = std::numeric_limits<double>::infinity();
    bool ok = false;
};

// One weighted fit from a start; the weights are 1 / se^2 of the points.
Params solve(Data& data, const std::vector<double>& weights, const Params& start) {
    const std::size_t n = data.y.size();
    gsl_multifit_nlinear_fdf fdf{};
    fdf.f = residuals;
    fdf.df = jacobian;
    fdf.fvv = nullptr;
    fdf.n = n;
    fdf.p = 4;
    fdf.params = &data;
    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace* ws =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, 4);
    double p0[4] = {start.m, start.a, start.x0, start.u};
    gsl_vector_view pv = gsl_vector_view_array(p0, 4);
    std::vector<double> wt = weights;
    gsl_vector_view wv = gsl_vector_view_array(wt.data(), n);
    Params out;
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    if (gsl_multifit_nlinear_winit(&pv.vector, &wv.vector, &fdf, ws) == GSL_SUCCESS) {
        int info = 0;
        const int status =
            gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, ws);
        const gsl_vector* p = gsl_multifit_nlinear_position(ws);
        const gsl_vector* f = gsl_multifit_nlinear_residual(ws); // weighted residuals
        double chi2 = 0;
        gsl_blas_ddot(f, f, &chi2);
        out.m = gsl_vector_get(p, 0);
        out.a = gsl_vector_get(p, 1);
        out.x0 = gsl_vector_get(p, 2);
        out.u = gsl_vector_get(p, 3);
        out.chi2 = chi2;
        // GSL_EMAXITER leaves a usable position when the trust region stalls at a flat minimum.
        out.ok = (status == GSL_SUCCESS || status == GSL_EMAXITER) && std::isfinite(chi2) &&
                 std::isfinite(out.x0) && std::isfinite(out.a);
    }
    gsl_set_error_handler(old);
    gsl_multifit_nlinear_free(ws);
    return out;
}

// The best of a few starts (the step's centre at the quartiles of the x range): a single start
// can settle on the wrong side of a flat stretch.
Params best_fit(Data& data, const std::vector<double>& weights, double x_lo, double x_hi,
                const Params* warm) {
    Params best;
    std::vector<Params> starts;
    if (warm) starts.push_back(*warm);
    const double y_lo = data.y.front(), y_hi = data.y.back();
    for (double q : {0.5, 0.25, 0.75}) {
        Params s;
        s.m = 0.5 * (y_lo + y_hi);
        s.a = 0.5 * (y_hi - y_lo);
        if (s.a == 0) s.a = 1e-6;
        s.x0 = x_lo + q * (x_hi - x_lo);
        s.u = -1; // a width near a quarter of the range's bound
        starts.push_back(s);
    }
    for (const Params& s : starts) {
        const Params p = solve(data, weights, s);
        if (p.ok && p.chi2 < best.chi2) best = p;
        if (warm && p.ok) break; // a warm start from the data's fit is enough for a redraw
    }
    return best;
}

} // namespace

std::vector<CurvePoint> usable_points(const std::vector<CurvePoint>& points) {
    std::vector<CurvePoint> pts;
    for (const CurvePoint& p : points)
        if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.se) && p.se > 0)
            pts.push_back(p);
    std::sort(pts.begin(), pts.end(),
              [](const CurvePoint& a, const CurvePoint& b) { return a.x < b.x; });
    return pts;
}

double sample_quantile(std::vector<double> v, double q) {
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto i = static_cast<std::size_t>(pos);
    if (i + 1 >= v.size()) return v.back();
    return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

double step_value(double m, double d, double x0, double w, double x) {
    return m + d * std::tanh((x - x0) / w);
}

StepFit fit_step(const std::vector<CurvePoint>& input, const StepFitSpec& spec) {
    StepFit r;
    const std::vector<CurvePoint> pts = usable_points(input);
    if (pts.size() < 5) {
        r.note = "fewer than 5 grid values with a value and a standard error";
        return r;
    }
    r.x_min = pts.front().x;
    r.x_max = pts.back().x;
    const double range = r.x_max - r.x_min;
    double min_spacing = range;
    for (std::size_t i = 1; i < pts.size(); ++i)
        min_spacing = std::min(min_spacing, pts[i].x - pts[i - 1].x);
    if (!(range > 0) || !(min_spacing > 0)) {
        r.note = "the grid values are not distinct";
        return r;
    }
    Data data;
    data.pts = &pts;
    data.bounds = Bounds{0.25 * min_spacing, range};
    std::vector<double> weights;
    for (const CurvePoint& p : pts) {
        data.y.push_back(p.y);
        weights.push_back(1 / (p.se * p.se));
    }
    const Params fit = best_fit(data, weights, r.x_min, r.x_max, nullptr);
    if (!fit.ok) {
        r.note = "the least-squares fit did not converge";
        return r;
    }
    r.ok = true;
    r.dof = static_cast<int>(pts.size()) - 4;
    r.chi2 = fit.chi2;
    r.birge = r.dof > 0 ? std::max(1.0, std::sqrt(fit.chi2 / r.dof)) : 1.0;
    const double f = spec.onset_fraction;
    auto derived = [&](const Params& p, double* out) {
        const double w = data.bounds.width(p.u);
        out[0] = p.x0;
        out[1] = w;
        out[2] = p.m - p.a;
        out[3] = p.m + p.a;
        // The fraction f of the rise from the low-x plateau (sign of a decides which side).
        const double s = std::atanh(2 * f - 1);
        out[4] = p.x0 + w * s;
        out[5] = p.x0 - w * s;
        out[6] = std::abs(p.m) < std::abs(p.a) ? p.x0 + w * std::atanh(-p.m / p.a) : kNaN;
    };
    double best[7];
    derived(fit, best);
    // Monte Carlo: redraw each point from its (scaled) error and refit from the data's fit.
    std::mt19937_64 rng(spec.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<std::vector<double>> samples(7);
    int zero_missing = 0, centre_in = 0, zero_in = 0;
    for (int k = 0; k < spec.draws; ++k) {
        for (std::size_t i = 0; i < pts.size(); ++i)
            data.y[i] = pts[i].y + r.birge * pts[i].se * normal(rng);
        const Params p = best_fit(data, weights, r.x_min, r.x_max, &fit);
        if (!p.ok) {
            ++r.failed_draws;
            continue;
        }
        double v[7];
        derived(p, v);
        for (int j = 0; j < 7; ++j)
            if (std::isfinite(v[j])) samples[static_cast<std::size_t>(j)].push_back(v[j]);
        if (!std::isfinite(v[6])) ++zero_missing;
        centre_in += v[0] >= r.x_min && v[0] <= r.x_max;
        zero_in += std::isfinite(v[6]) && v[6] >= r.x_min && v[6] <= r.x_max;
    }
    const double tail = 0.5 * (1 - spec.confidence);
    Estimate* est[7] = {&r.centre, &r.width, &r.low, &r.high, &r.onset_low, &r.onset_high, &r.zero};
    for (int j = 0; j < 7; ++j) {
        Estimate& e = *est[j];
        e.value = best[j];
        const auto& s = samples[static_cast<std::size_t>(j)];
        e.lo = sample_quantile(s, tail);
        e.hi = sample_quantile(s, 1 - tail);
    }
    // A crossing of zero that a tail's worth of draws do not have is not located.
    const int good = spec.draws - r.failed_draws;
    r.centre_in_grid = good > 0 ? static_cast<double>(centre_in) / good : 0.0;
    r.zero_in_grid = good > 0 ? static_cast<double>(zero_in) / good : 0.0;
    if (good > 0 && zero_missing > tail * good) r.zero = {kNaN, kNaN, kNaN};
    r.centre_inside = r.centre.lo >= r.x_min && r.centre.hi <= r.x_max;
    if (r.failed_draws > 0)
        r.note = std::to_string(r.failed_draws) + " of " + std::to_string(spec.draws) +
                 " Monte Carlo refits did not converge";
    return r;
}

} // namespace gs::analysis
