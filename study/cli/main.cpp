// study: the command-line front end. Subcommands: run (one scene, or a sweep: docs/studies.md),
// status (a sweep's results folder), bench (time loop speed), collide (one head-on collision in the
// engine), scene-keys (the scene schema's key table). Exit status: 0 success, 1 run failure, 2
// usage or input error (sweeps: 128 + signal when interrupted).
#include <cstdlib>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/cli/commands.hpp"
#include "analysis/cli/gsa_command.hpp"
#include "analysis/cli/view_commands.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/io/run_file.hpp"
#include "engine/run/probes.hpp"
#include "engine/run/setup.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_schema.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/key_path.hpp"
#include "engine/text/options.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"
#include "study/cli/calibrate.hpp"
#include "study/cli/progress.hpp"
#include "study/cli/responses.hpp"
#include "study/exec/design_table.hpp"
#include "study/exec/mpi.hpp"
#include "study/exec/runner.hpp"
#include "study/exec/store.hpp"
#include "study/sweep/sweep.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace gs;

namespace {

constexpr int kOk = 0, kRunFailed = 1, kUsage = 2;

const char* kTopHelp = R"(usage: study <command> [options]

commands:
  run <scene.yaml> [--out DIR]    run one scene, write DIR/run.h5 (--set KEY=VALUE changes a
                                  scene key)
  run <sweep.yaml> [options]      run a sweep: DIR/runs/<id>/run.h5, cached and resumable
                                  (--jobs N, --shard K/N, --retry-failed, --dry-run)
  design <sweep.yaml> [--csv F]   list a sweep's design rows (id, seed, replica, block, values)
  status [DIR]                    summarise a sweep's results folder (default: results)
  analyze [DIR]                   profiles, wall flow, transitions, eta, figures, report.md into
                                  DIR/analysis for a sweep, a run folder or a folder of run
                                  folders (default DIR: results/damping)
  gsa --design D.csv --responses R.csv
                                  global sensitivity indices (Morris, Sobol, rank) from CSV files
  show RUN.h5 | DIR [options]     a picture (PNG) or movie (GIF) of a run, a sheet of a study
  export RUN.h5 --format F        a run's frames as a LAMMPS dump or extended XYZ (OVITO)
  eta [--gamma-n G ...] [--scene F]
                                  restitution and energy loss: paper formula, exact ODE, engine
  bench <scene.yaml> [--steps N]  time the shaken scene's time loop
  collide --r1 R --gamma-n G --v V ...
                                  one head-on collision in the engine
  scene-keys [--markdown]         list every scene-file key: type, unit, default, accepted values
  version                         print version and build information

'study <command> --help' describes each command's options.
Exit status: 0 success, 1 run failure, 2 usage or input error.
)";

/// The repository's root: the source folder compiled in (GS_SOURCE_DIR, where the build was
/// configured), else the first folder above the binary that holds studies/scenes (a moved tree).
fs::path repository_root() {
    std::error_code ec;
#ifdef GS_SOURCE_DIR
    if (fs::is_directory(fs::path(GS_SOURCE_DIR) / "studies", ec)) return GS_SOURCE_DIR;
#endif
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    for (fs::path d = exe.parent_path(); !d.empty() && d != d.root_path(); d = d.parent_path())
        if (fs::is_directory(d / "studies" / "scenes", ec)) return d;
    return {};
}

/// A scene or sweep path: as given (relative to the working directory), else under the working
/// directory's studies/, else under the repository's studies/. A missing file is an InputError
/// listing every path tried; a path that is there but is a folder (or another non-file) is
/// refused as such, not as missing.
std::string find_input(const std::string& path) {
    std::vector<fs::path> tried{fs::path(path)};
    if (fs::path(path).is_relative()) {
        tried.push_back(fs::path("studies") / path);
        if (const fs::path root = repository_root(); !root.empty())
            tried.push_back(root / "studies" / path);
    }
    std::error_code ec;
    for (const fs::path& t : tried)
        if (fs::is_regular_file(t, ec)) return t.string();
    for (const fs::path& t : tried)
        if (fs::exists(t, ec))
            throw InputError(
                t.string() +
                (fs::is_directory(t, ec) ? ": is a directory" : ": is not a regular file") +
                ", expected a scene or sweep file (YAML)");
    std::string list;
    for (const fs::path& t : tried)
        list += (list.empty() ? "" : ", ") + t.string();
    throw InputError(path + ": no such file (tried " + list + ")");
}

