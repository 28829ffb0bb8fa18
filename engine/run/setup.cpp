// Scene -> Engine set-up and settling (see setup.hpp).
#include "engine/run/setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "engine/contact/recipe.hpp"
#include "engine/core/errors.hpp"
#include "engine/walls/container.hpp"
#include "theory/restitution.hpp"

namespace gs::engine {

double disc_thickness(const GrainSpec& g) {
    // (4/3) <R^3>/<R^2> for R uniform in [a, b] = (b^4 - a^4)/(b^3 - a^3), factored so that
    // a = b gives 4a/3.
    const double a = g.radii.min, b = g.radii.max;
    return (a + b) * (a * a + b * b) / (a * a + a * b + b * b);
}

double grain_mass(const GrainSpec& g, double r) {
    if (g.mass == MassModel::disc) return g.density * std::numbers::pi * r * r * disc_thickness(g);
    return g.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

namespace {

double drive_speed(const Scene& s) {
    return std::max(2.0 * std::numbers::pi * s.drive.frequency * s.drive.amplitude, 10.0);
}

CoeffRecipe recipe_for(const Scene& s, double gamma_n, bool settling);

/// The tangential part of a scene: none unless some contact type (grain-grain or grain-wall)
/// has friction by the part's own rule (`active`: mu > 0, and for Haff-Werner also gamma_s > 0).
TangentialLaw friction_of(const Scene& s) {
    const MaterialSpec& m = s.material;
    const double mu_w = s.container.material.mu.value_or(m.mu);
    const bool on =
        contact::tangential_active(m.tangential, recipe_for(s, m.gamma_n, false), m.mu, mu_w);
    return on ? m.tangential : TangentialLaw::none;
}

/// While settling (gamma_n = schedule.settle.gamma_n) every contact uses that damping; afterwards
/// wall contacts use container.material.gamma_n when given.
std::optional<double> wall_gamma_n(const Scene& s, bool settling) {
    return settling ? std::nullopt : s.container.material.gamma_n;
}

contact::AnyLaw law_for(const Scene& s, double gamma_n, bool settling) {
    const bool damping = gamma_n > 0 || wall_gamma_n(s, settling).value_or(gamma_n) > 0;
    const int rolling = contact::rolling_active(s.material.rolling, s.material.parts.get())
                            ? s.material.rolling
                            : 0;
    contact::LawChoice c;
    using namespace contact;
    c.damping = damping ? index_in<Viscoelastic, DampingParts> : index_in<NoDamping, DampingParts>;
    c.clamp = s.material.clamp == ClampPolicy::zero ? index_in<ClampZero, ClampParts>
                                                    : index_in<NoClamp, ClampParts>;
    c.tangential = static_cast<std::size_t>(friction_of(s));
    c.rolling = static_cast<std::size_t>(rolling);
    return contact::select_law(c);
}

CoeffRecipe recipe_for(const Scene& s, double gamma_n, bool settling) {
    CoeffRecipe r;
    r.k = 2.0 / 3.0 * s.material.y_eff;
    r.gamma_n = gamma_n;
    r.gamma_s = s.material.gamma_s;
    r.wall_meff_grain = s.material.wall_meff == WallMeff::grain;
    r.overlap_fraction = s.guard.max_overlap_fraction;
    r.gamma_n_wall = wall_gamma_n(s, settling);
    r.gamma_s_wall = s.container.material.gamma_s;
    r.gamma_t_wall = s.container.material.gamma_t;
    r.k_t_ratio = s.material.k_t_ratio;
    r.gamma_t = s.material.gamma_t;
    r.v_ref = drive_speed(s);
    r.parts = s.material.parts.get();
    return r;
}

double grid_top(const Scene& s) {
    const double rmax = std::max(s.grains.radii.max, s.container.max_wall_radius());
    return s.container.wall_height + 2.0 * (2.0 * rmax + s.neighbor.skin);
}

void setup_neighbors(Engine& e, const Scene& s, double gamma_n, bool settling,
                     const FlatWalls& flat) {
    const double rmax = std::max(s.grains.radii.max, s.container.max_wall_radius());
    const double margin = s.container.max_wall_radius() + s.neighbor.skin;
    NeighborList::Geometry g;
    g.x_lo = -margin;
    g.x_hi = s.container.width + margin;
    g.y_lo = -margin;
    g.y_hi = grid_top(s);
    g.cell = 2.0 * rmax + s.neighbor.skin;
    e.sys.recipe = recipe_for(s, gamma_n, settling);
    e.sys.nl.setup(g, s.neighbor.skin, *e.sys.recipe, flat);
}

} // namespace

double shortest_contact_time(const Scene& s) {
    const double v = drive_speed(s);
    const double r = s.grains.radii.min, rw = s.container.min_wall_radius();
    const double m = grain_mass(s.grains, r);
    const double pair = theory::hertz_contact_time(s.material.y_eff, 0.5 * r, 0.5 * m, v);
    const double wall = theory::hertz_contact_time(s.material.y_eff, r * rw / (r + rw), m, v);
    return std::min(pair, wall);
}

double shortest_tangential_half_period(const Scene& s) {
    const TangentialLaw t = friction_of(s);
    if (t == TangentialLaw::none) return HUGE_VAL;
    const CoeffRecipe rec = recipe_for(s, s.material.gamma_n, false);
    // The part's stuck-spring stiffness (0 for a part without a spring: HUGE_VAL below).
    auto k_t = [&](const contact::PairShape& sh) {
        return contact::tangential_stiffness(t, rec, sh);
    };
    const double r = s.grains.radii.min, rw = s.container.min_wall_radius();
    const double m = grain_mass(s.grains, r), mw = grain_mass(s.grains, rw);
    const double rot = 1.0 + 1.0 / s.grains.inertia_factor; // m R^2 / I + 1
    // Omega^2 = k_t (1/m_i + 1/m_j + R_i^2/I_i + R_j^2/I_j); wall particles are immovable.
    double omega2 = k_t(rec.shape(r, r, m, m, false)) * 2.0 * rot / m;
    omega2 = std::max(omega2, k_t(rec.shape(r, rw, m, mw, true)) * rot / m);
    if (s.container.flat_backing || s.container.bottom == BottomKind::flat)
        omega2 = std::max(omega2, k_t(CoeffRecipe::plane_shape(r, m)) * rot / m);
    if (!(omega2 > 0)) return HUGE_VAL;
    return std::numbers::pi / std::sqrt(omega2);
}

double damping_rate(const Scene& s) {
    const MaterialSpec& m = s.material;
    const WallMaterial& w = s.container.material;
    // Slip relaxation of the viscous part (the part's `viscous_rate`: Haff-Werner gamma_s,
    // Cundall-Strack gamma_t; the larger of the grain and wall values).
    const double gamma_tan =
        contact::tangential_viscous_rate(friction_of(s), recipe_for(s, m.gamma_n, false));
    const double tangential = (1.0 + 1.0 / s.grains.inertia_factor) * gamma_tan;
    const double v = drive_speed(s);
    const double r = s.grains.radii.min, reff = 0.5 * r;
    const double meff = 0.5 * grain_mass(s.grains, r);
    const double xi = theory::hertz_max_overlap(m.y_eff, reff, meff, v);
    const double normal =
        std::max(m.gamma_n, w.gamma_n.value_or(m.gamma_n)) * std::sqrt(reff * xi) / meff;
    constexpr double z = 4.0; // contacts acting on one grain at once
    return z * (tangential + normal);
}

namespace {

/// The guard's damping figures (for its diagnosis) while settling (every contact at
/// schedule.settle.gamma_n) or afterwards (the scene's own coefficients).
void set_damping_guard(Engine& e, const Scene& s, bool settling) {
    Scene phase = s;
    if (settling) {
        phase.material.gamma_n = s.schedule.settle.gamma_n;
        phase.container.material.gamma_n.reset();
    }
    e.limits.damping_rate = damping_rate(phase);
    e.limits.damping_limit =
        s.integrator.kind == IntegratorKind::gear6 ? kGearDampingLimit : kVerletDampingLimit;
}

/// The scene's own law, neighbour recipe, guard figures and ledger switch (after settling).
void configure_shaking(Engine& e, const Scene& s, const FlatWalls& flat, bool ledger) {
    setup_neighbors(e, s, s.material.gamma_n, false, flat);
    set_damping_guard(e, s, false);
    e.configure(law_for(s, s.material.gamma_n, false), s.integrator.kind == IntegratorKind::gear6,
                ledger);
}

} // namespace

double resolved_dt(const Scene& s) {
    if (!s.integrator.dt_auto) return s.integrator.dt;
    const double limit =
        s.integrator.kind == IntegratorKind::gear6 ? kGearDampingLimit : kVerletDampingLimit;
    const double rate = damping_rate(s);
    double raw = s.integrator.dt_fraction *
                 std::min(shortest_contact_time(s), shortest_tangential_half_period(s));
    if (rate > 0) raw = std::min(raw, limit / rate);
    const double snap = 1.0 / (s.drive.frequency * s.schedule.snapshots_per_cycle);
    return snap / std::ceil(snap / raw);
}

Timing resolve_timing(const Scene& s) {
    Timing t;
    t.dt = resolved_dt(s);
    t.period = 1.0 / s.drive.frequency;
    t.steps_per_cycle = std::lround(t.period / t.dt);
    return t;
}

Engine build_engine(const Scene& s) {
    Engine e;
    Rng rng(s.seed);
    const ContainerLayout box = build_container(s.container, rng);
    const GrainSpec& gs = s.grains;
    const auto ng = static_cast<Index>(gs.count);
    const auto nw = static_cast<Index>(box.particles.size());
    Particles& p = e.sys.p;
    p.resize(ng + nw, ng);

    // Grains: hexagonal lattice, rows from the floor up, radii from the seeded RNG.
    const double rmax = gs.radii.max;
    // Spacing: touching would be 2 R_max; grains.start_overlap packs the lattice so that two R_max
    // neighbours overlap by start_overlap R_max (a deliberately violent start).
    const double d = gs.start_overlap > 0 ? (2.0 - gs.start_overlap) * rmax : 2.07 * rmax;
    const double x_lo = s.container.wall_radii.max + rmax + 0.05 * rmax;
    const double x_hi = s.container.width - x_lo;
    const double y0 = s.container.max_wall_radius() + rmax + 0.05 * rmax;
    if (x_hi < x_lo)
        throw InputError(s.source + ": container.width " + std::to_string(s.container.width) +
                         " leaves no room for grains between the walls");
    Index k = 0;
    for (int row = 0; k < ng; ++row) {
        const double y = y0 + row * d * std::sqrt(3.0) / 2.0;
        for (double x = x_lo + ((row % 2) ? 0.5 * d : 0.0); x <= x_hi && k < ng; x += d) {
            const auto u = static_cast<std::size_t>(k++);
            p.x[u] = x;
            p.y[u] = y;
        }
    }
    for (Index i = 0; i < ng; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const double r = rng.uniform(gs.radii.min, gs.radii.max);
        const double m = grain_mass(gs, r);
        p.radius[u] = r;
        p.mass[u] = m;
        p.inv_mass[u] = 1.0 / m;
        p.inv_inertia[u] = 1.0 / (gs.inertia_factor * m * r * r);
    }
    for (Index w = 0; w < nw; ++w) {
        const auto u = static_cast<std::size_t>(ng + w);
        const WallParticle& wp = box.particles[static_cast<std::size_t>(w)];
        p.wall_x0[static_cast<std::size_t>(w)] = wp.x;
        p.x[u] = wp.x;
        p.y[u] = wp.y;
        p.radius[u] = wp.r;
        p.mass[u] = grain_mass(gs, wp.r); // nominal, for m_eff of the friction term
    }

    FlatWalls flat;
    flat.enabled = s.container.flat_backing;
    flat.x_left = box.x_flat_left;
    flat.x_right = box.x_flat_right;
    flat.y_start_left = box.y_top_left;
    flat.y_start_right = box.y_top_right;
    flat.floor = box.floor;
    flat.y_floor = box.y_floor;
    setup_neighbors(e, s, s.material.gamma_n, false, flat);

    e.sys.mu = s.material.mu;
    e.sys.mu_wall = s.container.material.mu;
    e.sys.gravity = s.gravity;
    e.sys.dt = resolved_dt(s);
    e.sys.drive.amplitude = s.drive.amplitude;
    e.sys.drive.omega = 2.0 * std::numbers::pi * s.drive.frequency;
    e.sys.drive.on = false;
    e.limits.x_min = 0.0;
    e.limits.x_max = s.container.width;
    e.limits.y_min = 0.0;
    e.limits.y_max = s.guard.max_height;
    e.limits.wall_top = s.container.wall_height;
    set_damping_guard(e, s, false);
    e.configure(law_for(s, s.material.gamma_n, false), s.integrator.kind == IntegratorKind::gear6,
                s.output.ledger);
    return e;
}

void settle_and_start_drive(Engine& e, const Scene& s, SettleInfo& info) {
    info = SettleInfo{};
    const SettleSpec& st = s.schedule.settle;
    const FlatWalls flat = e.sys.nl.flat();
    const bool ledger = s.output.ledger;
    if (s.gravity > 0) {
        setup_neighbors(e, s, st.gamma_n, true, flat);
        set_damping_guard(e, s, true);
        e.configure(law_for(s, st.gamma_n, true), s.integrator.kind == IntegratorKind::gear6,
                    false);
        e.init();
        double ytop = 0;
        for (Index i = 0; i < e.sys.p.ng; ++i)
            ytop = std::max(ytop, e.sys.p.y[static_cast<std::size_t>(i)]);
        const double t_fall = std::sqrt(2.0 * ytop / s.gravity);
        const long chunk = std::max(1L, std::lround(st.check_interval / e.sys.dt));
        const double t_start = e.sys.time();
        for (;;) {
            e.advance(chunk);
            info.steps += chunk;
            info.time = e.sys.time() - t_start;
            double vmax2 = 0;
            const Particles& p = e.sys.p;
            for (Index i = 0; i < p.ng; ++i) {
                const auto u = static_cast<std::size_t>(i);
                vmax2 = std::max(vmax2, p.vx[u] * p.vx[u] + p.vy[u] * p.vy[u]);
            }
            info.max_speed = std::sqrt(vmax2);
            if (info.time >= t_fall && info.max_speed < st.v_rest) break;
            if (info.time >= st.max_time) {
                char buf[400];
                std::snprintf(buf, sizeof buf,
                              "settling did not reach rest within schedule.settle.max_time = %g s: "
                              "the fastest grain still moves at %.3g cm/s (v_rest = %g cm/s); "
                              "raise max_time or schedule.settle.gamma_n",
                              st.max_time, info.max_speed, st.v_rest);
                throw RunError(buf);
            }
        }
    }
    // The scene's own law from here on; the drive starts at phase 0 now.
    configure_shaking(e, s, flat, ledger);
    e.sys.drive.t0 = e.sys.time();
    e.sys.drive.on = true;
    e.init();
}

void configure_for_resume(Engine& e, const Scene& s) {
    configure_shaking(e, s, e.sys.nl.flat(), s.output.ledger);
}

SettleInfo settle_and_start_drive(Engine& e, const Scene& s) {
    SettleInfo info;
    settle_and_start_drive(e, s, info);
    return info;
}

} // namespace gs::engine
