// run_scene: schedule, observers and run-file output (see simulation.hpp).
#include "engine/run/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/io/xdmf.hpp"
#include "engine/observe/field.hpp"
#include "engine/observe/frames.hpp"
#include "engine/observe/ledger.hpp"
#include "engine/run/probes.hpp"
#include "engine/run/setup.hpp"
#include "engine/run/stopping.hpp"

namespace gs::engine {

namespace {

/// Writes the XDMF sidecar of a committed run file; "" on success, else why not (the run file
/// itself is complete either way, so a failure here never fails the run).
std::string sidecar(const std::string& run_file) {
    try {
        io::write_xdmf(run_file);
        return "";
    } catch (const std::exception& e) {
        return e.what();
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
    // --- sequential stopping (schedule.stop; stopping.hpp): inert with rule none ---
    AveragingStop stop(s, field);
    long averaged_done = s.schedule.averaged_cycles;
    // ---
    EnergySeries led;
    const EnergyGuard energy_guard{
        s.guard.max_ledger_residual, s.integrator.kind == IntegratorKind::gear6,
        s.integrator.kind == IntegratorKind::gear6 ? kGearDampingLimit : kVerletDampingLimit,
        damping_rate(s)};
    Frames frames;
    SettleInfo settle;
    RunSummary sum;
    const long cycles = s.schedule.transient_cycles + s.schedule.averaged_cycles;
    // The record of the run as it stands.
    auto record = [&](double wall_s, long steps, const char* status, std::string error) {
        RunHeader h{
            start,       wall_s, steps, status, std::move(error), tm.dt, e.integrator_name(),
            e.law_name()};
        return RunRecord{s, opts.provenance, std::move(h), e.sys, field, led, frames, settle};
    };
    auto report = [&](const char* phase, long cycle) {
        if (opts.progress) opts.progress({phase, cycle, cycles, e.sys.step, e.sys.time(), wall()});
    };

    try {
        settle_and_start_drive(e, s, settle); // filled as it goes: a failed settle is recorded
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
                check_energy(e, energy_guard,
                             c + 1); // before the row: no runaway energy reaches the file
                led.add(e);
            }
            if (s.output.snapshot_every > 0 && (c + 1) % s.output.snapshot_every == 0)
                frames.add(e.sys);
            report("shake", c + 1);
            // --- sequential stopping: the averaging ends at a block end the rule accepts ---
            if (stop.enabled() && averaging &&
                stop.after_cycle(field, c + 1 - s.schedule.transient_cycles)) {
                averaged_done = c + 1 - s.schedule.transient_cycles;
                break;
            }
            // ---
        }
    } catch (const RunError& err) {
        // Keep what was computed, under a name no reader takes as a result.
        write_run_file(writer, record(wall(), e.sys.step, "failed", err.what()));
        writer.attr(layout::kProvenance, layout::kStopTime, e.sys.time());
        writer.attr(layout::kProvenance, layout::kStopPhase,
                    std::string(e.sys.drive.on ? "shake" : "settle"));
        writer.commit(failed_path(opts.out_file));
        sidecar(failed_path(opts.out_file));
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
    write_run_file(writer, record(sum.wall_seconds, sum.steps, "complete", ""));
    // --- sequential stopping: why and when the averaging ended (only with a rule) ---
    if (stop.enabled()) {
        std::string why = stop.reason();
        if (why.empty()) {
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "max: schedule.averaged_cycles reached, undecided after %ld blocks "
                          "(mean %.4g, se %.4g)",
                          stop.blocks(), stop.mean(), stop.se());
            why = buf;
        }
        writer.attr(layout::kDisplacement, kAveragingStop, why);
        writer.attr(layout::kDisplacement, kAveragingCycles,
                    static_cast<std::int64_t>(averaged_done));
        const double ind[3] = {stop.mean(), stop.se(), static_cast<double>(stop.blocks())};
        writer.attr(layout::kDisplacement, kAveragingIndicator, std::span<const double>(ind));
        writer.attr(layout::kDisplacement, kAveragingBlocks,
                    std::span<const double>(stop.block_means()));
    }
    // ---
    writer.attr(layout::kProvenance, layout::kComplete, static_cast<std::int64_t>(1));
    writer.commit();
    sum.xdmf_error = sidecar(opts.out_file);
    return sum;
}

} // namespace gs::engine