/// The scene of `path` with the --set KEY=VALUE overrides applied at their dotted keys before
/// validation (so a value is checked exactly as in the file, and enters the canonical scene and
/// the run id). A malformed override or an unknown key is an InputError naming it.
engine::Scene scene_with_overrides(const std::string& path, const std::vector<std::string>& sets) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read the scene file");
    std::ostringstream text;
    text << in.rdbuf();
    YAML::Node root = text::load_yaml(text.str(), path);
    const std::vector<std::string> keys = engine::scene_key_list();
    std::vector<std::string> seen;
    for (const std::string& kv : sets) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("--set '" + kv +
                             "': expected KEY=VALUE, e.g. --set container.width=60");
        const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
        if (!engine::is_scene_key(key))
            throw InputError("--set '" + kv + "': '" + key + "' is not a scene key" +
                             text::did_you_mean(key, keys) + " (study scene-keys lists them)");
        if (std::find(seen.begin(), seen.end(), key) != seen.end())
            throw InputError("--set: key '" + key + "' given twice");
        seen.push_back(key);
        text::set_at_path(root, key, value, false);
    }
    try {
        return engine::scene_from_node(root, path);
    } catch (const text::SourceError& e) {
        for (const std::string& kv : sets)
            if (kv.compare(0, e.key().size() + 1, e.key() + "=") == 0)
                throw InputError("--set '" + kv + "' (" + path + "): " + e.message());
        throw;
    }
}

/// Refuses an --out folder that holds another scene's run.h5 or run.failed.h5 (the folder would
/// mix two scenes: a stale failure beside a new result, or a result that is not this scene's).
void check_out_folder(const engine::Scene& scene, const std::string& out,
                      const std::string& failed) {
    const std::string mine = engine::to_canonical_yaml(scene);
    for (const std::string& f : {out, failed}) {
        if (!fs::exists(f)) continue;
        std::string theirs;
        try {
            const engine::io::RunFileReader r(f);
            theirs = engine::to_canonical_yaml(
                engine::parse_scene(r.read_string(engine::layout::kSceneDataset), f));
        } catch (const std::exception&) {
            theirs.clear(); // unreadable, or written by another program: not this scene's
        }
        if (theirs != mine)
            throw InputError(f + " holds " +
                             (theirs.empty() ? std::string("a file that is not a readable run of "
                                                           "this scene")
                                             : std::string("a run of another scene")) +
                             ": choose another --out, or remove the file to replace it");
    }
}

