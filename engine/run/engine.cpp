// Engine time loop: the single place where law, integrator and ledger are visited (all
// instantiations of the kernel live in this translation unit), plus the guard's diagnosis.
#include "engine/run/engine.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "analysis/eta/restitution.hpp"
#include "engine/core/errors.hpp"
#include "engine/run/forces.hpp"

namespace gs::engine {

EnergyParts energy_parts(const System& s) {
    EnergyParts e;
    const Particles& p = s.p;
    for (Index i = 0; i < p.ng; ++i) {
        const auto u = static_cast<std::size_t>(i);
        e.kin_trans += 0.5 * p.mass[u] * (p.vx[u] * p.vx[u] + p.vy[u] * p.vy[u]);
        if (p.inv_inertia[u] > 0) e.kin_rot += 0.5 * p.omega[u] * p.omega[u] / p.inv_inertia[u];
        e.potential += p.mass[u] * s.gravity * p.y[u];
    }
    return e;
}

void Engine::configure(contact::AnyLaw law, bool gear6, bool ledger) {
    law_ = law;
    sys.nl.set_history(
        std::visit([](const auto& l) { return std::decay_t<decltype(l)>::has_history; }, law_));
    if (gear6)
        integ_.emplace<Gear6>();
    else
        integ_.emplace<Verlet>();
    ledger_ = ledger;
}

bool Engine::rotation() const {
    return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::needs_rotation; },
                      law_);
}

const char* Engine::integrator_name() const {
    return std::visit([](const auto& g) { return std::decay_t<decltype(g)>::name; }, integ_);
}

void Engine::init() {
    std::visit(
        [&](auto& integ, const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            auto forces = [&](double t) {
                const double xb = sys.drive.x(t);
                sys.nl.build(sys.p, xb);
                compute_forces<Law, true, false>(sys, t); // start-up: the springs stay put
            };
            integ.template init<Law::needs_rotation>(sys, forces);
        },
        integ_, law_);
}

template <class Law, class Integ, bool Ledger>
void Engine::run(Integ& integ, long n) {
    System& s = sys;
    const GuardLimits lim = limits;
    bool lost = false;
    auto forces = [&](double t) {
        const double xb = s.drive.x(t);
        if (s.nl.rebuild_due(s.p, xb)) { // the integrators test it in their position pass
            // Guard, at every rebuild (at the latest after a skin/2 displacement): finite and
            // inside the box. The negated comparisons catch NaN.
            const Particles& p = s.p;
            for (Index i = 0; i < p.ng; ++i) {
                const auto u = static_cast<std::size_t>(i);
                const double xc = p.x[u] - xb;
                lost |= !(xc >= lim.x_min && xc <= lim.x_max && p.y[u] >= lim.y_min &&
                          p.y[u] <= lim.y_max && std::isfinite(p.vx[u]) && std::isfinite(p.vy[u]));
            }
            s.nl.build(s.p, xb);
        }
        compute_forces<Law, Ledger>(s, t);
    };
    LedgerRates prev = s.rates;
    auto after_step = [&] {
        if constexpr (Ledger) {
            const double h = 0.5 * s.dt;
            s.ledger.wall_work += h * (prev.wall_power + s.rates.wall_power);
            s.ledger.diss_normal += h * (prev.diss_normal + s.rates.diss_normal);
            s.ledger.diss_tangential += h * (prev.diss_tangential + s.rates.diss_tangential);
            // Tangential springs: of the work done against the tangential forces, the part now
            // stored in the springs is not dissipated (D_t = W_t - (E_s - E_s0)).
            if constexpr (Law::stores_energy)
                s.ledger.diss_tangential -= s.rates.spring - prev.spring;
            prev = s.rates;
        }
        return !(lost || s.overlap_flag);
    };
    integ.template run<Law::needs_rotation>(s, forces, n, after_step);
    tripped_ = lost || s.overlap_flag;
}

void Engine::advance(long n) {
    tripped_ = false;
    std::visit(
        [&](auto& integ, const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            using Integ = std::decay_t<decltype(integ)>;
            if (ledger_)
                run<Law, Integ, true>(integ, n);
            else
                run<Law, Integ, false>(integ, n);
        },
        integ_, law_);
    if (tripped_) diagnose(sys.overlap_flag ? "overlap" : "lost");
}

double Engine::mechanical_energy() const {
    const EnergyParts e = energy_parts(sys);
    return e.kin_trans + e.kin_rot + e.potential + sys.rates.elastic + sys.rates.spring;
}

