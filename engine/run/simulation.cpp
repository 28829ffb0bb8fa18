// run_scene: schedule, observers and run-file output (see simulation.hpp).
#include "engine/run/simulation.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/h5file.hpp"
#include "engine/observe/field.hpp"
#include "engine/run/probes.hpp"
#include "engine/run/setup.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace gs::engine {

namespace {

std::string host_name() {
    char buf[256] = {0};
    if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
    return buf;
}

/// Energy ledger rows, one per cycle (and one at the drive start).
struct LedgerSeries {
    std::vector<double> time, kin_t, kin_r, pot, el, work, dn, dt_, res;
    void add(const Engine& e) {
        const EnergyParts p = energy_parts(e.sys);
        time.push_back(e.sys.time() - e.sys.drive.t0);
        kin_t.push_back(p.kin_trans);
        kin_r.push_back(p.kin_rot);
        pot.push_back(p.potential);
        el.push_back(e.sys.rates.elastic + e.sys.rates.spring);
        work.push_back(e.sys.ledger.wall_work);
        dn.push_back(e.sys.ledger.diss_normal);
        dt_.push_back(e.sys.ledger.diss_tangential);
        res.push_back(e.ledger_residual());
    }
};

/// Particle frames (container frame).
struct Frames {
    std::vector<double> xy, v, omega, time;
    std::vector<std::int64_t> step;
    void add(const Engine& e) {
        const Particles& p = e.sys.p;
        const double xb = e.sys.drive.x(e.sys.time());
        for (Index i = 0; i < p.ng; ++i) {
            const auto u = static_cast<std::size_t>(i);
            xy.push_back(p.x[u] - xb);
            xy.push_back(p.y[u]);
            v.push_back(p.vx[u] - e.sys.drive.v(e.sys.time()));
            v.push_back(p.vy[u]);
            omega.push_back(p.omega[u]);
        }
        time.push_back(e.sys.time() - e.sys.drive.t0);
        step.push_back(e.sys.step);
    }
    std::size_t count() const { return time.size(); }
};

} // namespace

void write_run_header(io::RunFileWriter& w, const Scene& s, const RunOptions& opts,
                      const RunHeader& h) {
    w.create_group("/h5md");
    const double h5md_version[2] = {1, 1};
    w.attr("/h5md", "version", std::span<const double>(h5md_version, 2));
    w.attr("/h5md", "creator", std::string("grainshake"));
    w.attr("/h5md", "creator_version", std::string(build::version));

    w.create_group("/parameters");
    w.write_string("/parameters/scene", to_canonical_yaml(s));
    w.attr("/parameters", "gamma_n", s.material.gamma_n);
    w.attr("/parameters", "gamma_s", s.material.gamma_s);
    w.attr("/parameters", "mu", s.material.mu);
    w.attr("/parameters", "y_eff", s.material.y_eff);
    w.attr("/parameters", "amplitude", s.drive.amplitude);
    w.attr("/parameters", "frequency", s.drive.frequency);
    w.attr("/parameters", "width", s.container.width);
    w.attr("/parameters", "grains", static_cast<std::int64_t>(s.grains.count));
    w.attr("/parameters", "dt", h.dt);
    w.attr("/parameters", "integrator", h.integrator);
    w.attr("/parameters", "contact_law", h.law);
    w.attr("/parameters", "seed", static_cast<std::int64_t>(s.seed));

    w.create_group("/provenance");
    w.attr("/provenance", "engine_version", std::string(build::version));
    w.attr("/provenance", "model_version", static_cast<std::int64_t>(build::model_version));
    w.attr("/provenance", "git_revision", std::string(build::git_revision));
    w.attr("/provenance", "compiler", std::string(build::compiler));
    w.attr("/provenance", "build_type", std::string(build::build_type));
    w.attr("/provenance", "host", host_name());
    w.attr("/provenance", "scene_file", s.source);
    w.attr("/provenance", "seed", static_cast<std::int64_t>(s.seed));
    w.attr("/provenance", "start_time", h.start);
    w.attr("/provenance", "end_time", utc_now());
    w.attr("/provenance", "wall_seconds", h.wall);
    w.attr("/provenance", "steps", static_cast<std::int64_t>(h.steps));
    w.attr("/provenance", "status", h.status);
    w.attr("/provenance", "error", h.error);
    for (const auto& [k, v] : opts.provenance)
        w.attr("/provenance", k, v);
}