/// SIGINT/SIGTERM/SIGHUP during a single run: recorded, so the run stops at its next progress
/// report with its data in run.failed.h5 and says so; a second signal kills the process.
class InterruptGuard {
  public:
    InterruptGuard() {
        for (int s : {SIGINT, SIGTERM, SIGHUP})
            std::signal(s, on_signal);
    }
    ~InterruptGuard() {
        for (int s : {SIGINT, SIGTERM, SIGHUP})
            std::signal(s, SIG_DFL);
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    static int signal() { return caught_; }

  private:
    static void on_signal(int sig) {
        caught_ = sig;
        std::signal(sig, SIG_DFL);
    }
    static inline volatile std::sig_atomic_t caught_ = 0;
};

int cmd_run(int argc, char** argv) {
    po::options_description opts("study run <scene.yaml | sweep.yaml> [options]");
    opts.add_options()("help,h", "show this help")(
        "scene", po::value<std::string>(),
        "scene or sweep file (YAML); looked up under studies/ too")(
        "out,o", po::value<std::string>(),
        "output folder (default: results/<scene name>, or the sweep's output)")(
        "set,s", po::value<std::vector<std::string>>()->composing(),
        "KEY=VALUE: set one scene key (repeatable; validated like the file, enters the "
        "canonical scene and the run id); scenes only")("quiet,q", "no progress output")(
        "jobs,j", po::value<int>(),
        "sweeps: runs at a time (default: one per core); a single scene is a pool of one")(
        "shard", po::value<std::string>(),
        "sweeps: only runs with index % N == K (K/N, for job arrays)")(
        "retry-failed", "sweeps: rerun runs that failed earlier")(
        "dry-run,n", "sweeps: list the runs (ids, seeds, state) and write nothing")(
        "mpi-timeout", po::value<double>(),
        "sweeps under mpirun: seconds without a heartbeat after which a rank counts as dead "
        "(default 60)");
    po::positional_options_description pos;
    pos.add("scene", 1);
    const auto vm = text::parse_options(argc, argv, opts, pos, "run");
    if (vm.count("help")) {
        std::cout
            << opts
            << "\nA scene writes DIR/run.h5 (see docs/run-file.md). A sweep writes "
               "DIR/runs/<id>/run.h5,\nDIR/index.csv and DIR/sweep.yaml; finished runs "
               "are skipped (docs/studies.md).\nUnder mpirun, rank 0 hands the runs to the "
               "other ranks; start it with `mpirun --enable-recovery`\nso that a rank that dies "
               "loses only its run (docs/studies.md, 'Executors').\n";
        return kOk;
    }
    if (!vm.count("scene")) throw InputError("missing the scene or sweep file argument");
    const std::string input = find_input(vm["scene"].as<std::string>());
    if (vm.count("jobs") && vm["jobs"].as<int>() < 1)
        throw InputError("--jobs: expected an integer >= 1");
    if (study::is_sweep_file(input)) {
        if (vm.count("set"))
            throw InputError("--set applies to a single scene; " + input +
                             " is a sweep (put the value in its `set:` block)");
        study::RunRequest req;
        req.input = input;
        if (vm.count("out")) req.out = vm["out"].as<std::string>();
        if (vm.count("jobs")) req.jobs = vm["jobs"].as<int>();
        if (vm.count("shard"))
            study::parse_shard(vm["shard"].as<std::string>(), req.shard_k, req.shard_n);
        if (vm.count("mpi-timeout")) {
            req.mpi_timeout = vm["mpi-timeout"].as<double>();
            if (!(req.mpi_timeout >= 1 && req.mpi_timeout <= 86400))
                throw InputError("--mpi-timeout: expected a number of seconds in [1, 86400]");
        }
        req.retry_failed = vm.count("retry-failed") > 0;
        req.quiet = vm.count("quiet") > 0;
        if (study::load_sweep(input).calibrate) // waves of runs (study/cli/calibrate.hpp)
            return vm.count("dry-run") ? study::dry_run_calibration(req)
                                       : study::run_calibration(req);
        return vm.count("dry-run") ? study::dry_run(req) : study::run_sweep(req);
    }
    // --jobs is accepted on a scene (one run is a pool of one); the sweep-only options are not.
    for (const char* o : {"shard", "retry-failed", "dry-run", "mpi-timeout"})
        if (vm.count(o))
            throw InputError(std::string("--") + o + " applies to sweeps; " + input +
                             " is a scene (a sweep file has a top-level 'scene' key)");
    if (study::launcher_size() > 1) {
        // Rank 0 reports the refusal and exits 2: a non-zero exit of another rank could make
        // mpirun kill rank 0 before it has printed why.
        if (study::launcher_rank() != 0) return kOk;
        throw InputError(input + " is a single scene: under mpirun every rank would write the "
                                 "same run file; run it without mpirun");
    }
    const engine::Scene scene =
        vm.count("set") ? scene_with_overrides(input, vm["set"].as<std::vector<std::string>>())
                        : engine::load_scene(input);
    const std::string dir =
        vm.count("out") ? vm["out"].as<std::string>() : (fs::path("results") / scene.name).string();
    study::ensure_output_folder(dir, vm.count("out") ? "--out " + dir
                                                     : "default output folder of " + input);
    const std::string out = (fs::path(dir) / "run.h5").string();
    const std::string failed = engine::failed_path(out);
    check_out_folder(scene, out, failed);

    engine::RunOptions ro;
    ro.out_file = out;
    Progress bar(!vm.count("quiet"));
    InterruptGuard interrupt;
    ro.progress = [&](const engine::RunProgress& p) {
        bar.update(p);
        if (const int sig = InterruptGuard::signal())
            throw RunError(std::string("interrupted by signal ")
                               .append(std::to_string(sig))
                               .append(" at t = ")
                               .append(std::to_string(p.sim_time))
                               .append(" s (")
                               .append(p.phase)
                               .append(", cycle ")
                               .append(std::to_string(p.cycle))
                               .append(" of ")
                               .append(std::to_string(p.cycles))
                               .append(")"));
    };
    try {
        const engine::RunSummary s = engine::run_scene(scene, ro);
        bar.finish();
        if (s.resumed_at >= 0)
            std::printf("resumed from the checkpoint %s after cycle %ld\n",
                        engine::io::checkpoint_path(out).c_str(), s.resumed_at);
        if (s.checkpoints > 0)
            std::printf("%ld checkpoints of %.2f MB written in %.3f s\n", s.checkpoints,
                        static_cast<double>(s.checkpoint_bytes) / 1e6, s.checkpoint_seconds);
        // The new result replaces whatever failed before in this folder (the same scene: the
        // check above refused another scene's files).
        std::error_code ec;
        if (fs::remove(failed, ec))
            std::printf("removed %s (an earlier failed attempt of this scene)\n", failed.c_str());
        if (scene.probe.kind == engine::ProbeKind::collision) {
            std::printf("wrote %s: collision probe, %ld steps per collision, %.1f s with %d timed "
                        "repetitions (h5dump -g /observables/collision %s)\n",
                        out.c_str(), s.steps, s.wall_seconds, scene.probe.repeat, out.c_str());
            return kOk;
        }
        std::printf("wrote %s: %ld steps in %.1f s (%.2f us/step), %ld list rebuilds, "
                    "ledger residual %.2e of the wall work\n",
                    out.c_str(), s.steps, s.wall_seconds, 1e6 * s.wall_seconds / s.steps,
                    s.rebuilds, s.ledger_relative_residual);
    } catch (const RunError& e) {
        bar.finish();
        if (const int sig = InterruptGuard::signal()) {
            const std::string ckpt = engine::io::checkpoint_path(out);
            const bool resumable = scene.schedule.checkpoint_every > 0 && fs::exists(ckpt);
            std::fprintf(stderr,
                         "study run: %s: %s\n(partial results kept in %s; run the "
                         "command again to %s)\n",
                         scene.source.c_str(), e.what(), failed.c_str(),
                         resumable ? ("resume from " + ckpt).c_str() : "start over");
            return 128 + sig;
        }
        std::fprintf(stderr, "study run: %s: %s\n(partial results kept in %s)\n",
                     scene.source.c_str(), e.what(), failed.c_str());
        return kRunFailed;
    }
    return kOk;
}

/// Writes `text` to `path` whole or not at all: a regular file (or a new one) through a temporary
/// file in its folder, renamed over it once every byte is written, flushed and closed; a device
/// or pipe (/dev/stdout, /dev/full) directly. A folder that cannot take the file, or a path that
/// is a folder, is an InputError (exit 2); a failed write or close (a full disk: ENOSPC, EIO) a
/// runtime_error (exit 1), each naming the path and the system's reason, with the temporary
/// file removed and any file already at `path` left as it was.
void write_whole_file(const std::string& path, const std::string& text, const std::string& what) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st))
        throw InputError(path + ": cannot write " + what + ": it is a directory");
    const bool direct = fs::exists(st) && !fs::is_regular_file(st);
    const std::string target =
        direct ? path : path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
    std::FILE* f = std::fopen(target.c_str(), "wb");
    if (!f)
        throw InputError(path + ": cannot write " + what + ": " + std::strerror(errno) +
                         (direct ? "" : " (creating " + target + ")"));
    int err = 0; // the first failure's errno
    errno = 0;
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fflush(f) != 0 ||
        (!direct && ::fsync(::fileno(f)) != 0))
        err = errno ? errno : EIO;
    if (std::fclose(f) != 0 && err == 0) err = errno ? errno : EIO;
    if (err == 0 && !direct && std::rename(target.c_str(), path.c_str()) != 0) err = errno;
    if (err != 0) {
        if (!direct) std::remove(target.c_str());
        throw std::runtime_error(path + ": cannot write " + what + ": " + std::strerror(err) +
                                 (direct ? "" : " (nothing written there)"));
    }
}

