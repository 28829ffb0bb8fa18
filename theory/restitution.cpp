// Exact two-body viscoelastic Hertz collision (docs/model.md §2.1, §2.5: GSL rk8pd with events
// bisected on the step), the [MP11] Pade and the series in v* (§2.2), the paper's eta (§2.3),
// and the elastic Hertz contact time and maximum overlap (§3).
#include "theory/restitution.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_gamma.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gs::theory {
namespace {

using State = std::array<double, 2>; // (s, s') in elastic units

void require_positive(double x, const char* what) {
    if (!(x > 0.0) || !std::isfinite(x))
        throw std::invalid_argument(std::string("gs::theory: ") + what +
                                    " must be positive and finite");
}

void require_non_negative(double x, const char* what) {
    if (!(x >= 0.0) || !std::isfinite(x))
        throw std::invalid_argument(std::string("gs::theory: ") + what +
                                    " must be non-negative and finite");
}

void validate(const Contact& c) {
    require_positive(c.y_eff, "y_eff");
    require_non_negative(c.gamma_n, "gamma_n");
    require_positive(c.reff, "reff");
    require_positive(c.meff, "meff");
}

// rho_H = (2/3) y_eff sqrt(reff) (§1.3).
double rho_h(double y_eff, double reff) {
    return 2.0 / 3.0 * y_eff * std::sqrt(reff);
}

// (4/5) B(2/5,1/2) (5/4)^{2/5}: t_c in units of (m_eff/rho_H)^{2/5} v^{-1/5} (§3), i.e. the
// elastic contact time in the units X/v0 of exact_collision.
double elastic_time_constant() {
    static const double k = 0.8 * gsl_sf_beta(0.4, 0.5) * std::pow(1.25, 0.4);
    return k;
}

// C1 = 2^{-1/5} 5^{-2/5} sqrt(pi) Gamma(3/5)/Gamma(21/10) [R99] = -h_2 (§2.2).
double c1() {
    static const double k = std::pow(2.0, -0.2) * std::pow(5.0, -0.4) *
                            std::sqrt(std::numbers::pi) * gsl_sf_gamma(0.6) / gsl_sf_gamma(2.1);
    return k;
}

struct StepFree {
    void operator()(gsl_odeiv2_step* p) const { gsl_odeiv2_step_free(p); }
};
struct ControlFree {
    void operator()(gsl_odeiv2_control* p) const { gsl_odeiv2_control_free(p); }
};
struct EvolveFree {
    void operator()(gsl_odeiv2_evolve* p) const { gsl_odeiv2_evolve_free(p); }
};

// s'' = -sqrt(s) (s + c s') (§2.1 in elastic units). The unclamped force is used throughout:
// the clamped law equals it until its end event F_N = 0, so the rhs stays smooth for s > 0.
// s <= 0 is free flight (only reached inside the step that crosses the unclamped end).
int rhs(double /*t*/, const double y[], double f[], void* params) {
    const double c = *static_cast<const double*>(params);
    const double s = y[0] > 0.0 ? y[0] : 0.0;
    f[0] = y[1];
    f[1] = -std::sqrt(s) * (s + c * y[1]);
    return GSL_SUCCESS;
}

struct Event {
    double dt; // time after the start of the step
    State y;
};

// Locates the sign change of g within the accepted step [t0, t0 + dt] (g > 0 at t0, g <= 0 at
// t0 + dt) by bisection, each trial a single rk8pd step of the trial length from (t0, y0).
template <class G>
Event bisect(gsl_odeiv2_step* trial, const gsl_odeiv2_system& sys, double t0, const State& y0,
             double dt, G g) {
    auto state_at = [&](double h) {
        State y = y0;
        State err{};
        gsl_odeiv2_step_reset(trial);
        if (gsl_odeiv2_step_apply(trial, t0, h, y.data(), err.data(), nullptr, nullptr, &sys) !=
            GSL_SUCCESS)
            throw std::runtime_error("gs::theory::exact_collision: trial step failed");
        return y;
    };
    double lo = 0.0;
    double hi = dt;
    while (hi - lo > 1e-13 * (t0 + hi)) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        if (g(state_at(mid)) > 0.0)
            lo = mid;
        else
            hi = mid;
    }
    const double h = 0.5 * (lo + hi);
    return {h, state_at(h)};
}

} // namespace

