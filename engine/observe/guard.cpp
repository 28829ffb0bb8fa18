// The stability guard's diagnosis (see guard.hpp): the deepest overlap relative to its limit
// (pair lists and flat walls) or the first non-finite or lost grain, with the dt advice.
#include "engine/observe/guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "theory/restitution.hpp"

namespace gs::engine {

namespace {

/// A contact lasting at least this many steps of its Hertz contact time is resolved; the
/// suggested dt resolves the offending contact in as many steps.
constexpr double kResolvedSteps = 50;
/// Without another bound, the suggested dt halves the step.
constexpr double kDefaultDtFactor = 0.5;
/// Elastic energy of a Hertz contact, (2/5) k sqrt(R_eff) xi^{5/2} (docs/model.md §1.3).
constexpr double kHertzEnergyFactor = 0.4;
/// The contact recipe's k is (2/3) y_eff; the contact time takes y_eff.
constexpr double kYeffPerK = 1.5;
/// Lowest impact speed (cm/s) the contact time is evaluated at (a resting contact has none).
constexpr double kMinImpactSpeed = 1.0;

std::string fmt(const char* f, auto... a) {
    char buf[512];
    std::snprintf(buf, sizeof buf, f, a...);
    return buf;
}

/// The message body after "stopped the run at ...: " and the advice it implies.
struct Diagnosis {
    std::string what;
    double suggest = 0;    // s, the dt to suggest
    bool resolved = false; // the offending contact is resolved in time: no dt advice
    bool above = false;    // the offending grain is far above the side walls: no dt advice
};

/// A grain this far (cm, in units of its radius) above the top of the particle-lined walls is
/// not in the bed: it was thrown out of it and is flying among the few fast grains above the
/// walls (docs/validation.md, "A hot gas above the bed").
constexpr double kAboveWallsRadii = 4;

/// The advice for an overlap of grain i far above the side walls: its impact is a physical one at
/// the speed it brought along (thrown up, or accelerated further between the two shaken flat
/// walls, and falling back), so the overlap limit is what fits, not a smaller step.
std::string above_walls(const System& sys, const GuardLimits& limits, std::size_t i, double v0,
                        bool damping_unstable, Diagnosis& d) {
    const Particles& p = sys.p;
    // Above the bed too: a bed taller than its lining has grains above the walls that were never
    // thrown. The bed's top is taken as twice the median grain height (a uniform bed).
    std::vector<double> y(p.y.begin(), p.y.begin() + p.ng);
    std::nth_element(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(y.size() / 2), y.end());
    const double bed_top = y.empty() ? 0.0 : 2.0 * y[y.size() / 2];
    const double above = std::max(limits.wall_top, bed_top) + kAboveWallsRadii * p.radius[i];
    if (damping_unstable || !(p.y[i] > above)) return "";
    d.above = true;
    const double peak = sys.drive.amplitude * sys.drive.omega;
    return fmt("; the grain is %.4g cm above the top of the side walls (y = %.4g): it was thrown "
               "far out of the bed and hit at ~%.0f cm/s (%.2g times the drive's peak speed %.4g "
               "cm/s), a physical impact of the few fast grains above the walls, not an "
               "instability (docs/validation.md, \"A hot gas above the bed\"); a smaller dt does "
               "not make it shallower: raise guard.max_overlap_fraction (at most 2), or keep "
               "grains below the wall top (a taller container.wall_height, or a gentler "
               "drive.amplitude)",
               p.y[i] - limits.wall_top, limits.wall_top, v0, peak > 0 ? v0 / peak : 0.0, peak);
}

/// Whether the offending contact is resolved: its Hertz contact time at the impact speed that
/// the stored elastic energy implies, in steps. A resolved contact this deep is a physical
/// impact, not an instability: a smaller dt would not help.
std::string resolution(const System& sys, bool damping_unstable, double reff, double meff,
                       double xi, double vn, Diagnosis& d, double* impact = nullptr) {
    const double k_r = contact::hertz_k(*sys.recipe) * std::sqrt(reff);
    const double v0 =
        std::sqrt(vn * vn + 2.0 * kHertzEnergyFactor * k_r * std::pow(xi, 2.5) / meff);
    if (impact) *impact = v0;
    const double tc = theory::hertz_contact_time(kYeffPerK * contact::hertz_k(*sys.recipe), reff,
                                                 meff, std::max(v0, kMinImpactSpeed));
    d.suggest = std::min(d.suggest, tc / kResolvedSteps);
    const double steps = tc / sys.dt;
    d.resolved = steps >= kResolvedSteps && !damping_unstable;
    return fmt("; the contact is %s: impact speed ~%.4g cm/s from its elastic energy, "
               "Hertz contact time %.3g ms = %.0f steps%s",
               steps >= kResolvedSteps ? "resolved" : "under-resolved", v0, 1e3 * tc, steps,
               d.resolved ? ", so the overlap is physical: raise "
                            "guard.max_overlap_fraction (at most 2) rather than lower dt"
                          : "");
}

/// The deepest overlap relative to its limit, among the listed pairs and the flat walls.
void diagnose_overlap(const System& sys, const GuardLimits& limits, bool damping_unstable,
                      Diagnosis& d) {
    const Particles& p = sys.p;
    const double t = sys.time();
    const double xb = sys.drive.x(t);
    double worst = 0;
    std::size_t wi = 0, wj = 0;
    double wxi = 0, wlim = 0, wv = 0;
    bool wall = false;
    for (const PairList* L : {&sys.nl.grain_pairs(), &sys.nl.wall_pairs()}) {
        for (std::size_t k = 0; k < L->size(); ++k) {
            const auto i = static_cast<std::size_t>(L->i[k]);
            const auto j = static_cast<std::size_t>(L->j[k]);
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
            const double xi = L->rsum[k] - std::sqrt(dx * dx + dy * dy);
            const double r = xi / L->c[k].xi_lim;
            if (r > worst) {
                worst = r;
                wi = i;
                wj = j;
                wxi = xi;
                wlim = L->c[k].xi_lim;
                wall = L == &sys.nl.wall_pairs();
                wv = std::hypot(p.vx[i] - p.vx[j], p.vy[i] - p.vy[j]);
            }
        }
    }
    const FlatWalls& fw = sys.nl.flat();
    double plane_worst = 0, plane_xi = 0, plane_lim = 0;
    std::size_t plane_i = 0;
    bool plane_floor = false;
    for (int side = 0; side < 3; ++side) {
        if (side < 2 ? !fw.enabled : !fw.floor) continue;
        {
            const PlaneList& L = side == 0   ? sys.nl.left_plane()
                                 : side == 1 ? sys.nl.right_plane()
                                             : sys.nl.floor_plane();
            for (std::size_t k = 0; k < L.i.size(); ++k) {
                const auto i = static_cast<std::size_t>(L.i[k]);
                const double xi = p.radius[i] - fw.distance(side, p.x[i] - xb, p.y[i]);
                if (xi / L.c[k].xi_lim > plane_worst) {
                    plane_worst = xi / L.c[k].xi_lim;
                    plane_i = i;
                    plane_xi = xi;
                    plane_lim = L.c[k].xi_lim;
                    plane_floor = side == 2;
                }
            }
        }
    }
    // The kernel saw the overlap at the force evaluation (Gear-6: the predicted state); the
    // corrected state may sit a little below the limit, so report the largest ratio found.
    const char* verb = std::max(worst, plane_worst) > 1.0
                           ? "exceeds the limit"
                           : "is deepest after the step (the predicted state exceeded its "
                             "limit), limit";
    if (plane_worst > worst) {
        const double vn = plane_floor ? p.vy[plane_i] : p.vx[plane_i] - sys.drive.v(t);
        d.what = fmt("overlap xi = %.4g cm %s %.4g cm between grain %zu "
                     "(R = %.3g, at x = %.4g, y = %.4g in the box, speed %.4g cm/s) and %s",
                     plane_xi, verb, plane_lim, plane_i, p.radius[plane_i], p.x[plane_i] - xb,
                     p.y[plane_i], std::hypot(p.vx[plane_i], p.vy[plane_i]),
                     plane_floor ? "the flat floor" : "a flat wall");
        double v0 = 0;
        d.what += resolution(sys, damping_unstable, p.radius[plane_i], p.mass[plane_i], plane_xi,
                             vn, d, &v0);
        d.what += above_walls(sys, limits, plane_i, v0, damping_unstable, d);
    } else if (worst > 0) {
        d.what = fmt("overlap xi = %.4g cm %s %.4g cm between grain %zu "
                     "(R = %.3g, at x = %.4g, y = %.4g in the box) and %s %zu (R = %.3g); "
                     "relative speed %.4g cm/s",
                     wxi, verb, wlim, wi, p.radius[wi], p.x[wi] - xb, p.y[wi],
                     wall ? "wall particle" : "grain", wj, p.radius[wj], wv);
        const double mi = p.mass[wi], mj = p.mass[wj];
        const double meff = wall ? mi : mi * mj / (mi + mj);
        const double reff = p.radius[wi] * p.radius[wj] / (p.radius[wi] + p.radius[wj]);
        const double dist = std::hypot(p.x[wi] - p.x[wj], p.y[wi] - p.y[wj]);
        const double vn = dist > 0 ? ((p.vx[wi] - p.vx[wj]) * (p.x[wi] - p.x[wj]) +
                                      (p.vy[wi] - p.vy[wj]) * (p.y[wi] - p.y[wj])) /
                                         dist
                                   : wv;
        double v0 = 0;
        d.what += resolution(sys, damping_unstable, reff, meff, wxi, vn, d, &v0);
        d.what += above_walls(sys, limits, wi, v0, damping_unstable, d);
    } else {
        d.what = "overlap beyond the guard limit (contact not found after the step)";
    }
}

/// The first grain with a non-finite state or outside the limits.
void diagnose_lost(const System& sys, const GuardLimits& limits, bool damping_unstable,
                   Diagnosis& d) {
    const Particles& p = sys.p;
    const double xb = sys.drive.x(sys.time());
    for (Index i = 0; i < p.ng; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const double xc = p.x[u] - xb;
        if (!(std::isfinite(xc) && std::isfinite(p.y[u]) && std::isfinite(p.vx[u]) &&
              std::isfinite(p.vy[u]))) {
            d.what = fmt("grain %zu has a non-finite state (x = %g, y = %g, vx = %g, vy = %g): "
                         "the integration diverged",
                         u, p.x[u], p.y[u], p.vx[u], p.vy[u]);
            return;
        }
        const bool inside_x = xc >= limits.x_min && xc <= limits.x_max;
        if (!(inside_x && p.y[u] >= limits.y_min && p.y[u] <= limits.y_max)) {
            d.what = fmt("grain %zu left the box: at x = %.4g, y = %.4g (container frame), "
                         "allowed x in [%.4g, %.4g], y in [%.4g, %.4g], speed %.4g cm/s",
                         u, xc, p.y[u], limits.x_min, limits.x_max, limits.y_min, limits.y_max,
                         std::hypot(p.vx[u], p.vy[u]));
            // Through a side wall below its top: between two wall particles. The bed's load
            // can press a soft grain through the lining at any step (an 80 g shake does).
            if (!inside_x && p.y[u] <= limits.wall_top && !damping_unstable)
                d.what += fmt("; it went through the particle-lined side wall (below its top "
                              "at y = %.4g): if the bed pressed it through rather than shot "
                              "it, a denser lining (container.wall_gap < 0) holds it where a "
                              "smaller dt does not",
                              limits.wall_top);
            return;
        }
    }
}

} // namespace

void diagnose_trip(const System& sys, const GuardLimits& limits, const char* integrator,
                   GuardCause cause) {
    Diagnosis d;
    d.suggest = kDefaultDtFactor * sys.dt;
    // Outside the integrator's damping-stability interval no contact is "physical": the scheme
    // itself diverges (Gear-6 at lambda dt > 0.163 shoots grains off at 100x the drive speed).
    const double lambda_dt = limits.damping_rate * sys.dt;
    const bool damping_unstable = limits.damping_limit > 0 && lambda_dt > limits.damping_limit;
    const std::string damping_note =
        damping_unstable
            ? fmt("; dt is outside the %s damping-stability interval (lambda dt < %.3g; the "
                  "largest damping rate lambda = %.3g /s gives lambda dt = %.3g): the integration "
                  "is unstable",
                  integrator, limits.damping_limit, limits.damping_rate, lambda_dt)
            : std::string();
    if (damping_unstable)
        d.suggest = std::min(d.suggest, limits.damping_limit / limits.damping_rate);
    switch (cause) {
    case GuardCause::overlap:
        diagnose_overlap(sys, limits, damping_unstable, d);
        break;
    case GuardCause::lost:
        diagnose_lost(sys, limits, damping_unstable, d);
        break;
    }
    throw RunError(
        fmt("stability guard stopped the run at t = %.6f s (step %ld, dt = %.3g s): ", sys.time(),
            sys.step, sys.dt) +
        d.what + damping_note +
        (d.resolved || d.above ? std::string() : fmt("; suggested dt <= %.3g s", d.suggest)));
}

} // namespace gs::engine