int cmd_design(int argc, char** argv) {
    po::options_description opts("study design <sweep.yaml> [--csv FILE]");
    opts.add_options()("help,h", "show this help")(
        "sweep", po::value<std::string>(), "sweep file (YAML); looked up under studies/ too")(
        "csv", po::value<std::string>(), "write the design to FILE instead of standard output");
    po::positional_options_description pos;
    pos.add("sweep", 1);
    const auto vm = text::parse_options(argc, argv, opts, pos, "design");
    if (vm.count("help")) {
        std::cout << opts
                  << "\nThe expanded design of a sweep, without running anything: one row per "
                     "design row with\nthe columns id,seed,replica,block, then every varied key "
                     "(\"variant\" with variants,\nthe grid axes, the sampled factors). block: A, "
                     "B, AB<i>, BA<i> for saltelli samples,\nT<t>S<s> for morris trajectory t "
                     "step s, empty otherwise. A scene that several sample\npoints share is one "
                     "run: its id appears in each of their rows.\n";
        return kOk;
    }
    if (!vm.count("sweep")) throw InputError("no sweep file given (see --help)");
    const std::string path = find_input(vm["sweep"].as<std::string>());
    if (!study::is_sweep_file(path))
        throw InputError(path + ": not a sweep file (a sweep has a top-level 'scene' key)");
    const study::Sweep sw = study::load_sweep(path);
    const study::Expansion e = study::expand_design(sw);
    const std::string text = study::design_csv(sw, e);
    if (!vm.count("csv")) {
        std::cout << text << std::flush;
        if (!std::cout)
            throw std::runtime_error("cannot write the design to standard output: " +
                                     std::string(std::strerror(errno)));
        return kOk;
    }
    const std::string out = vm["csv"].as<std::string>();
    write_whole_file(out, text, "the design");
    std::printf("%s: %zu design rows (%zu points x %d replicas), %zu distinct runs -> %s\n",
                sw.name.c_str(), e.rows.size(), sw.points(), sw.replicas, e.runs.size(),
                out.c_str());
    return kOk;
}

