// `study analyze` and `study eta` (see commands.hpp; docs/analysis.md).
#include "analysis/cli/commands.hpp"

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/accuracy/bed.hpp"
#include "analysis/cli/options.hpp"
#include "analysis/convergence/convergence.hpp"
#include "analysis/eta/eta_table.hpp"
#include "analysis/gsa/global_study.hpp"
#include "analysis/phase/phase_map.hpp"
#include "analysis/report/pipeline.hpp"
#include "analysis/sensitivity/sensitivity.hpp"
#include "analysis/stability/stability.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/layout.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/options.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const char* kAnalyzeMore = R"(
Reads DIR/runs/*/run.h5 (a sweep), DIR/run.h5 (one `study run --out DIR`) or DIR/*/run.h5 (a
folder of such runs); complete runs only (failed, partial and foreign files are listed as left
out), and DIR/sweep.yaml's optional `analysis:` block; flags override that block. Writes
DIR/analysis/ (or --out): runs.csv, left_out.csv, surface.csv, profiles.csv, profiles_mean.csv,
fields_mean.csv, rolls.csv, wall_flow.csv (the direction of the flow along the walls, W, per
gamma_n with its seed standard error), transitions.json (with the gamma_n where W changes sign,
and warnings), eta.csv, report.md, and the figures fig1_fields,
fig2_map, fig_indicators, fig_eta, fig_particles (.png with .gp and .dat beside). Without gnuplot
(or with --no-figures, or GS_NO_GNUPLOT=1) the figures are skipped and the report says so.
Columns default to x = 0.1 and 0.3 of the box width (10 and 30 in the paper's L = 100).
With `analysis: {kind: stability}` in sweep.yaml: stability.csv and report.md (guard stops,
ledger checks, non-finite outputs, dt: auto); exit 1 on a violation (docs/validation.md,
"Numerical stability"). With `analysis: {kind: sensitivity-global}` (or --kind
sensitivity-global): a sampled design's responses.csv, gsa.csv, classes.csv, scatter figures and
report.md from DIR/design.csv (docs/analysis.md, "Global sensitivity of a study"). With
`analysis: {kind: phase-map, axes: [KEY_A, KEY_B]}`: phase.csv, phase_runs.csv,
phase_boundaries.csv, phase_map.png and report.md, the wall-flow class of every grid point and
the boundaries between classes (docs/analysis.md, "Phase maps"). Details: docs/analysis.md.
)";

} // namespace