namespace {

void write_run(io::RunFileWriter& w, const Scene& s, const Engine& e, const Timing& tm,
               const DisplacementField& field, const LedgerSeries& led, const Frames& frames,
               const SettleInfo& settle, const RunOptions& opts, const std::string& start,
               double wall, long steps, const std::string& status, const std::string& error) {
    write_run_header(w, s, opts,
                     {start, wall, steps, status, error, tm.dt, e.integrator_name(), e.law_name()});

    const DisplacementField::Result f = field.result();
    const std::vector<std::size_t> dims = {static_cast<std::size_t>(field.ny()),
                                           static_cast<std::size_t>(field.nx())};
    const char* g = "/fields/displacement";
    w.create_group(g);
    auto put = [&](const char* name, const std::vector<double>& v, const char* unit) {
        const std::string path = std::string(g) + "/" + name;
        w.write(path, v, dims);
        w.attr(path, "unit", std::string(unit));
    };
    put("ux", f.ux, "cm");
    put("uy", f.uy, "cm");
    put("ux_se", f.ux_se, "cm");
    put("uy_se", f.uy_se, "cm");
    put("samples", f.samples, "1");
    put("blocks", f.blocks, "1");
    put("area_fraction", f.area_fraction, "1");
    put("jx", f.jx, "g/cm");
    put("jy", f.jy, "g/cm");
    w.attr(g, "cell_size", field.cell());
    w.attr(g, "nx", static_cast<std::int64_t>(field.nx()));
    w.attr(g, "ny", static_cast<std::int64_t>(field.ny()));
    w.attr(g, "x0", 0.0);
    w.attr(g, "y0", 0.0);
    w.attr(g, "snapshots", static_cast<std::int64_t>(field.snapshots()));
    w.attr(g, "intervals", static_cast<std::int64_t>(field.intervals()));
    w.attr(g, "outside_samples", static_cast<std::int64_t>(field.outside()));
    w.attr(g, "snapshots_per_cycle", static_cast<std::int64_t>(s.schedule.snapshots_per_cycle));
    w.attr(g, "block_cycles", static_cast<std::int64_t>(s.output.block_cycles));
    w.attr(g, "frame", std::string("container"));
    w.attr(g, "meaning",
           std::string("mean displacement per snapshot interval, binned at the "
                       "interval's start; row-major [iy][ix], iy = 0 at y = 0"));

    if (s.output.ledger) {
        const char* l = "/observables/energy";
        w.create_group(l);
        auto row = [&](const char* name, const std::vector<double>& v, const char* unit) {
            const std::string path = std::string(l) + "/" + name;
            w.write(path, v, {v.size()});
            w.attr(path, "unit", std::string(unit));
        };
        row("time", led.time, "s");
        row("kinetic_translation", led.kin_t, "erg");
        row("kinetic_rotation", led.kin_r, "erg");
        row("potential", led.pot, "erg");
        row("elastic", led.el, "erg");
        row("wall_work", led.work, "erg");
        row("dissipated_normal", led.dn, "erg");
        row("dissipated_tangential", led.dt_, "erg");
        row("residual", led.res, "erg");
        w.attr(l, "e0", e.sys.ledger.e0);
        w.attr(l, "meaning",
               std::string("residual = E_kin + E_rot + E_pot + E_el - (e0 + wall_work - "
                           "dissipated_normal - dissipated_tangential); time from drive start"));
    }
    w.create_group("/observables/settle");
    w.attr("/observables/settle", "time", settle.time);
    w.attr("/observables/settle", "steps", static_cast<std::int64_t>(settle.steps));
    w.attr("/observables/settle", "max_speed", settle.max_speed);
    w.create_group("/observables/run");
    w.attr("/observables/run", "rebuilds", static_cast<std::int64_t>(e.rebuilds()));
    w.attr("/observables/run", "overflow_grains",
           static_cast<std::int64_t>(e.sys.nl.overflow_count()));

    // Particles: radii, masses, final state (container frame), walls, optional frames.
    const Particles& p = e.sys.p;
    const auto ng = static_cast<std::size_t>(p.ng);
    w.create_group("/particles/grains");
    w.write("/particles/grains/radius", std::span<const double>(p.radius.data(), ng), {ng});
    w.write("/particles/grains/mass", std::span<const double>(p.mass.data(), ng), {ng});
    Frames last;
    last.add(e);
    w.create_group("/particles/grains/final");
    w.write("/particles/grains/final/position", last.xy, {ng, 2});
    w.write("/particles/grains/final/velocity", last.v, {ng, 2});
    w.write("/particles/grains/final/omega", last.omega, {ng});
    w.attr("/particles/grains/final", "time", last.time[0]);
    if (frames.count() > 0) {
        const char* fp = "/particles/grains/position";
        w.create_group(fp);
        w.write(std::string(fp) + "/value", frames.xy, {frames.count(), ng, 2});
        w.write(std::string(fp) + "/time", frames.time, {frames.count()});
        w.write(std::string(fp) + "/step", frames.step, {frames.count()});
        w.write("/particles/grains/velocity/value", frames.v, {frames.count(), ng, 2});
    }
    const std::size_t nw = static_cast<std::size_t>(p.walls());
    w.create_group("/particles/walls");
    w.write("/particles/walls/x0", std::span<const double>(p.wall_x0.data(), nw), {nw});
    w.write("/particles/walls/y", std::span<const double>(p.y.data() + ng, nw), {nw});
    w.write("/particles/walls/radius", std::span<const double>(p.radius.data() + ng, nw), {nw});
}

} // namespace