int cmd_status(int argc, char** argv) {
    po::options_description opts("study status [DIR]");
    opts.add_options()("help,h",
                       "show this help")("dir", po::value<std::string>()->default_value("results"),
                                         "a sweep's results folder, or a folder of them")(
        "check", "exit status 1 unless every run listed in index.csv is done");
    po::positional_options_description pos;
    pos.add("dir", 1);
    const auto vm = text::parse_options(argc, argv, opts, pos, "status");
    if (vm.count("help")) {
        std::cout << opts
                  << "\nCounts per state (done, failed, running, pending), failed runs with "
                     "their errors,\nruns lost with a dead MPI rank and the total wall time, "
                     "from DIR/index.csv and the\nrun folders. --check: exit status 1 unless "
                     "every run is done (a script's test after\n`mpirun --enable-recovery`, "
                     "which exits 0 whatever the ranks return).\n";
        return kOk;
    }
    return study::show_status(vm["dir"].as<std::string>(), vm.count("check") > 0);
}

int cmd_bench(int argc, char** argv) {
    po::options_description opts("study bench <scene.yaml> [options]");
    opts.add_options()("help,h", "show this help")("scene", po::value<std::string>(),
                                                   "scene file (YAML)")(
        "steps,n", po::value<long>()->default_value(20000), "timed steps")(
        "warm", po::value<double>()->default_value(1.0, "1"), "shaking cycles before timing")(
        "integrator", po::value<std::string>(), "override the scene's integrator: gear6 | verlet")(
        "dt", po::value<double>(), "override the scene's time step, s")("json",
                                                                        "print one JSON object");
    po::positional_options_description pos;
    pos.add("scene", 1);
    const auto vm = text::parse_options(argc, argv, opts, pos, "bench");
    if (vm.count("help")) {
        std::cout
            << opts
            << "\nSettles and shakes the scene, then times N steps (ledger as in the "
               "scene).\nparticles = grains + wall particles; us_per_step is wall-clock time, "
               "cpu_us_per_step the process's CPU time\n(closer to the cost on a loaded "
               "machine).\n";
        return kOk;
    }
    if (!vm.count("scene")) throw InputError("missing the scene file argument");
    const long steps = vm["steps"].as<long>();
    if (steps < 10) throw InputError("--steps must be >= 10");
    engine::Scene scene = engine::load_scene(find_input(vm["scene"].as<std::string>()));
    if (vm.count("integrator")) {
        const std::string k = vm["integrator"].as<std::string>();
        if (k != "gear6" && k != "verlet")
            throw InputError("--integrator: expected gear6 or verlet, got '" + k + "'");
        scene.integrator.kind =
            k == "gear6" ? engine::IntegratorKind::gear6 : engine::IntegratorKind::verlet;
    }
    if (vm.count("dt")) {
        const double dt = vm["dt"].as<double>();
        if (!(dt > 0 && dt <= 1e-2)) throw InputError("--dt must be in (0, 1e-2]");
        scene.integrator.dt = dt;
        scene.integrator.dt_auto = false;
    }
    const engine::BenchResult b = engine::bench(scene, steps, vm["warm"].as<double>());
    if (vm.count("json")) {
        std::printf("{\"us_per_step\": %.4f, \"ns_per_particle_step\": %.4f, "
                    "\"contacts_per_step\": %.2f, \"particles\": %ld, \"steps\": %ld, "
                    "\"integrator\": \"%s\", \"dt\": %.6g, \"rebuilds\": %ld, \"law\": \"%s\", "
                    "\"cpu_us_per_step\": %.4f, \"pairs_per_step\": %.1f, \"state_bytes\": %zu}\n",
                    b.us_per_step, b.ns_per_particle_step, b.contacts_per_step, b.particles,
                    b.steps, b.integrator.c_str(), b.dt, b.rebuilds, b.law.c_str(),
                    b.cpu_us_per_step, b.pairs_per_step, b.state_bytes);
    } else {
        std::printf("%s: %ld particles, %s, dt = %g s, law %s\n", scene.source.c_str(), b.particles,
                    b.integrator.c_str(), b.dt, b.law.c_str());
        std::printf("  %.3f us/step (CPU %.3f), %.3f ns per particle-step, %.1f contacts/step, "
                    "%.0f listed pairs, %ld rebuilds in %ld steps, state %.1f kB\n",
                    b.us_per_step, b.cpu_us_per_step, b.ns_per_particle_step, b.contacts_per_step,
                    b.pairs_per_step, b.rebuilds, b.steps,
                    1e-3 * static_cast<double>(b.state_bytes));
    }
    return kOk;
}