CollisionResult exact_collision(const Contact& c, double v0) {
    validate(c);
    require_positive(v0, "v0");

    // Elastic units: xi = X s, t = (X/v0) tau turn m_eff xi'' = -F_N into s'' = -sqrt(s)(s + c s')
    // with s(0) = 0, s'(0) = 1 and c = 1.5 B v0/X (= v*^2, §2.2).
    const double k = rho_h(c.y_eff, c.reff) / c.meff;
    const double x_unit = std::pow(v0 * v0 / k, 0.4);
    const double t_unit = x_unit / v0;
    double damping = 1.5 * (c.gamma_n / c.y_eff) / t_unit;
    gsl_odeiv2_system sys{rhs, nullptr, 2, &damping};

    const double tc = elastic_time_constant();
    std::unique_ptr<gsl_odeiv2_step, StepFree> step(
        gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2));
    std::unique_ptr<gsl_odeiv2_step, StepFree> trial(
        gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2));
    std::unique_ptr<gsl_odeiv2_control, ControlFree> control(
        gsl_odeiv2_control_y_new(1e-12, 1e-12));
    std::unique_ptr<gsl_odeiv2_evolve, EvolveFree> evolve(gsl_odeiv2_evolve_alloc(2));
    if (!step || !trial || !control || !evolve)
        throw std::runtime_error("gs::theory::exact_collision: GSL allocation failed");

    // Clamped: F_N = sqrt(s)(s + c s') reaches 0 while separating; unclamped: s reaches 0.
    auto end_value = [&](const State& y) { return c.clamp ? y[0] + damping * y[1] : y[0]; };

    // sqrt(s) makes the rhs non-smooth at t = 0: start at t_c/1e4 and let the control shrink it.
    double h = tc / 1e4;
    double t = 0.0;
    State y{0.0, 1.0};
    bool past_max = false;
    double s_max = 0.0;
    constexpr long max_steps = 10'000'000;
    for (long n = 0; n < max_steps; ++n) {
        // Before the maximum, and while waiting for the clamped end (s + c s' need not fall
        // monotonically), cap the step so no sign change is stepped over. After the maximum s
        // decreases monotonically (s' = 0 gives s'' = -s^{3/2} < 0), so the unclamped relaxation
        // needs no cap.
        const double hmax = (past_max && !c.clamp) ? 1e6 * tc : tc / 100.0;
        const double t0 = t;
        const State y0 = y;
        if (gsl_odeiv2_evolve_apply(evolve.get(), control.get(), step.get(), &sys, &t, t + hmax, &h,
                                    y.data()) != GSL_SUCCESS)
            throw std::runtime_error("gs::theory::exact_collision: integration failed");
        if (!past_max && y[1] <= 0.0) {
            const Event e =
                bisect(trial.get(), sys, t0, y0, t - t0, [](const State& z) { return z[1]; });
            s_max = e.y[0];
            past_max = true;
        }
        if (past_max && end_value(y) <= 0.0) {
            const Event e = bisect(trial.get(), sys, t0, y0, t - t0, end_value);
            return {-e.y[1], (t0 + e.dt) * t_unit, s_max * x_unit};
        }
    }
    throw std::runtime_error("gs::theory::exact_collision: no end of contact after 1e7 steps");
}

double beta(const Contact& c) {
    validate(c);
    return 1.5 * (c.gamma_n / c.y_eff) * std::pow(rho_h(c.y_eff, c.reff) / c.meff, 0.4);
}

double vstar(const Contact& c, double v0) {
    require_positive(v0, "v0");
    return std::sqrt(beta(c)) * std::pow(v0, 0.1);
}

double pade_restitution(double vstar) {
    require_non_negative(vstar, "vstar");
    const double v = vstar;
    const double num = 1.0 + v * (1.07232 + v * (0.574198 + v * 0.141552));
    const double den =
        1.0 + v * (1.07232 +
                   v * (1.72765 + v * (1.37842 + v * (1.19449 + v * (0.467273 + v * 0.235585)))));
    return num / den;
}

double series_restitution(double vstar, int order) {
    require_non_negative(vstar, "vstar");
    if (order < 0 || order > 9)
        throw std::invalid_argument("gs::theory::series_restitution: order must be in [0, 9]");
    const double h[10] = {1.0,    0.0,     -c1(),   0.0,    0.6 * c1() * c1(),
                          0.2667, -0.5229, -0.4614, 0.3487, 0.4524};
    double sum = 0.0;
    for (int k = order; k >= 0; --k)
        sum = sum * vstar + h[k];
    return sum;
}

double paper_eta(const Contact& c, double v0) {
    validate(c);
    require_positive(v0, "v0");
    const double b = c.gamma_n / c.y_eff;
    const double tau = 1.5 * b;
    // tau v0/l with 1/l = (sqrt(reff) B gamma_n / ((1/3) m_eff))^2, finite for gamma_n = 0.
    const double inv_sqrt_l = std::sqrt(c.reff) * b * c.gamma_n / (c.meff / 3.0);
    return 1.78 * std::pow(tau * v0 * inv_sqrt_l * inv_sqrt_l, 0.2);
}

double hertz_contact_time(double y_eff, double reff, double meff, double v) {
    require_positive(y_eff, "y_eff");
    require_positive(reff, "reff");
    require_positive(meff, "meff");
    require_positive(v, "v");
    return elastic_time_constant() * std::pow(meff / rho_h(y_eff, reff), 0.4) * std::pow(v, -0.2);
}

double hertz_max_overlap(double y_eff, double reff, double meff, double v) {
    require_positive(y_eff, "y_eff");
    require_positive(reff, "reff");
    require_positive(meff, "meff");
    require_positive(v, "v");
    return std::pow(1.25 * meff * v * v / rho_h(y_eff, reff), 0.4);
}

Contact sphere_pair(double y_eff, double gamma_n, double density, double r1, double r2, bool wall,
                    bool clamp) {
    require_positive(y_eff, "y_eff");
    require_non_negative(gamma_n, "gamma_n");
    require_positive(density, "density");
    require_positive(r1, "r1");
    require_positive(r2, "r2");
    const double m1 = density * 4.0 / 3.0 * std::numbers::pi * r1 * r1 * r1;
    const double m2 = density * 4.0 / 3.0 * std::numbers::pi * r2 * r2 * r2;
    return Contact{y_eff, gamma_n, r1 * r2 / (r1 + r2), wall ? m1 : m1 * m2 / (m1 + m2), clamp};
}

} // namespace gs::theory
