// study: the command-line front end. Subcommands: run (one scene, or a sweep: docs/studies.md),
// status (a sweep's results folder), bench (time loop speed), collide (one head-on collision in the
// engine), scene-keys (the scene schema's key table). Exit status: 0 success, 1 run failure, 2
// usage or input error (sweeps: 128 + signal when interrupted).
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "analysis/cli/commands.hpp"
#include "analysis/cli/gsa_command.hpp"
#include "analysis/cli/view_commands.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/run/probes.hpp"
#include "engine/run/setup.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_schema.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "study/cli/progress.hpp"
#include "study/exec/design_table.hpp"
#include "study/exec/mpi.hpp"
#include "study/exec/runner.hpp"
#include "study/sweep/sweep.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace gs;

namespace {

constexpr int kOk = 0, kRunFailed = 1, kUsage = 2;

const char* kTopHelp = R"(usage: study <command> [options]

commands:
  run <scene.yaml> [--out DIR]    run one scene, write DIR/run.h5
  run <sweep.yaml> [options]      run a sweep: DIR/runs/<id>/run.h5, cached and resumable
                                  (--jobs N, --shard K/N, --retry-failed, --dry-run)
  design <sweep.yaml> [--csv F]   list a sweep's design rows (id, seed, replica, block, values)
  status [DIR]                    summarise a sweep's results folder (default: results)
  analyze [DIR]                   profiles, transitions, eta, figures, report.md into DIR/analysis
                                  (default DIR: results/damping)
  gsa --design D.csv --responses R.csv
                                  global sensitivity indices (Morris, Sobol, rank) from CSV files
  show RUN.h5 | DIR [options]     a picture (PNG) or movie (GIF) of a run, a sheet of a study
  export RUN.h5 --format F        a run's frames as a LAMMPS dump or extended XYZ (OVITO)
  eta [--gamma-n G ...]           restitution and energy loss: paper formula, exact ODE, engine
  bench <scene.yaml> [--steps N]  time the shaken scene's time loop
  collide --r1 R --r2 R ...       one head-on collision in the engine
  scene-keys [--markdown]         list every scene-file key: type, unit, default, accepted values
  version                         print version and build information

'study <command> --help' describes each command's options.
Exit status: 0 success, 1 run failure, 2 usage or input error.
)";

/// A path as given, or under studies/ if it does not exist relative to the working directory.
std::string find_input(const std::string& path) {
    if (fs::exists(path)) return path;
    const fs::path alt = fs::path("studies") / path;
    if (fs::exists(alt)) return alt.string();
    return path; // load_scene reports the missing file by the name the user gave
}

po::variables_map parse(int argc, char** argv, const po::options_description& opts,
                        const po::positional_options_description& pos) {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    po::notify(vm);
    return vm;
}