/// Production time step of each integrator (as studies/scenes/paper.yaml and docs/model.md §3
/// choose them): velocity Verlet 3e-5 s, Gear-6 1e-5 s (at 2e-5 s Gear-6 misses the 1e-3
/// restitution bound: docs/validation.md, "Numerical findings that shaped the defaults").
constexpr double kVerletDt = 3e-5, kGear6Dt = 1e-5;
/// The usual DEM rule wants >= 20-50 steps per contact (docs/model.md §3); below 20 a collision
/// is reported as under-resolved.
constexpr double kMinContactSteps = 20;

/// Every option of `required` that the command line lacks, as one message ("" when none).
std::string missing_options(const po::variables_map& vm,
                            std::initializer_list<const char*> required) {
    std::string miss;
    int n = 0;
    for (const char* o : required)
        if (!vm.count(o)) {
            miss += (miss.empty() ? "--" : ", --") + std::string(o);
            ++n;
        }
    if (n == 0) return miss;
    return std::string(n > 1 ? "missing the required options " : "missing the required option ")
        .append(miss);
}

int cmd_collide(int argc, char** argv) {
    engine::CollideSpec c;
    std::string integ = "gear6";
    po::options_description opts("study collide [options]");
    opts.add_options()("help,h", "show this help")("r1", po::value<double>(&c.r1),
                                                   "radius of body 1, cm (required)")(
        "r2", po::value<double>(&c.r2), "radius of body 2, cm (default: r1)")(
        "gamma-n", po::value<double>(&c.gamma_n), "normal damping, g/(cm s) (required)")(
        "v", po::value<double>(&c.v), "relative approach speed, cm/s (required)")(
        "y-eff", po::value<double>(&c.y_eff)->default_value(1e8, "1e8"), "Y/(1-nu^2), dyn/cm^2")(
        "density", po::value<double>(&c.density)->default_value(2.0, "2"), "g/cm^3")(
        "integrator", po::value<std::string>(&integ)->default_value("gear6"), "gear6 | verlet")(
        "dt", po::value<double>(&c.dt),
        "time step, s (default: the integrator's production step, gear6 1e-05, verlet 3e-05)")(
        "wall", "body 2 is a kinematic wall particle at rest")(
        "max-overlap-fraction", po::value<double>(&c.overlap_fraction)->default_value(1.0, "1"),
        "stop when the overlap exceeds this fraction of the smaller radius (at most 2, as the "
        "scene's guard.max_overlap_fraction)")("no-clamp", "keep the attractive normal force")(
        "json", "print one JSON object");
    const po::variables_map vm = text::parse_options(argc, argv, opts, {}, "collide");
    if (vm.count("help")) {
        std::cout << opts
                  << "\nHead-on collision of two spheres (m = rho 4/3 pi R^3), no gravity, no "
                     "friction.\nReports the restitution coefficient and the contact time. A "
                     "contact shorter than 20 steps\nis reported as under-resolved (a warning); "
                     "a restitution coefficient above 1 (energy\ncreated: the step is far too "
                     "large) is refused with exit status 1.\n";
        return kOk;
    }
    if (const std::string m = missing_options(vm, {"r1", "gamma-n", "v"}); !m.empty())
        throw InputError(m + " (see 'study collide --help')");
    if (!vm.count("r2")) c.r2 = c.r1;
    if (integ != "gear6" && integ != "verlet")
        throw InputError("--integrator: expected gear6 or verlet, got '" + integ + "'");
    c.integrator =
        integ == "gear6" ? engine::IntegratorKind::gear6 : engine::IntegratorKind::verlet;
    if (!vm.count("dt")) c.dt = integ == "gear6" ? kGear6Dt : kVerletDt;
    for (const auto& [name, v] : {std::pair{"r1", c.r1},
                                  {"r2", c.r2},
                                  {"v", c.v},
                                  {"dt", c.dt},
                                  {"y-eff", c.y_eff},
                                  {"density", c.density}})
        if (!(v > 0) || !std::isfinite(v))
            throw InputError(std::string("--") + name + " must be > 0");
    if (!(c.gamma_n >= 0) || !std::isfinite(c.gamma_n)) throw InputError("--gamma-n must be >= 0");
    c.wall = vm.count("wall") > 0;
    c.clamp = vm.count("no-clamp") == 0;
    const engine::CollideResult r = engine::collide(c);
    const double contact_steps = r.contact_time / c.dt;
    if (vm.count("json")) {
        std::printf("{\"eps\": %.10f, \"contact_time\": %.10g, \"xi_max\": %.8g, \"steps\": %ld, "
                    "\"contact_steps\": %.1f, \"dt\": %.6g}\n",
                    r.eps, r.contact_time, r.xi_max, r.steps, contact_steps, c.dt);
    } else {
        std::printf("eps = %.6f, contact time = %.6g s, max overlap = %.5g cm (%ld steps, %.1f "
                    "in contact; %s dt = %g s)\n",
                    r.eps, r.contact_time, r.xi_max, r.steps, contact_steps, integ.c_str(), c.dt);
    }
    if (r.eps > 1.0) {
        std::fprintf(stderr,
                     "study collide: eps = %.4g > 1: the integration created energy, so the "
                     "result is not a restitution coefficient; the contact spans %.1f steps of "
                     "dt = %g s (at least %.0f are needed): lower --dt\n",
                     r.eps, contact_steps, c.dt, kMinContactSteps);
        return kRunFailed;
    }
    if (contact_steps < kMinContactSteps)
        std::fprintf(stderr,
                     "study collide: warning: the contact spans only %.1f steps of dt = %g s "
                     "(fewer than %.0f): eps and the contact time are not resolved; lower --dt\n",
                     contact_steps, c.dt, kMinContactSteps);
    return kOk;
}