void Engine::reset_ledger() {
    // Probe the rates at the current state (forces are recomputed by the next step anyway).
    std::visit(
        [&](const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            const double t = sys.time();
            sys.place_walls(t);
            sys.nl.build(sys.p, sys.drive.x(t));
            compute_forces<Law, true, false>(sys, t);
        },
        law_);
    sys.ledger = LedgerTotals{};
    sys.ledger.e0 = mechanical_energy();
}

double Engine::ledger_residual() const {
    const LedgerTotals& l = sys.ledger;
    return mechanical_energy() - (l.e0 + l.wall_work - l.diss_normal - l.diss_tangential);
}

std::size_t Engine::state_bytes() const {
    return sys.p.bytes() + sys.nl.bytes() +
           std::visit([](const auto& g) { return g.bytes(); }, integ_);
}

long Engine::count_contacts() const {
    long c = 0;
    const Particles& p = sys.p;
    for (const PairList* L : {&sys.nl.grain_pairs(), &sys.nl.wall_pairs()}) {
        for (std::size_t k = 0; k < L->size(); ++k) {
            const auto i = static_cast<std::size_t>(L->i[k]);
            const auto j = static_cast<std::size_t>(L->j[k]);
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
            c += dx * dx + dy * dy < L->rsum[k] * L->rsum[k];
        }
    }
    return c;
}

namespace {

std::string fmt(const char* f, auto... a) {
    char buf[512];
    std::snprintf(buf, sizeof buf, f, a...);
    return buf;
}

} // namespace