int cmd_run(int argc, char** argv) {
    po::options_description opts("study run <scene.yaml | sweep.yaml> [options]");
    opts.add_options()("help,h", "show this help")(
        "scene", po::value<std::string>(),
        "scene or sweep file (YAML); looked up under studies/ too")(
        "out,o", po::value<std::string>(),
        "output folder (default: results/<scene name>, or the sweep's output)")(
        "quiet,q", "no progress output")("jobs,j", po::value<int>(),
                                         "sweeps: runs at a time (default: one per core)")(
        "shard", po::value<std::string>(),
        "sweeps: only runs with index % N == K (K/N, for job arrays)")(
        "retry-failed", "sweeps: rerun runs that failed earlier")(
        "dry-run,n", "sweeps: list the runs (ids, seeds, state) and write nothing")(
        "mpi-timeout", po::value<double>(),
        "sweeps under mpirun: seconds without a heartbeat after which a rank counts as dead "
        "(default 60)");
    po::positional_options_description pos;
    pos.add("scene", 1);
    const auto vm = parse(argc, argv, opts, pos);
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
    if (study::is_sweep_file(input)) {
        study::RunRequest req;
        req.input = input;
        if (vm.count("out")) req.out = vm["out"].as<std::string>();
        if (vm.count("jobs")) {
            req.jobs = vm["jobs"].as<int>();
            if (req.jobs < 1) throw InputError("--jobs: expected an integer >= 1");
        }
        if (vm.count("shard"))
            study::parse_shard(vm["shard"].as<std::string>(), req.shard_k, req.shard_n);
        if (vm.count("mpi-timeout")) {
            req.mpi_timeout = vm["mpi-timeout"].as<double>();
            if (!(req.mpi_timeout >= 1 && req.mpi_timeout <= 86400))
                throw InputError("--mpi-timeout: expected a number of seconds in [1, 86400]");
        }
        req.retry_failed = vm.count("retry-failed") > 0;
        req.quiet = vm.count("quiet") > 0;
        return vm.count("dry-run") ? study::dry_run(req) : study::run_sweep(req);
    }
    for (const char* o : {"jobs", "shard", "retry-failed", "dry-run", "mpi-timeout"})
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
    const engine::Scene scene = engine::load_scene(input);
    const std::string dir =
        vm.count("out") ? vm["out"].as<std::string>() : (fs::path("results") / scene.name).string();
    fs::create_directories(dir);
    const std::string out = (fs::path(dir) / "run.h5").string();

    engine::RunOptions ro;
    ro.out_file = out;
    Progress bar(!vm.count("quiet"));
    ro.progress = [&](const engine::RunProgress& p) { bar.update(p); };
    try {
        const engine::RunSummary s = engine::run_scene(scene, ro);
        bar.finish();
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
        std::fprintf(stderr, "study run: %s: %s\n(partial results kept in %s)\n",
                     scene.source.c_str(), e.what(), engine::failed_path(out).c_str());
        return kRunFailed;
    }
    return kOk;
}

