// run_scene: schedule, observers, checkpoints and run-file output (see simulation.hpp).
#include "engine/run/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <span>
#include <type_traits>

#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/io/xdmf.hpp"
#include "engine/observe/field.hpp"
#include "engine/observe/field_checkpoint.hpp"
#include "engine/observe/frames.hpp"
#include "engine/observe/ledger.hpp"
#include "engine/run/probes.hpp"
#include "engine/run/setup.hpp"
#include "engine/run/stopping.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace gs::engine {

namespace {

/// Writes the XDMF sidecar of the run file run_file from its data in read_from (its tmp name:
/// called by the commit before the rename, so a run file under its final name always has its
/// sidecar beside it and a kill never leaves a finished run with a partial one); "" on success,
/// else why not (the run file itself is complete either way, so a failure here never fails the
/// run).
std::string sidecar(const std::string& run_file, const std::string& read_from) {
    try {
        io::write_xdmf(run_file, read_from);
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

// Every member of the checkpointed objects is visited by their checkpoint_state (or below): a
// member added to one of them changes its size, and this check fails to compile until the member
// is added to the list too (a state left out would make a resumed run differ from an
// uninterrupted one). Sizes of the x86-64 / libstdc++ build; other platforms skip the check.
#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(Particles) == 8 + 15 * 24,
              "Particles changed: update Engine::checkpoint_state");
static_assert(sizeof(Drive) == 32 && sizeof(LedgerRates) == 40 && sizeof(LedgerTotals) == 32,
              "System's parts changed: update Engine::checkpoint_state");
static_assert(sizeof(DisplacementField) == 3 * 8 + 16 + 4 * 8 + 28 * 24 + 8,
              "DisplacementField changed: list the new members in its checkpoint_state "
              "(engine/observe/field_checkpoint.hpp)");
static_assert(sizeof(EnergySeries) == 9 * 24, "EnergySeries changed: update series_state");
static_assert(sizeof(Frames) == 5 * 24, "Frames changed: update series_state");
static_assert(sizeof(SettleInfo) == 24, "SettleInfo changed: update run_state");
static_assert(sizeof(Gear6) == 15 * 24 && sizeof(Verlet) == 3 * 24,
              "an integrator changed: update its checkpoint_state");
// The neighbour lists: a new list (e.g. another plane) or history column must be saved too.
// (The history's layout and record widths are the law's, set by Engine::configure, not saved.)
static_assert(sizeof(ContactHistory) ==
                      8 + sizeof(contact::HistoryLayout) + 5 * sizeof(HistoryColumn) &&
                  sizeof(HistoryColumn) == 4 * 24 + 16 + 5 * 24 && sizeof(NeighborList) == 2040,
              "NeighborList or ContactHistory changed: update NeighborList::checkpoint_state");
#endif

/// The ledger rows and particle frames.
template <class A>
void series_state(A& a, EnergySeries& led, Frames& frames) {
    a("ledger.time", led.time);
    a("ledger.kin_t", led.kin_t);
    a("ledger.kin_r", led.kin_r);
    a("ledger.pot", led.pot);
    a("ledger.el", led.el);
    a("ledger.work", led.work);
    a("ledger.dn", led.dn);
    a("ledger.dt", led.dt_);
    a("ledger.res", led.res);
    a("frames.xy", frames.xy);
    a("frames.v", frames.v);
    a("frames.omega", frames.omega);
    a("frames.time", frames.time);
    a("frames.step", frames.step);
}

/// What run_scene's loop carries from one cycle to the next besides the objects.
struct LoopState {
    long cycles_done = 0;
    long s0 = 0;             // step at the drive start
    double wall_before = 0;  // s spent by the earlier attempts
    std::vector<char> start; // UTC start time of the first attempt
};

/// The whole state of a run at a cycle boundary, in one order for writing and reading.
template <class A>
void run_state(A& a, LoopState& ls, Engine& e, DisplacementField& field, EnergySeries& led,
               Frames& frames, SettleInfo& settle) {
    a("run.cycles_done", ls.cycles_done);
    a("run.s0", ls.s0);
    a("run.wall_before", ls.wall_before);
    a("run.start", ls.start);
    a("run.settle", settle);
    e.checkpoint_state(a);
    field.checkpoint_state(a);
    series_state(a, led, frames);
}

/// Identity a checkpoint must match: this build's model version and the scene's canonical text
/// (the id form, without schedule.checkpoint_every).
io::CheckpointId checkpoint_id(const Scene& s) {
    const std::string text = to_canonical_yaml(s);
    return {build::model_version, io::fnv1a64(text.data(), text.size())};
}

} // namespace

RunSummary run_scene(const Scene& s, const RunOptions& opts) {
    if (s.probe.kind == ProbeKind::collision) return run_collision_probe(s, opts);
    const auto t_wall0 = std::chrono::steady_clock::now();
    auto wall = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
    };
    auto warn = [&](const std::string& m) {
        if (opts.warn)
            opts.warn(m);
        else
            std::fprintf(stderr, "warning: %s\n", m.c_str());
    };
    LoopState ls;
    {
        const std::string now = utc_now();
        ls.start.assign(now.begin(), now.end());
    }
    io::RunFileWriter writer(opts.out_file); // nothing under the final name until commit