void Engine::diagnose(const std::string& cause) const {
    const Particles& p = sys.p;
    const double t = sys.time();
    const double xb = sys.drive.x(t);
    std::string what;
    double suggest = 0.5 * sys.dt;
    bool resolved = false; // the offending contact is resolved in time: no dt advice
    // Outside the integrator's damping-stability interval no contact is "physical": the scheme
    // itself diverges (Gear-6 at lambda dt > 0.163 shoots grains off at 100x the drive speed).
    const double lambda_dt = limits.damping_rate * sys.dt;
    const bool damping_unstable = limits.damping_limit > 0 && lambda_dt > limits.damping_limit;
    const std::string damping_note =
        damping_unstable
            ? fmt("; dt is outside the %s damping-stability interval (lambda dt < %.3g; the "
                  "largest damping rate lambda = %.3g /s gives lambda dt = %.3g): the integration "
                  "is unstable",
                  integrator_name(), limits.damping_limit, limits.damping_rate, lambda_dt)
            : std::string();
    if (damping_unstable) suggest = std::min(suggest, limits.damping_limit / limits.damping_rate);
    if (cause == "overlap") {
        // Find the deepest overlap relative to its limit.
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
        // The kernel saw the overlap at the force evaluation (Gear: the predicted state); the
        // corrected state may sit a little below the limit, so report the largest ratio found.
        // Flat-wall contacts are checked too.
        const FlatWalls& fw = sys.nl.flat();
        double plane_worst = 0, plane_xi = 0, plane_lim = 0;
        std::size_t plane_i = 0;
        if (fw.enabled) {
            for (int side = 0; side < 2; ++side) {
                const PlaneList& L = side == 0 ? sys.nl.left_plane() : sys.nl.right_plane();
                for (std::size_t k = 0; k < L.i.size(); ++k) {
                    const auto i = static_cast<std::size_t>(L.i[k]);
                    const double xi = p.radius[i] - fw.distance(side, p.x[i] - xb, p.y[i]);
                    if (xi / L.c[k].xi_lim > plane_worst) {
                        plane_worst = xi / L.c[k].xi_lim;
                        plane_i = i;
                        plane_xi = xi;
                        plane_lim = L.c[k].xi_lim;
                    }
                }
            }
        }
        // Whether the offending contact is resolved: its Hertz contact time at the impact speed
        // that the stored elastic energy implies, in steps. A resolved contact this deep is a
        // physical impact, not an instability: a smaller dt would not help.
        auto resolution = [&](double reff, double meff, double xi, double vn) {
            const double k_r = sys.recipe.k * std::sqrt(reff);
            const double v0 = std::sqrt(vn * vn + 2.0 * 0.4 * k_r * std::pow(xi, 2.5) / meff);
            const double tc =
                theory::hertz_contact_time(1.5 * sys.recipe.k, reff, meff, std::max(v0, 1.0));
            suggest = std::min(suggest, tc / 50.0);
            const double steps = tc / sys.dt;
            resolved = steps >= 50 && !damping_unstable;
            return fmt("; the contact is %s: impact speed ~%.4g cm/s from its elastic energy, "
                       "Hertz contact time %.3g ms = %.0f steps%s",
                       steps >= 50 ? "resolved" : "under-resolved", v0, 1e3 * tc, steps,
                       resolved ? ", so the overlap is physical: raise "
                                  "guard.max_overlap_fraction (at most 2) rather than lower dt"
                                : "");
        };
        // Gear-6 evaluates forces on the predicted state: the corrected one may sit below.
        const char* verb = std::max(worst, plane_worst) > 1.0
                               ? "exceeds the limit"
                               : "is deepest after the step (the predicted state exceeded its "
                                 "limit), limit";
        if (plane_worst > worst) {
            const double vn = p.vx[plane_i] - sys.drive.v(t);
            what = fmt("overlap xi = %.4g cm %s %.4g cm between grain %zu "
                       "(R = %.3g, at x = %.4g, y = %.4g in the box, speed %.4g cm/s) and a flat "
                       "wall",
                       plane_xi, verb, plane_lim, plane_i, p.radius[plane_i], p.x[plane_i] - xb,
                       p.y[plane_i], std::hypot(p.vx[plane_i], p.vy[plane_i]));
            what += resolution(p.radius[plane_i], p.mass[plane_i], plane_xi, vn);
        } else if (worst > 0) {
            what = fmt("overlap xi = %.4g cm %s %.4g cm between grain %zu "
                       "(R = %.3g, at x = %.4g, y = %.4g in the box) and %s %zu (R = %.3g); "
                       "relative speed %.4g cm/s",
                       wxi, verb, wlim, wi, p.radius[wi], p.x[wi] - xb, p.y[wi],
                       wall ? "wall particle" : "grain", wj, p.radius[wj], wv);
            const double mi = p.mass[wi], mj = p.mass[wj];
            const double meff = wall ? mi : mi * mj / (mi + mj);
            const double reff = p.radius[wi] * p.radius[wj] / (p.radius[wi] + p.radius[wj]);
            const double d = std::hypot(p.x[wi] - p.x[wj], p.y[wi] - p.y[wj]);
            const double vn = d > 0 ? ((p.vx[wi] - p.vx[wj]) * (p.x[wi] - p.x[wj]) +
                                       (p.vy[wi] - p.vy[wj]) * (p.y[wi] - p.y[wj])) /
                                          d
                                    : wv;
            what += resolution(reff, meff, wxi, vn);
        } else {
            what = "overlap beyond the guard limit (contact not found after the step)";
        }
    } else {
        std::size_t bad = 0;
        for (Index i = 0; i < p.ng; ++i) {
            const auto u = static_cast<std::size_t>(i);
            const double xc = p.x[u] - xb;
            if (!(std::isfinite(xc) && std::isfinite(p.y[u]) && std::isfinite(p.vx[u]) &&
                  std::isfinite(p.vy[u]))) {
                bad = u;
                what = fmt("grain %zu has a non-finite state (x = %g, y = %g, vx = %g, vy = %g): "
                           "the integration diverged",
                           u, p.x[u], p.y[u], p.vx[u], p.vy[u]);
                break;
            }
            if (!(xc >= limits.x_min && xc <= limits.x_max && p.y[u] >= limits.y_min &&
                  p.y[u] <= limits.y_max)) {
                bad = u;
                what = fmt("grain %zu left the box: at x = %.4g, y = %.4g (container frame), "
                           "allowed x in [%.4g, %.4g], y in [%.4g, %.4g], speed %.4g cm/s",
                           u, xc, p.y[u], limits.x_min, limits.x_max, limits.y_min, limits.y_max,
                           std::hypot(p.vx[u], p.vy[u]));
                // Through a side wall below its top: between two wall particles. The bed's load
                // can press a soft grain through the lining at any step (an 80 g shake does).
                if (!(xc >= limits.x_min && xc <= limits.x_max) && p.y[u] <= limits.wall_top &&
                    !damping_unstable)
                    what += fmt("; it went through the particle-lined side wall (below its top "
                                "at y = %.4g): if the bed pressed it through rather than shot "
                                "it, a denser lining (container.wall_gap < 0) holds it where a "
                                "smaller dt does not",
                                limits.wall_top);
                break;
            }
        }
        (void)bad;
    }
    throw RunError(fmt("stability guard stopped the run at t = %.6f s (step %ld, dt = %.3g s): ", t,
                       sys.step, sys.dt) +
                   what + damping_note +
                   (resolved ? std::string() : fmt("; suggested dt <= %.3g s", suggest)));
}

} // namespace gs::engine