int analyze_command(int argc, char** argv) {
    double cell = 0, bulk_x = 0, surface_x = 0, col_w = 0, bottom = 0, band = 0, frac = 0, sig = 0,
           kw = 0, kc = 0, psi_t = 0, psi_k = 0;
    int boot = 0, min_cells = 0, levels = 0, bins = 0, blocks = 0, seeds = 0;
    std::string conv_blocks, conv_seeds;
    double confidence = 0;
    std::uint64_t boot_seed = 0;
    std::string kernel, colour, prun, sweep, out, dir, kind, responses, method, rank_by, units;
    po::options_description opts("study analyze [DIR] [options]");
    opts.add_options()("help,h", "show this help")(
        "dir", po::value<std::string>(&dir)->default_value("results/damping"), "study folder")(
        "out,o", po::value<std::string>(&out), "output folder (default DIR/analysis)")(
        "cell", po::value<double>(&cell),
        "cell size in cm: a whole multiple of the stored cell (binning) or the kernel grid")(
        "bulk-x", po::value<double>(&bulk_x), "bulk-roll column x, cm (default 0.1 width)")(
        "surface-x", po::value<double>(&surface_x),
        "surface-roll column x, cm (default 0.3 width)")("column-width", po::value<double>(&col_w),
                                                         "column width, cm (default 2)")(
        "bottom", po::value<double>(&bottom), "bottom layer excluded, cm (default 6)")(
        "surface-band", po::value<double>(&band), "top band depth, cm (default 4)")(
        "surface-fraction", po::value<double>(&frac),
        "surface: area fraction below this fraction of its bulk value (default 0.5)")(
        "significance", po::value<double>(&sig), "standard errors for presence (default 2)")(
        "bootstrap", po::value<int>(&boot), "bootstrap resamples (default 1000)")(
        "bootstrap-seed", po::value<std::uint64_t>(&boot_seed), "bootstrap seed (default 1)")(
        "kernel", po::value<std::string>(&kernel),
        "binning (default) | gaussian | lucy (needs particle frames)")(
        "kernel-width", po::value<double>(&kw),
        "cm: Gaussian sigma or Lucy support h (default auto: 0.5 or 1.5 cells)")(
        "kernel-cutoff", po::value<double>(&kc), "cm: Gaussian cutoff (default auto: 3 sigma)")(
        "psi-threshold", po::value<double>(&psi_t),
        "pattern cells: fraction of max |psi| (default 0.2)")(
        "psi-min-cells", po::value<int>(&min_cells), "pattern cells: minimum size (default 3)")(
        "psi-significance", po::value<double>(&psi_k),
        "pattern cells: standard errors of the extremum (default 3)")(
        "no-figures", "write data and scripts only, no PNGs")(
        "units", po::value<std::string>(&units),
        "figures: interval (cm per snapshot interval, default) | cm/s")(
        "particles-colour", po::value<std::string>(&colour), "radius (default) | speed")(
        "particles-run", po::value<std::string>(&prun), "run id for the particle picture")(
        "sweep", po::value<std::string>(&sweep),
        "expected sweep name (default: sweep.yaml's name, else the most common)")(
        "kind", po::value<std::string>(&kind),
        "damping | accuracy | sensitivity | stability | sensitivity-global | phase-map | "
        "convergence")(
        "blocks", po::value<int>(&blocks),
        "use the first K averaging blocks of every run (default 0: the whole window)")(
        "seeds", po::value<int>(&seeds),
        "use replicas 0 .. N-1 at every gamma_n (default 0: every seed)")(
        "convergence-blocks", po::value<std::string>(&conv_blocks),
        "convergence: comma-separated block counts (default: a quarter, a half, all)")(
        "convergence-seeds", po::value<std::string>(&conv_seeds),
        "convergence: comma-separated seed counts (default: a quarter, a half, all)")(
        "responses", po::value<std::string>(&responses),
        "sensitivity-global: comma-separated responses (default S,D,uy_wall,surface,regime)")(
        "gsa-method", po::value<std::string>(&method),
        "sensitivity-global: morris | saltelli | rank (default: from the design's blocks)")(
        "confidence", po::value<double>(&confidence),
        "sensitivity-global: level of the intervals (default 0.95)")(
        "levels", po::value<int>(&levels),
        "sensitivity-global: Morris levels (default: the sweep's sample.levels)")(
        "class-bins", po::value<int>(&bins),
        "sensitivity-global: quantile bins per factor for class fractions (default 4)")(
        "rank-by", po::value<std::string>(&rank_by),
        "sensitivity-global: response ranking the factors of the class map (default uy_wall)")(
        "quiet,q", "no progress output");
    po::positional_options_description pos;
    pos.add("dir", 1);
    const po::variables_map vm = text::parse_options(argc, argv, opts, pos, "analyze");
    if (vm.count("help")) {
        std::cout << opts << kAnalyzeMore;
        return 0;
    }

    AnalysisOptions o;
    const fs::path sweep_file = fs::path(dir) / layout::kSweepCopy;
    if (fs::exists(sweep_file)) {
        std::ifstream in(sweep_file);
        std::ostringstream text;
        text << in.rdbuf();
        apply_analysis_block(o, text.str(), sweep_file.string());
    }
    auto flag = [&](const char* name, const char* key, auto& target, const auto& value) {
        if (!vm.count(name)) return;
        target = value;
        o.source[key] = "flag";
    };
    flag("cell", "cell", o.cell, cell);
    flag("bulk-x", "columns.bulk_x", o.bulk_x, bulk_x);
    flag("surface-x", "columns.surface_x", o.surface_x, surface_x);
    flag("column-width", "columns.width", o.column_width, col_w);
    flag("bottom", "bottom", o.bottom, bottom);
    flag("surface-band", "surface.band", o.surface_band, band);
    flag("surface-fraction", "surface.fraction", o.surface_fraction, frac);
    flag("significance", "significance", o.significance, sig);
    flag("bootstrap", "bootstrap.count", o.bootstrap, boot);
    flag("bootstrap-seed", "bootstrap.seed", o.bootstrap_seed, boot_seed);
    if (vm.count("kernel")) {
        o.kernel.type = parse_kernel_type(kernel);
        o.source["kernel.type"] = "flag";
    }
    flag("kernel-width", "kernel.width", o.kernel.width, kw);
    flag("kernel-cutoff", "kernel.cutoff", o.kernel.cutoff, kc);
    flag("psi-threshold", "pattern.threshold", o.psi_threshold, psi_t);
    flag("psi-min-cells", "pattern.min_cells", o.psi_min_cells, min_cells);
    flag("psi-significance", "pattern.significance", o.psi_significance, psi_k);
    if (vm.count("no-figures")) {
        o.figures = false;
        o.source["figures"] = "flag";
    }
    flag("units", "units", o.units, units);
    flag("particles-colour", "particles.colour", o.particles_colour, colour);
    flag("particles-run", "particles.run", o.particles_run, prun);
    if (vm.count("kind")) {
        if (!known_kind(kind))
            throw InputError("--kind: expected damping, accuracy, sensitivity, stability, "
                             "sensitivity-global, phase-map or convergence, got '" +
                             kind + "'");
        o.kind = kind;
        o.source["kind"] = "flag";
    }
    if (vm.count("responses")) {
        o.responses = split_names(responses);
        if (o.responses.empty()) throw InputError("--responses: expected a list of names");
        for (const std::string& r : o.responses)
            gsa::parse_response(r);
        o.source["responses"] = "flag";
    }
    if (vm.count("gsa-method")) {
        if (method != "morris" && method != "saltelli" && method != "rank")
            throw InputError("--gsa-method: expected morris, saltelli or rank, got '" + method +
                             "'");
        o.gsa_method = method;
        o.source["gsa.method"] = "flag";
    }
    flag("confidence", "gsa.confidence", o.gsa_confidence, confidence);
    flag("levels", "gsa.levels", o.gsa_levels, levels);
    flag("class-bins", "classes.bins", o.class_bins, bins);
    flag("rank-by", "classes.rank_by", o.rank_by, rank_by);
    flag("blocks", "blocks", o.blocks, blocks);
    flag("seeds", "seeds", o.seeds, seeds);
    const auto counts = [](const std::string& flag_name, const std::string& value) {
        const std::optional<std::vector<int>> v = parse_counts(split_names(value));
        if (!v || v->empty())
            throw InputError("--" + flag_name +
                             ": expected comma-separated whole numbers 1 .. 1e6, got '" + value +
                             "'");
        return *v;
    };
    if (vm.count("convergence-blocks")) {
        o.convergence_blocks = counts("convergence-blocks", conv_blocks);
        o.source["convergence.blocks"] = "flag";
    }
    if (vm.count("convergence-seeds")) {
        o.convergence_seeds = counts("convergence-seeds", conv_seeds);
        o.source["convergence.seeds"] = "flag";
    }
    if (vm.count("sweep")) o.sweep = sweep;
    if (vm.count("out")) o.out = out;

    const bool quiet = vm.count("quiet") > 0;
    std::ostream* log = quiet ? nullptr : &std::cout;
    if (is_collision_study(dir)) {
        CollisionStudy c = analyse_collisions(dir);
        write_collision_study(c, o.out, o.figures, log);
        if (!quiet) {
            for (const StepSummary& s : c.steps)
                std::printf("%-7s dt %-8.3g max |eps error| %.2e  max |t_c error| %.2e  %s\n",
                            s.integrator.c_str(), s.dt, s.max_eps_error, s.max_contact_time_error,
                            s.worst.c_str());
            std::printf("report: %s\n", (fs::path(c.out_dir) / "report.md").string().c_str());
        }
        return c.figures_note.find(": ") != std::string::npos &&
                       c.figures_note.rfind("figures skipped", 0) != 0
                   ? 1
                   : 0;
    }
    if (o.kind == "sensitivity-global") {
        gsa::GlobalStudy st = gsa::analyse_global(dir, o, log);
        gsa::write_global(st, log);
        if (!quiet)
            std::printf("report: %s\n", (fs::path(st.out_dir) / "report.md").string().c_str());
        if (!st.figures_note.empty() && st.figures_note.rfind("figures skipped", 0) != 0) {
            std::fprintf(stderr, "study analyze: figures failed: %s\n", st.figures_note.c_str());
            return 1;
        }
        return 0;
    }
    if (o.kind == "accuracy") {
        BedStudy b = analyse_bed_accuracy(dir, o.collisions, o, log);
        write_bed_study(b, o.figures, log);
        if (!quiet)
            std::printf("default: %s\nreport: %s\n", b.choice.c_str(),
                        (fs::path(b.out_dir) / "report.md").string().c_str());
        return b.figures_note.find(": ") != std::string::npos &&
                       b.figures_note.rfind("figures skipped", 0) != 0
                   ? 1
                   : 0;
    }
    if (o.kind == "sensitivity") {
        SensitivityStudy st = analyse_sensitivity(dir, o, log);
        write_sensitivity(st);
        if (!quiet)
            std::printf("report: %s\n", (fs::path(st.out_dir) / "report.md").string().c_str());
        return 0;
    }
    if (o.kind == "phase-map") {
        PhaseMap m = analyse_phase_map(dir, o, log);
        write_phase_map(m, o.figures, log);
        if (!quiet)
            std::printf("report: %s\n", (fs::path(m.out_dir) / "report.md").string().c_str());
        if (!m.figures_note.empty() && m.figures_note.rfind("figures skipped", 0) != 0) {
            std::fprintf(stderr, "study analyze: figures failed: %s\n", m.figures_note.c_str());
            return 1;
        }
        return 0;
    }
    if (o.kind == "convergence") {
        ConvergenceStudy c = analyse_convergence(dir, o, log);
        write_convergence(c);
        if (!quiet) {
            for (const ConvergenceVerdict& v : c.verdicts)
                std::printf("%-20s %-10s %s\n", v.key.c_str(),
                            v.definition ? "step fit" : "diagnostic", v.verdict.c_str());
            std::printf("report: %s\n", (fs::path(c.out_dir) / "report.md").string().c_str());
        }
        return 0;
    }
    if (o.kind == "stability") {
        StabilityStudy st = analyse_stability(dir, o, log);
        write_stability(st);
        if (!quiet)
            std::printf("report: %s\n", (fs::path(st.out_dir) / "report.md").string().c_str());
        if (st.violations > 0) {
            std::fprintf(stderr,
                         "study analyze: %d stability violation(s): a stable run failed the "
                         "ledger check, an output holds a non-finite value or a runaway energy, "
                         "or dt: auto failed (see %s)\n",
                         st.violations, (fs::path(st.out_dir) / "report.md").string().c_str());
            return 1;
        }
        return 0;
    }
    const AnalysisResults r = run_analysis(dir, o, log);
    if (!quiet) {
        for (const Transition& t : r.transitions) {
            std::printf("%-16s %-32s ", t.key.c_str(), t.name.c_str());
            if (t.status == "located")
                std::printf("%.4g  (16-84 %%: %.4g .. %.4g; total %.4g .. %.4g)\n", t.estimate,
                            t.q16, t.q84, t.total_lo, t.total_hi);
            else if (t.status == "absent")
                std::printf("absent in [%.4g, %.4g]%s%s\n", t.range_min, t.range_max,
                            t.bound.empty() ? "" : ": ", t.bound.c_str());
            else
                std::printf("%s%s%s%s\n", t.status.c_str(), t.bound.empty() ? "" : " (",
                            t.bound.c_str(), t.bound.empty() ? "" : ")");
        }
        for (const GammaGroup& g : r.groups)
            std::printf("wall flow at gamma_n %-8.4g W = %.3g ± %.2g cm/interval (%zu seed%s): "
                        "%s\n",
                        g.gamma_n, g.W, g.W_se, g.runs.size(), g.runs.size() == 1 ? "" : "s",
                        g.wall_flow.c_str());
        std::printf("report: %s\n", (fs::path(r.out_dir) / "report.md").string().c_str());
    }
    // Warnings go to the terminal as well as to report.md and transitions.json, quiet or not.
    for (const std::string& w : r.warnings)
        std::fprintf(stderr, "study analyze: warning: %s\n", w.c_str());
    for (const Transition& t : r.transitions)
        for (const std::string& w : t.warnings)
            std::fprintf(stderr, "study analyze: warning: %s: %s\n", t.key.c_str(), w.c_str());
    if (r.figure_errors > 0) {
        std::fprintf(stderr, "study analyze: %d figure(s) failed: %s\n", r.figure_errors,
                     r.figures_note.c_str());
        return 1;
    }
    return 0;
}