int cmd_scene_keys(int argc, char** argv) {
    po::options_description opts("study scene-keys [--markdown]");
    opts.add_options()("help,h", "show this help")(
        "markdown", "print a Markdown table (the block of docs/scene-file.md)");
    const po::variables_map vm = text::parse_options(argc, argv, opts, {}, "scene-keys");
    if (vm.count("help")) {
        std::cout << opts
                  << "\nEvery scalar key of the scene schema in canonical order, with its type, "
                     "unit, default,\naccepted values and meaning. The table in "
                     "docs/scene-file.md is this command's\n--markdown output, between its "
                     "scene-keys marker lines (a unit test compares them).\n";
        return kOk;
    }
    std::fputs(engine::scene_keys_table(vm.count("markdown") > 0).c_str(), stdout);
    return kOk;
}

} // namespace

int dispatch(int argc, char** argv) {
    gs::study::register_analysis_responses(); // the names a sweep's `refine:` block may use
    gs::study::register_calibration_kind();   // a sweep's `calibrate:` block (its waves)
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
        std::string(argv[1]) == "help") {
        std::fputs(kTopHelp, argc < 2 ? stderr : stdout);
        return argc < 2 ? kUsage : kOk;
    }
    const std::string cmd = argv[1];
    try {
        if (cmd == "run") return cmd_run(argc - 1, argv + 1);
        if (cmd == "status") return cmd_status(argc - 1, argv + 1);
        if (cmd == "analyze") return analysis::analyze_command(argc - 1, argv + 1);
        if (cmd == "gsa") return analysis::gsa_command(argc - 1, argv + 1);
        if (cmd == "eta") return analysis::eta_command(argc - 1, argv + 1);
        if (cmd == "show") return analysis::show_command(argc - 1, argv + 1);
        if (cmd == "export") return analysis::export_command(argc - 1, argv + 1);
        if (cmd == "bench") return cmd_bench(argc - 1, argv + 1);
        if (cmd == "collide") return cmd_collide(argc - 1, argv + 1);
        if (cmd == "design") return cmd_design(argc - 1, argv + 1);
        if (cmd == "scene-keys") return cmd_scene_keys(argc - 1, argv + 1);
        if (cmd == "version") {
            std::printf("grainshake %s (model %d, git %s, %s, %s)\n", engine::build::version,
                        engine::build::model_version, engine::build::git_revision,
                        engine::build::compiler, engine::build::build_type);
            return kOk;
        }
        std::fprintf(stderr, "study: unknown command '%s'\n\n%s", cmd.c_str(), kTopHelp);
        return kUsage;
    } catch (const po::error& e) {
        std::fprintf(stderr, "study %s: %s (see 'study %s --help')\n", cmd.c_str(), e.what(),
                     cmd.c_str());
        return kUsage;
    } catch (const InputError& e) {
        std::fprintf(stderr, "study %s: %s\n", cmd.c_str(), e.what());
        return kUsage;
    } catch (const RunError& e) {
        std::fprintf(stderr, "study %s: run failed: %s\n", cmd.c_str(), e.what());
        return kRunFailed;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "study %s: error: %s\n", cmd.c_str(), e.what());
        return kRunFailed;
    }
}

int main(int argc, char** argv) {
    const int status = dispatch(argc, argv);
    // After a failed HDF5 close (a full disk) the library's own termination would crash on the
    // half-closed file (engine/io/h5file.hpp, hdf5_close_failed): end without exit-time
    // destructors. Every file this program wrote is complete or removed by then.
    if (gs::engine::io::hdf5_close_failed()) {
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        std::_Exit(status);
    }
    return status;
}
