// collide() and bench() (see probes.hpp).
#include "engine/run/probes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/contact/recipe.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/run/setup.hpp"
#include "theory/restitution.hpp"

namespace gs::engine {

CollideResult collide(const CollideSpec& c) {
    Engine e;
    Particles& p = e.sys.p;
    const Index ng = c.wall ? 1 : 2;
    p.resize(2, ng);
    const double m1 = c.density * 4.0 / 3.0 * std::numbers::pi * c.r1 * c.r1 * c.r1;
    const double m2 = c.density * 4.0 / 3.0 * std::numbers::pi * c.r2 * c.r2 * c.r2;
    const double rs = c.r1 + c.r2;
    const double gap = 3.0 * c.v * c.dt; // a few steps of free flight before the contact
    p.radius = {c.r1, c.r2};
    p.mass = {m1, m2};
    p.inv_mass = {1.0 / m1, c.wall ? 0.0 : 1.0 / m2};
    p.inv_inertia = {1.0 / (0.4 * m1 * c.r1 * c.r1), c.wall ? 0.0 : 1.0 / (0.4 * m2 * c.r2 * c.r2)};
    p.x = {0.0, rs + gap};
    p.vx = c.wall ? std::vector<double>{c.v, 0.0}
                  : std::vector<double>{c.v * m2 / (m1 + m2), -c.v * m1 / (m1 + m2)};
    if (c.wall) p.wall_x0 = {rs + gap};

    CoeffRecipe rec;
    rec.k = 2.0 / 3.0 * c.y_eff;
    rec.gamma_n = c.gamma_n;
    rec.overlap_fraction = c.overlap_fraction;
    NeighborList::Geometry g{-4 * rs, 8 * rs, -4 * rs, 4 * rs, 2 * rs + 0.5};
    e.sys.recipe = rec;
    e.sys.nl.setup(g, 0.5, rec, FlatWalls{});
    e.sys.dt = c.dt;
    e.configure(contact::select_law(c.gamma_n > 0, c.clamp, false),
                c.integrator == IntegratorKind::gear6, false);
    e.init();

    // Contact window: from xi = 0 (approach) to the end of the force, i.e. xi = 0 (unclamped)
    // or F_N = 0 <=> xi + (gamma_n/k) xi_dot = 0 (clamped). Both crossings are located by
    // linear interpolation of these smooth functions between steps.
    const double c_end = c.clamp ? c.gamma_n / rec.k : 0.0;
    auto end_fn = [&](double xi, double xi_dot) { return std::min(xi, xi + c_end * xi_dot); };
    CollideResult r;
    double xi_prev = rs - (p.x[1] - p.x[0]), e_prev = 0, t_on = -1;
    const long max_steps = std::lround(1.0 / c.dt); // 1 s: far beyond any contact here
    for (long k = 0; k < max_steps; ++k) {
        const double t_prev = e.sys.time();
        e.advance(1);
        ++r.steps;
        const double xi = rs - (p.x[1] - p.x[0]);
        const double ef = end_fn(xi, p.vx[0] - p.vx[1]);
        r.xi_max = std::max(r.xi_max, xi);
        if (t_on < 0 && xi > 0) {
            t_on = t_prev + c.dt * (-xi_prev) / (xi - xi_prev);
        } else if (t_on >= 0 && r.contact_time == 0 && ef <= 0) {
            r.contact_time = t_prev + c.dt * e_prev / (e_prev - ef) - t_on;
        }
        if (t_on >= 0 && xi < 0) { // separated: the relative velocity is final
            r.eps = -(p.vx[0] - p.vx[1]) / c.v;
            return r;
        }
        xi_prev = xi;
        e_prev = ef;
    }
    throw RunError("collide: the bodies did not separate within 1 s of simulated time");
}

namespace {

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

} // namespace

RunSummary run_collision_probe(const Scene& s, const RunOptions& opts) {
    const auto t_wall0 = std::chrono::steady_clock::now();
    const std::string start = utc_now();
    io::RunFileWriter w(opts.out_file);

    CollideSpec c;
    c.r1 = s.probe.r1;
    c.r2 = s.probe.r2;
    c.v = s.probe.velocity;
    c.gamma_n = s.material.gamma_n;
    c.y_eff = s.material.y_eff;
    c.density = s.grains.density;
    c.wall = s.probe.wall;
    c.clamp = s.material.clamp == ClampPolicy::zero;
    c.integrator = s.integrator.kind;
    c.dt = s.integrator.dt_auto ? resolved_dt(s) : s.integrator.dt;

    const theory::Contact tc =
        theory::sphere_pair(c.y_eff, c.gamma_n, c.density, c.r1, c.r2, c.wall, c.clamp);
    const theory::CollisionResult exact = theory::exact_collision(tc, c.v);
    const CollideResult r = collide(c);

    // Cost: the median of repeat timed collisions (each one whole collide(), setup included).
    std::vector<double> secs;
    for (int k = 0; k < s.probe.repeat; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        const CollideResult again = collide(c);
        secs.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (again.eps != r.eps) throw RunError("collision probe: a repetition gave another result");
    }
    std::sort(secs.begin(), secs.end());
    const double median = secs[secs.size() / 2];
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();

    RunSummary sum;
    sum.steps = r.steps;
    sum.wall_seconds = wall;
    sum.ledger_relative_residual = std::numeric_limits<double>::quiet_NaN();
    write_run_header(w, s, opts.provenance,
                     {start, wall, r.steps, "complete", "", c.dt,
                      c.integrator == IntegratorKind::gear6 ? "gear6" : "verlet",
                      contact::law_name(contact::select_law(c.gamma_n > 0, c.clamp, false))});
    const char* g = layout::kCollision;
    w.create_group(g);
    auto put = [&](const char* name, double v, const char* unit) {
        w.attr(g, name, v);
        w.attr(g, std::string(name) + "_unit", std::string(unit));
    };
    put("r1", c.r1, "cm");
    put("r2", c.r2, "cm");
    w.attr(g, "wall", static_cast<std::int64_t>(c.wall ? 1 : 0));
    put("velocity", c.v, "cm/s");
    put("reff", tc.reff, "cm");
    put("meff", tc.meff, "g");
    put("dt", c.dt, "s");
    put("eps", r.eps, "1");
    put("eps_exact", exact.eps, "1");
    put("eps_error", r.eps - exact.eps, "1");
    put("contact_time", r.contact_time, "s");
    put("contact_time_exact", exact.contact_time, "s");
    put("contact_time_error", r.contact_time / exact.contact_time - 1.0, "1");
    put("xi_max", r.xi_max, "cm");
    put("xi_max_exact", exact.xi_max, "cm");
    put("steps", static_cast<double>(r.steps), "1");
    put("seconds_per_collision", median, "s");
    put("seconds_per_step", median / static_cast<double>(r.steps), "s");
    w.attr(g, "repeat", static_cast<std::int64_t>(s.probe.repeat));
    w.attr(g, "meaning",
           std::string("head-on collision in the engine vs the exact ODE (rk8pd); eps_error = "
                       "eps - eps_exact, contact_time_error relative; cost: median of repeat "
                       "timed collisions"));
    w.attr(layout::kProvenance, layout::kComplete, static_cast<std::int64_t>(1));
    w.commit();
    return sum;
}

BenchResult bench(const Scene& s, long steps, double warm_cycles) {
    Engine e = build_engine(s);
    settle_and_start_drive(e, s);
    if (s.output.ledger) e.reset_ledger();
    const Timing tm = resolve_timing(s);
    e.advance(std::lround(warm_cycles * tm.steps_per_cycle));
    BenchResult b;
    const long chunks = 10, per = std::max(1L, steps / chunks);
    double secs = 0, cpu = 0, contacts = 0, pairs = 0;
    const long builds0 = e.rebuilds();
    for (long k = 0; k < chunks; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        e.advance(per);
        cpu += cpu_seconds() - c0;
        secs += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        contacts += static_cast<double>(e.count_contacts());
        pairs += static_cast<double>(e.sys.nl.grain_pairs().size() + e.sys.nl.wall_pairs().size());
    }
    b.steps = chunks * per;
    b.particles = e.sys.p.n;
    b.us_per_step = 1e6 * secs / static_cast<double>(b.steps);
    b.cpu_us_per_step = 1e6 * cpu / static_cast<double>(b.steps);
    b.ns_per_particle_step = 1e3 * b.us_per_step / static_cast<double>(b.particles);
    b.contacts_per_step = contacts / chunks;
    b.pairs_per_step = pairs / chunks;
    b.rebuilds = e.rebuilds() - builds0;
    b.state_bytes = e.state_bytes();
    b.integrator = e.integrator_name();
    b.law = e.law_name();
    b.dt = e.sys.dt;
    return b;
}

} // namespace gs::engine