int eta_command(int argc, char** argv) {
    std::vector<double> gammas;
    double r1 = 1.0, r2 = -1, v = 2.0 * std::numbers::pi * 10.0 * 4.0;
    EtaSetup st;
    std::string integ, scene_file;
    po::options_description opts("study eta [options]");
    opts.add_options()("help,h", "show this help")(
        "scene", po::value<std::string>(&scene_file),
        "take the radii (grains.radii min, mean, max), material, density, drive speed 2 pi f A, "
        "integrator and dt from this scene file; flags override")(
        "gamma-n", po::value<std::vector<double>>(&gammas)->multitoken(),
        "normal damping values, g/(cm s) (default 10000 2000 1000 200 50, or the scene's)")(
        "r1", po::value<double>(&r1)->default_value(1.0, "1"), "radius of sphere 1, cm")(
        "r2", po::value<double>(&r2), "radius of sphere 2 (or the wall particle), cm; default r1")(
        "v", po::value<double>(&v)->default_value(v, "251.327 (2 pi f A of the paper)"),
        "approach speed, cm/s")("wall", "sphere 2 is an immovable wall particle")(
        "y-eff", po::value<double>(&st.y_eff)->default_value(1e8, "1e8"), "Y/(1-nu^2), dyn/cm^2")(
        "density", po::value<double>(&st.density)->default_value(2.0, "2"),
        "g/cm^3")("integrator", po::value<std::string>(&integ)->default_value("gear6"),
                  "engine integrator: gear6 | verlet")(
        "dt", po::value<double>(&st.dt),
        "engine time step, s (default: the integrator's production step, gear6 1e-05, verlet "
        "3e-05; with --scene the scene's)")("no-clamp", "keep the attractive normal force")(
        "no-engine", "skip the engine collision")("csv", "print CSV (the columns of eta.csv)");
    po::positional_options_description pos;
    const po::variables_map vm = text::parse_options(argc, argv, opts, pos, "eta");
    if (vm.count("help")) {
        std::cout << opts
                  << "\nRelative energy loss eta = 1 - eps^2 of a head-on collision of spheres "
                     "(m = rho 4/3 pi R^3):\nthe paper's formula (docs/model.md §2.3), the Pade "
                     "(§2.2), the exact ODE (GSL odeiv2, §2.5)\nand the engine's own collision "
                     "(as `study collide`).\nv* is the dimensionless damping of the collision, "
                     "v* = beta^(1/2) v^(1/10) with\nbeta = (3/2) B (rho_H/m_eff)^(2/5), B = "
                     "gamma_n/y_eff, rho_H = (2/3) y_eff sqrt(R_eff)\n(docs/model.md §2.2): eps "
                     "depends on v* alone, eps = 1 - 1.1534 v*^2 + ... for small v*.\n";
        return 0;
    }
    std::vector<double> radii;
    if (vm.count("scene")) {
        std::string path = scene_file;
        if (!fs::exists(path) && fs::exists(fs::path("studies") / path))
            path = (fs::path("studies") / path).string();
        const engine::Scene s = engine::load_scene(path);
        const EtaSetup from = eta_setup(s);
        if (!vm["y-eff"].defaulted())
            st.y_eff = vm["y-eff"].as<double>();
        else
            st.y_eff = from.y_eff;
        if (!vm["density"].defaulted())
            st.density = vm["density"].as<double>();
        else
            st.density = from.density;
        if (vm["v"].defaulted()) v = from.v;
        if (vm["integrator"].defaulted())
            integ = from.integrator == engine::IntegratorKind::gear6 ? "gear6" : "verlet";
        if (!vm.count("dt")) st.dt = from.dt;
        if (vm.count("no-clamp") == 0) st.clamp = from.clamp;
        if (gammas.empty()) gammas = {s.material.gamma_n};
        if (vm["r1"].defaulted())
            radii = {s.grains.radii.min, 0.5 * (s.grains.radii.min + s.grains.radii.max),
                     s.grains.radii.max};
    }
    if (gammas.empty()) gammas = {1e4, 2e3, 1e3, 2e2, 50};
    if (!vm.count("r2")) r2 = r1;
    if (!vm.count("dt") && !vm.count("scene")) st.dt = integ == "gear6" ? 1e-5 : 3e-5;
    for (const auto& [name, x] : {std::pair{"r1", r1},
                                  {"r2", r2},
                                  {"v", v},
                                  {"dt", st.dt},
                                  {"y-eff", st.y_eff},
                                  {"density", st.density}})
        if (!(x > 0) || !std::isfinite(x))
            throw InputError(std::string("--") + name + " must be > 0");
    for (double g : gammas)
        if (!(g >= 0) || !std::isfinite(g)) throw InputError("--gamma-n values must be >= 0");
    if (integ != "gear6" && integ != "verlet")
        throw InputError("--integrator: expected gear6 or verlet, got '" + integ + "'");
    st.integrator =
        integ == "gear6" ? engine::IntegratorKind::gear6 : engine::IntegratorKind::verlet;
    st.v = v;
    if (vm.count("no-clamp")) st.clamp = false;
    st.engine = vm.count("no-engine") == 0;
    const bool wall = vm.count("wall") > 0;
    std::vector<EtaRow> rows;
    if (!radii.empty()) {
        // From a scene: every radius, pair and wall rows (as the analysis's eta.csv).
        rows = eta_table(st, gammas, radii);
    } else {
        for (double g : gammas)
            rows.push_back(eta_row(st, g, r1, r2, wall));
    }
    if (vm.count("csv")) {
        std::printf("%s\n", eta_csv_header().c_str());
        for (const EtaRow& e : rows)
            std::printf("%s\n", eta_csv_row(e).c_str());
        return 0;
    }
    if (radii.empty())
        std::printf("head-on %s, R1 = %g cm, R2 = %g cm, v = %g cm/s, Y/(1-nu^2) = %g, rho = %g, "
                    "%s; engine %s dt = %g s\n",
                    wall ? "sphere vs wall particle" : "pair of spheres", r1, r2, v, st.y_eff,
                    st.density, st.clamp ? "clamped" : "unclamped", integ.c_str(), st.dt);
    else
        std::printf("%s: head-on pairs and sphere vs wall particle, R = %g, %g, %g cm, v = %g cm/s "
                    "(2 pi f A), Y/(1-nu^2) = %g, rho = %g, %s; engine %s dt = %g s\n",
                    scene_file.c_str(), radii[0], radii[1], radii[2], v, st.y_eff, st.density,
                    st.clamp ? "clamped" : "unclamped", integ.c_str(), st.dt);
    std::printf("(v*: dimensionless damping of the collision, eps depends on it alone; "
                "see --help)\n");
    std::printf("%10s %5s %6s %8s %10s %10s %10s %10s %10s %10s\n", "gamma_n", "kind", "R", "v*",
                "eta_paper", "eta_pade", "eta_exact", "eta_engine", "eps_exact", "eps_engine");
    for (const EtaRow& e : rows)
        std::printf("%10.5g %5s %6.3g %8.4f %10.5f %10.5f %10.5f %10.5f %10.6f %10.6f\n", e.gamma_n,
                    e.kind.c_str(), e.r1, e.vstar, e.eta_paper, e.eta_pade, e.eta_exact,
                    e.eta_engine, e.eps_exact, e.eps_engine);
    return 0;
}

} // namespace gs::analysis