    Engine e = build_engine(s);
    const Timing tm = resolve_timing(s);
    DisplacementField field;
    const int spc = s.schedule.snapshots_per_cycle;
    auto setup_field = [&] {
        field.setup(s.container.width, s.output.field_height, s.output.field_cell,
                    s.output.block_cycles * spc,
                    static_cast<long>(s.schedule.averaged_cycles) * spc);
    };
    setup_field();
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
        RunHeader h{std::string(ls.start.begin(), ls.start.end()),
                    wall_s,
                    steps,
                    status,
                    std::move(error),
                    tm.dt,
                    e.integrator_name(),
                    e.law_name()};
        return RunRecord{s, opts.provenance, std::move(h), e.sys, field, led, frames, settle};
    };
    auto report = [&](const char* phase, long cycle) {
        if (opts.progress) opts.progress({phase, cycle, cycles, e.sys.step, e.sys.time(), wall()});
    };

    // Checkpoints: resume from one if it is there (a damaged one is ignored, one of another
    // model version or scene refused: read_checkpoint throws InputError).
    const long every = s.schedule.checkpoint_every;
    const std::string ckpt = every > 0 ? io::checkpoint_path(opts.out_file) : std::string();
    const io::CheckpointId ckpt_id = every > 0 ? checkpoint_id(s) : io::CheckpointId{};
    bool resumed = false;
    if (every > 0) {
        try {
            if (const auto c = io::read_checkpoint(ckpt, ckpt_id)) {
                configure_for_resume(e, s);
                // Every count and index is checked against this run's set-up as it is read.
                const io::CheckpointLimits limits = io::run_checkpoint_limits(
                    {static_cast<std::size_t>(e.sys.p.n), static_cast<std::size_t>(e.sys.p.ng),
                     e.rotation(), e.sys.nl.history().enabled, cycles, field.nx(), field.ny(),
                     field.block_intervals(), static_cast<long>(s.schedule.averaged_cycles) * spc});
                io::StateReader rd(c->payload, &limits);
                run_state(rd, ls, e, field, led, frames, settle);
                rd.finish();
                if (ls.cycles_done != c->cycles || ls.cycles_done <= 0 || ls.cycles_done >= cycles)
                    throw io::CheckpointCorrupt(std::string("it holds ")
                                                    .append(std::to_string(ls.cycles_done))
                                                    .append(" cycles done of ")
                                                    .append(std::to_string(cycles)));
                resumed = true;
            }
        } catch (const io::CheckpointCorrupt& err) {
            warn(std::string("ignoring the checkpoint ")
                     .append(ckpt)
                     .append(": ")
                     .append(err.what())
                     .append("; the run starts over"));
            // Nothing of it is kept: every object is built afresh.
            e = build_engine(s);
            setup_field();
            led = EnergySeries{};
            frames = Frames{};
            settle = SettleInfo{};
            const std::string now = utc_now();
            ls = LoopState{};
            ls.start.assign(now.begin(), now.end());
        }
    }
    auto remove_checkpoint = [&] {
        if (every <= 0) return;
        std::error_code ec;
        std::filesystem::remove(ckpt, ec);
    };

    try {
        if (resumed) {
            sum.resumed_at = ls.cycles_done;
            report("shake", ls.cycles_done);
        } else {
            settle_and_start_drive(e, s, settle); // filled as it goes: a failed settle is recorded
            report("settle", 0);
            ls.s0 = e.sys.step;
            if (s.output.ledger) {
                e.reset_ledger();
                led.add(e.sys);
            }
        }
        const long s0 = ls.s0;
        // Steps from the drive start to phase (c + k/spc + snapshot_phase) cycles; a phase > 0
        // lengthens the first transient cycle (or, without one, precedes the first snapshot).
        const double phase = s.schedule.snapshot_phase;
        auto target = [&](long c, long k) {
            return std::lround((static_cast<double>(c * spc + k) / spc + phase) * tm.period /
                               tm.dt);
        };
        io::StateWriter out;
        for (long c = ls.cycles_done; c < cycles; ++c) {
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
                check_energy(e.sys, energy_guard,
                             c + 1); // before the row: no runaway energy reaches the file
                led.add(e.sys);
            }
            if (s.output.snapshot_every > 0 && (c + 1) % s.output.snapshot_every == 0)
                frames.add(e.sys);
            report("shake", c + 1);
            // At a cycle boundary, between advance() calls: the time loop is untouched.
            if (every > 0 && (c + 1) % every == 0 && c + 1 < cycles) {
                const double w0 = wall();
                LoopState now = ls;
                now.cycles_done = c + 1;
                now.wall_before = ls.wall_before + wall();
                out.clear();
                run_state(out, now, e, field, led, frames, settle);
                try {
                    io::write_checkpoint(ckpt, ckpt_id, c + 1, out.bytes());
                    ++sum.checkpoints;
                    sum.checkpoint_bytes = out.bytes().size();
                } catch (const std::exception& err) {
                    warn(std::string(err.what()).append("; the run goes on without it"));
                }
                sum.checkpoint_seconds += wall() - w0;
            }
            if (opts.stop_after_cycles > 0 && c + 1 == opts.stop_after_cycles) {
                sum.stopped = true;
                sum.steps = e.sys.step;
                sum.wall_seconds = wall();
                return sum; // as if killed here: no run file, the checkpoint stays
            }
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
        write_run_file(writer, record(ls.wall_before + wall(), e.sys.step, "failed", err.what()));
        writer.attr(layout::kProvenance, layout::kStopTime, e.sys.time());
        writer.attr(layout::kProvenance, layout::kStopPhase,
                    std::string(e.sys.drive.on ? "shake" : "settle"));
        if (resumed)
            writer.attr(layout::kProvenance, layout::kResumedAt,
                        static_cast<std::int64_t>(sum.resumed_at));
        // The checkpoint stays: an interrupt (the front end's progress callback throws) resumes
        // from it, and a retried guard stop replays the same steps from it.
        writer.commit(failed_path(opts.out_file),
                      [](const std::string& tmp, const std::string& to) { sidecar(to, tmp); });
        throw;
    }
    sum.steps = e.sys.step;
    sum.wall_seconds = ls.wall_before + wall();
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
    if (resumed)
        writer.attr(layout::kProvenance, layout::kResumedAt,
                    static_cast<std::int64_t>(sum.resumed_at));
    writer.commit("", [&sum](const std::string& tmp, const std::string& to) {
        sum.xdmf_error = sidecar(to, tmp);
    });
    remove_checkpoint(); // after the commit: the run file holds everything now
    return sum;
}

} // namespace gs::engine