int cmd_design(int argc, char** argv) {
    po::options_description opts("study design <sweep.yaml> [--csv FILE]");
    opts.add_options()("help,h", "show this help")(
        "sweep", po::value<std::string>(), "sweep file (YAML); looked up under studies/ too")(
        "csv", po::value<std::string>(), "write the design to FILE instead of standard output");
    po::positional_options_description pos;
    pos.add("sweep", 1);
    const auto vm = parse(argc, argv, opts, pos);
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
    if (!vm.count("sweep")) throw InputError("study design: no sweep file given (see --help)");
    const std::string path = find_input(vm["sweep"].as<std::string>());
    if (!study::is_sweep_file(path))
        throw InputError(path + ": not a sweep file (a sweep has a top-level 'scene' key)");
    const study::Sweep sw = study::load_sweep(path);
    const study::Expansion e = study::expand_design(sw);
    const std::string text = study::design_csv(sw, e);
    if (!vm.count("csv")) {
        std::cout << text;
        return kOk;
    }
    const std::string out = vm["csv"].as<std::string>();
    std::ofstream f(out, std::ios::binary);
    if (!(f << text) || !f.flush()) throw InputError(out + ": cannot write the design");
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
    const auto vm = parse(argc, argv, opts, pos);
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
        "warm", po::value<double>()->default_value(1.0), "shaking cycles before timing")(
        "integrator", po::value<std::string>(), "override the scene's integrator: gear6 | verlet")(
        "dt", po::value<double>(), "override the scene's time step, s")("json",
                                                                        "print one JSON object");
    po::positional_options_description pos;
    pos.add("scene", 1);
    const auto vm = parse(argc, argv, opts, pos);
    if (vm.count("help")) {
        std::cout
            << opts
            << "\nSettles and shakes the scene, then times N steps (ledger as in the "
               "scene).\nparticles = grains + wall particles; us_per_step is wall-clock time, "
               "cpu_us_per_step the process's CPU time\n(closer to the cost on a loaded "
               "machine).\n";
        return kOk;
    }
    if (!vm.count("scene")) throw InputError("study bench: missing the scene file argument");
    const long steps = vm["steps"].as<long>();
    if (steps < 10) throw InputError("study bench: --steps must be >= 10");
    engine::Scene scene = engine::load_scene(find_input(vm["scene"].as<std::string>()));
    if (vm.count("integrator")) {
        const std::string k = vm["integrator"].as<std::string>();
        if (k != "gear6" && k != "verlet")
            throw InputError("study bench: --integrator: expected gear6 or verlet, got '" + k +
                             "'");
        scene.integrator.kind =
            k == "gear6" ? engine::IntegratorKind::gear6 : engine::IntegratorKind::verlet;
    }
    if (vm.count("dt")) {
        const double dt = vm["dt"].as<double>();
        if (!(dt > 0 && dt <= 1e-2)) throw InputError("study bench: --dt must be in (0, 1e-2]");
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

int cmd_collide(int argc, char** argv) {
    engine::CollideSpec c;
    std::string integ = "gear6";
    po::options_description opts("study collide [options]");
    opts.add_options()("help,h", "show this help")("r1", po::value<double>(&c.r1)->required(),
                                                   "radius of body 1, cm")(
        "r2", po::value<double>(&c.r2)->required(), "radius of body 2, cm")(
        "gamma-n", po::value<double>(&c.gamma_n)->required(), "normal damping, g/(cm s)")(
        "v", po::value<double>(&c.v)->required(), "relative approach speed, cm/s")(
        "y-eff", po::value<double>(&c.y_eff)->default_value(1e8), "Y/(1-nu^2), dyn/cm^2")(
        "density", po::value<double>(&c.density)->default_value(2.0), "g/cm^3")(
        "integrator", po::value<std::string>(&integ)->default_value("gear6"),
        "gear6 | verlet")("dt", po::value<double>(&c.dt)->default_value(2e-5),
                          "time step, s")("wall", "body 2 is a kinematic wall particle at rest")(
        "no-clamp", "keep the attractive normal force")("json", "print one JSON object");
    po::positional_options_description pos;
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    if (vm.count("help")) {
        std::cout << opts
                  << "\nHead-on collision of two spheres (m = rho 4/3 pi R^3), no gravity, no "
                     "friction.\nReports the restitution coefficient and the contact time.\n";
        return kOk;
    }
    po::notify(vm);
    if (integ != "gear6" && integ != "verlet")
        throw InputError("study collide: --integrator: expected gear6 or verlet, got '" + integ +
                         "'");
    for (const auto& [name, v] : {std::pair{"r1", c.r1},
                                  {"r2", c.r2},
                                  {"v", c.v},
                                  {"dt", c.dt},
                                  {"y-eff", c.y_eff},
                                  {"density", c.density}})
        if (!(v > 0)) throw InputError(std::string("study collide: --") + name + " must be > 0");
    if (!(c.gamma_n >= 0)) throw InputError("study collide: --gamma-n must be >= 0");
    c.integrator =
        integ == "gear6" ? engine::IntegratorKind::gear6 : engine::IntegratorKind::verlet;
    c.wall = vm.count("wall") > 0;
    c.clamp = vm.count("no-clamp") == 0;
    const engine::CollideResult r = engine::collide(c);
    if (vm.count("json")) {
        std::printf("{\"eps\": %.10f, \"contact_time\": %.10g, \"xi_max\": %.8g, \"steps\": %ld}\n",
                    r.eps, r.contact_time, r.xi_max, r.steps);
    } else {
        std::printf("eps = %.6f, contact time = %.6g s, max overlap = %.5g cm (%ld steps)\n", r.eps,
                    r.contact_time, r.xi_max, r.steps);
    }
    return kOk;
}

int cmd_scene_keys(int argc, char** argv) {
    po::options_description opts("study scene-keys [--markdown]");
    opts.add_options()("help,h", "show this help")(
        "markdown", "print a Markdown table (the block of docs/scene-file.md)");
    const po::variables_map vm = parse(argc, argv, opts, {});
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

int main(int argc, char** argv) {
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