std::string failed_path(const std::string& out_file) {
    const std::string ext = ".h5";
    if (out_file.size() > ext.size() && out_file.ends_with(ext))
        return out_file.substr(0, out_file.size() - ext.size()) + ".failed.h5";
    return out_file + ".failed";
}

namespace {

/// Energy guard (scene guard.max_ledger_residual): the ledger's residual against the wall work
/// at a cycle end. Throws RunError with a diagnosis naming the integrator's damping limit.
void check_energy(const Engine& e, const Scene& s, long cycle) {
    const double work = std::abs(e.sys.ledger.wall_work);
    const double rel = std::abs(e.ledger_residual()) / work;
    if (work > 0 && !(rel <= s.guard.max_ledger_residual)) {
        const bool gear = s.integrator.kind == IntegratorKind::gear6;
        const double limit = gear ? kGearDampingLimit : kVerletDampingLimit;
        const double lam = damping_rate(s);
        char buf[640];
        std::snprintf(buf, sizeof buf,
                      "energy guard stopped the run after cycle %ld (t = %.6f s, dt = %.3g s): "
                      "the energy ledger's residual is %.3g of the wall work, above "
                      "guard.max_ledger_residual = %.3g: the integration does not conserve "
                      "energy. %s damping-stability limit is lambda dt < %.3g; this scene's "
                      "largest damping rate lambda = %.3g /s gives lambda dt = %.3g; lower dt or "
                      "use dt: auto",
                      cycle, e.sys.time(), e.sys.dt, rel, s.guard.max_ledger_residual,
                      gear ? "Gear-6's" : "Verlet's", limit, lam, lam * e.sys.dt);
        throw RunError(buf);
    }
}

} // namespace

RunSummary run_scene(const Scene& s, const RunOptions& opts) {
    if (s.probe.kind == ProbeKind::collision) return run_collision_probe(s, opts);
    const auto t_wall0 = std::chrono::steady_clock::now();
    auto wall = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
    };
    const std::string start = utc_now();
    io::RunFileWriter writer(opts.out_file); // nothing under the final name until commit

    Engine e = build_engine(s);
    const Timing tm = resolve_timing(s);
    DisplacementField field;
    const int spc = s.schedule.snapshots_per_cycle;
    field.setup(s.container.width, s.output.field_height, s.output.field_cell,
                s.output.block_cycles * spc);
    LedgerSeries led;
    Frames frames;
    SettleInfo settle;
    RunSummary sum;
    const long cycles = s.schedule.transient_cycles + s.schedule.averaged_cycles;
    auto report = [&](const char* phase, long cycle) {
        if (opts.progress) opts.progress({phase, cycle, cycles, e.sys.step, e.sys.time(), wall()});
    };

    try {
        settle = settle_and_start_drive(e, s);
        report("settle", 0);
        const long s0 = e.sys.step;
        if (s.output.ledger) {
            e.reset_ledger();
            led.add(e);
        }
        // Steps from the drive start to phase (c + k/spc + snapshot_phase) cycles; a phase > 0
        // lengthens the first transient cycle (or, without one, precedes the first snapshot).
        const double phase = s.schedule.snapshot_phase;
        auto target = [&](long c, long k) {
            return std::lround((static_cast<double>(c * spc + k) / spc + phase) * tm.period /
                               tm.dt);
        };
        for (long c = 0; c < cycles; ++c) {
            const bool averaging = c >= s.schedule.transient_cycles;
            if (averaging && field.snapshots() == 0) {
                if (const long n0 = target(c, 0) - (e.sys.step - s0); n0 > 0) e.advance(n0);
                field.snapshot(e.sys.p, e.sys.drive.x(e.sys.time()));
            }
            for (long k = 1; k <= spc; ++k) {
                e.advance(target(c, k) - (e.sys.step - s0));
                if (averaging) field.snapshot(e.sys.p, e.sys.drive.x(e.sys.time()));
            }
            if (s.output.ledger) {
                led.add(e);
                check_energy(e, s, c + 1);
            }
            if (s.output.snapshot_every > 0 && (c + 1) % s.output.snapshot_every == 0)
                frames.add(e);
            report("shake", c + 1);
        }
    } catch (const RunError& err) {
        // Keep what was computed, under a name no reader takes as a result.
        write_run(writer, s, e, tm, field, led, frames, settle, opts, start, wall(), e.sys.step,
                  "failed", err.what());
        writer.commit(failed_path(opts.out_file));
        throw;
    }
    sum.steps = e.sys.step;
    sum.wall_seconds = wall();
    sum.settle_time = settle.time;
    sum.rebuilds = e.rebuilds();
    sum.ledger_relative_residual =
        s.output.ledger && e.sys.ledger.wall_work != 0
            ? std::abs(e.ledger_residual()) / std::abs(e.sys.ledger.wall_work)
            : std::numeric_limits<double>::quiet_NaN();
    write_run(writer, s, e, tm, field, led, frames, settle, opts, start, sum.wall_seconds,
              sum.steps, "complete", "");
    writer.attr("/provenance", "complete", static_cast<std::int64_t>(1));
    writer.commit();
    return sum;
}

} // namespace gs::engine
