// Study analysis pipeline (see pipeline.hpp): discovery, then four stages (per run, seed groups,
// transitions, eta); the tables are written by tables.cpp, the figures and report.md after them.
#include "analysis/report/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <utility>

#include "analysis/fields/kernel.hpp"
#include "analysis/fields/surface.hpp"
#include "analysis/flow/regimes.hpp"
#include "analysis/output/files.hpp"
#include "analysis/report/figures.hpp"
#include "analysis/report/report.hpp"
#include "analysis/report/tables.hpp"
#include "analysis/transitions/table.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/layout.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace fs = std::filesystem;

namespace {

std::vector<SeriesPoint> series(const AnalysisResults& r, double (*value)(const RunAnalysis&)) {
    std::vector<SeriesPoint> pts;
    for (const GammaGroup& g : r.groups) {
        SeriesPoint p;
        p.gamma_n = g.gamma_n;
        for (std::size_t i : g.runs) {
            p.values.push_back(value(r.runs[i]));
            p.runs.push_back(r.runs[i].run.id);
        }
        pts.push_back(std::move(p));
    }
    return pts;
}

/// Stage 1: each run's field, surface, columns, indicators and stream pattern; the method.
void analyse_runs(AnalysisResults& r) {
    const AnalysisOptions& o = r.options;
    const Discovery& d = r.discovery;
    int kernel_runs = 0;
    for (const RunRecord& run : d.used) {
        r.runs.push_back(analyse_run(run, o, FieldChoice::options));
        if (r.runs.back().field.method.rfind("kernel", 0) == 0) ++kernel_runs;
    }
    // Per-run presences: the three one-sided tests of every run (S, R, D_ho) with the
    // Benjamini-Hochberg control over the study (analysis/flow/indicators.hpp).
    {
        std::vector<ColumnIndicators*> inds;
        for (RunAnalysis& a : r.runs)
            inds.push_back(&a.ind);
        const double alpha = one_sided_level(o.significance);
        const double thr = control_presences(inds, alpha);
        for (RunAnalysis& a : r.runs)
            a.agree = a.ind.regime == a.pattern.regime;
        r.presence_control = "per-run presences: one-sided tests S > 0, R < 0, D_ho < 0 with " +
                             std::string("the runs' block standard errors, Benjamini-Hochberg "
                                         "false discovery rate ") +
                             format_g(alpha, 8) + " over the " + std::to_string(3 * r.runs.size()) +
                             " tests of the study (largest rejected p-value " + format_g(thr, 8) +
                             ")";
    }
    if (o.kernel.type == KernelType::none)
        r.method = r.runs.front().field.method;
    else if (kernel_runs == static_cast<int>(r.runs.size()))
        r.method = "kernel " + o.kernel.describe();
    else
        r.method = "kernel " + o.kernel.describe() + " for " + std::to_string(kernel_runs) +
                   " of " + std::to_string(r.runs.size()) +
                   " runs (the others have no particle frames: binning)";
}

/// Stage 2: the runs grouped by gamma_n (descending, as discovery sorted them), each group's
/// pooled field and seed-mean profiles.
void group_seeds(AnalysisResults& r) {
    const AnalysisOptions& o = r.options;
    const SurfaceSpec ss{o.surface_fraction, o.bottom};
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
        const double g = r.runs[i].run.gamma_n;
        if (r.groups.empty() ||
            std::abs(r.groups.back().gamma_n - g) > 1e-9 * std::max(g, r.groups.back().gamma_n)) {
            r.groups.emplace_back();
            r.groups.back().gamma_n = g;
        }
        r.groups.back().runs.push_back(i);
    }
    for (GammaGroup& g : r.groups) {
        std::vector<const Field*> fs_;
        std::vector<const Profile*> ps_, pb_;
        double hs = 0, hb = 0;
        for (std::size_t i : g.runs) {
            fs_.push_back(&r.runs[i].field);
            ps_.push_back(&r.runs[i].surface_col.folded);
            pb_.push_back(&r.runs[i].bulk_col.folded);
            hs += r.runs[i].surface_col.h;
            hb += r.runs[i].bulk_col.h;
        }
        bool same_grid = true;
        for (const Field* f : fs_)
            if (f->grid.nx != fs_.front()->grid.nx || f->grid.ny != fs_.front()->grid.ny)
                same_grid = false;
        g.pooled = same_grid ? pool(fs_) : *fs_.front();
        g.h = median_surface(surface_heights(g.pooled, ss));
        g.ux_surface = mean_profile(ps_);
        g.uy_bulk = mean_profile(pb_);
        g.h_surface_col = hs / static_cast<double>(g.runs.size());
        g.h_bulk_col = hb / static_cast<double>(g.runs.size());
        std::vector<double> ws;
        for (std::size_t i : g.runs)
            if (std::isfinite(r.runs[i].W)) ws.push_back(r.runs[i].W);
        const auto [m, se] = mean_and_se(ws);
        g.W = m;
        g.W_se = se;
        g.W_se_from = "seeds";
        if (ws.size() == 1 && g.runs.size() == 1) {
            g.W_se = r.runs[g.runs.front()].W_se;
            g.W_se_from = "blocks (one seed)";
        }
        // Seed scatter: the t quantile for n - 1 degrees of freedom at the level Phi(-k).
        const double k_t = ws.size() >= 2 && g.W_se_from == "seeds"
                               ? t_quantile(1.0 - one_sided_level(o.significance),
                                            static_cast<double>(ws.size()) - 1.0)
                               : o.significance;
        g.wall_flow = wall_flow_direction(g.W, g.W_se, k_t);
        // The seed-averaged topology (equal seed weights, as the profiles).
        std::vector<const TopologyInput*> ins;
        std::map<std::string, int> classes;
        for (std::size_t i : g.runs) {
            if (!same_grid) break;
            ins.push_back(&r.runs[i].topo_in);
        }
        for (std::size_t i : g.runs)
            ++classes[r.runs[i].topo.regime];
        if (ins.empty()) ins.push_back(&r.runs[g.runs.front()].topo_in);
        g.topo = classify_topology(pool_topology_inputs(ins, g.kappa), TopologySpec{});
        for (const auto& [name, count] : classes)
            g.topo_runs += (g.topo_runs.empty() ? "" : ", ") + std::to_string(count) + " " + name;
    }
    // Seeds per grid point: standard errors from fewer than three are themselves too uncertain to
    // support a "within / beyond k se" statement (the t quantile for 1 degree of freedom is 12.7
    // at 95 %, 4.3 for 2).
    std::string few;
    for (const GammaGroup& g : r.groups)
        if (g.runs.size() < 3)
            few += (few.empty() ? "" : ", ") + format_g(g.gamma_n, 8) + " (" +
                   std::to_string(g.runs.size()) + ")";
    if (!few.empty())
        r.warnings.push_back("fewer than three seeds at gamma_n " + few +
                             ": standard errors (and bootstrap intervals) from so few seeds are "
                             "unreliable; add seeds (sweep `replicas`)");
}

/// Stage 3: every transition of the table (analysis/transitions/table.hpp) with bootstrap
/// intervals and warnings, then the cross-checks the table names.
void locate_transitions(AnalysisResults& r, const engine::Scene& scene) {
    const AnalysisOptions& o = r.options;
    const BootstrapSpec bs{o.bootstrap, o.bootstrap_seed};
    for (const TransitionSpec& spec : transition_specs()) {
        if (spec.rule == DecisionRule::step_fit) {
            std::vector<CurvePoint> curve;
            for (const GammaGroup& g : r.groups) {
                std::vector<double> seeds; // the per-run values of a seed-mean series
                if (spec.pooled.source == SeriesSource::seed_mean)
                    for (std::size_t i : g.runs)
                        seeds.push_back(spec.value(r.runs[i]));
                curve.push_back(series_point(spec, g.gamma_n, g.topo, seeds));
            }
            r.transitions.push_back(
                locate_pooled_transition(spec, curve, o, scene.container.width));
            continue;
        }
        const std::vector<SeriesPoint> pts = series(r, spec.value);
        r.transitions.push_back(locate_transition(spec, pts, bs, o, scene.container.width));
        add_transition_warnings(r.transitions.back(), pts);
    }
    for (const TransitionSpec& spec : transition_specs())
        if (*spec.cross_check_with)
            r.cross_checks.push_back(cross_check(spec.cross_check_label,
                                                 *transition_of(r, spec.cross_check_with),
                                                 *transition_of(r, spec.key)));
}

/// Stage 4: eta on the grid of gamma_n and radii and at the located transitions.
void tabulate_eta(AnalysisResults& r, const engine::Scene& scene, std::ostream* log) {
    r.eta_setup = eta_setup(scene);
    const double rmin = scene.grains.radii.min, rmax = scene.grains.radii.max;
    r.radii = {rmin};
    if (rmax > rmin) {
        r.radii.push_back(0.5 * (rmin + rmax));
        r.radii.push_back(rmax);
    }
    std::vector<double> gammas;
    for (const GammaGroup& g : r.groups)
        gammas.push_back(g.gamma_n);
    if (log)
        *log << "eta table: " << gammas.size() << " gamma_n x " << r.radii.size()
             << " radii x pair/wall\n";
    r.eta = eta_table(r.eta_setup, gammas, r.radii);
    const double rmean = 0.5 * (rmin + rmax);
    for (const Transition& t : r.transitions) {
        if (t.status != "located") continue;
        for (const auto& [label, g] :
             {std::pair{"estimate", t.estimate}, std::pair{"interval_lo", t.total_lo},
              std::pair{"interval_hi", t.total_hi}}) {
            if (!(g > 0)) continue;
            for (bool wall : {false, true}) {
                EtaRow e = eta_row(r.eta_setup, g, rmean, rmean, wall);
                e.point = t.key + " " + label;
                r.eta.push_back(e);
            }
        }
    }
}

/// Keeps, at every gamma_n, the runs of replicas 0 .. n - 1 (options.seeds): the study as if it
/// had been run with n replicas. A run without an integer replica index is an input error (the
/// subset must be the same runs whatever order the files are found in).
void keep_seeds(AnalysisResults& r, int n) {
    Discovery& d = r.discovery;
    std::vector<RunRecord> kept;
    std::map<double, int> per_gamma;
    for (RunRecord& run : d.used) {
        const std::optional<text::Integer> k = text::parse_integer(run.replica);
        if (!k || k->negative)
            throw InputError("analysis option seeds: run " + run.path +
                             " has no replica index (provenance replica '" + run.replica +
                             "'); seed subsets are chosen by replica");
        ++per_gamma[run.gamma_n];
        if (k->magnitude < static_cast<std::uint64_t>(n)) kept.push_back(std::move(run));
    }
    std::map<double, int> kept_per_gamma;
    for (const RunRecord& run : kept)
        ++kept_per_gamma[run.gamma_n];
    std::string short_of;
    for (const auto& [g, count] : per_gamma)
        if (kept_per_gamma[g] < n)
            short_of += (short_of.empty() ? "" : ", ") + format_g(g, 8) + " (" +
                        std::to_string(kept_per_gamma[g]) + ")";
    if (!short_of.empty())
        r.warnings.push_back("seeds " + std::to_string(n) + ": fewer replicas at gamma_n " +
                             short_of);
    d.used = std::move(kept);
    if (d.used.empty())
        throw InputError(r.dir + ": analysis option seeds " + std::to_string(n) +
                         ": no run of replica 0 .. " + std::to_string(n - 1));
}

} // namespace

AnalysisResults analyse_study(const std::string& dir, AnalysisOptions o, std::ostream* log) {
    AnalysisResults r;
    r.dir = dir;
    r.out_dir = o.out.empty() ? (fs::path(dir) / layout::kAnalysisDir).string() : o.out;
    r.git_revision = engine::build::git_revision;
    r.created = utc_now();
    r.discovery = discover_runs(dir, o.sweep);
    const Discovery& d = r.discovery;
    if (d.used.empty()) {
        std::string why = dir + ": no complete run to analyse";
        if (!d.left_out.empty()) {
            why += " (left out:";
            for (std::size_t i = 0; i < d.left_out.size() && i < 5; ++i)
                why += " " + d.left_out[i].path + ": " + d.left_out[i].reason + ";";
            why += d.left_out.size() > 5 ? " ...)" : ")";
        }
        throw InputError(why);
    }
    if (o.seeds > 0) keep_seeds(r, o.seeds);
    const engine::Scene& scene = d.used.front().scene;
    resolve_options(o, scene);
    r.options = o;
    if (log)
        *log << "analysing " << d.used.size() << " runs of " << dir << " (" << d.left_out.size()
             << " left out)\n";

    analyse_runs(r);
    for (const RunAnalysis& a : r.runs)
        if (!a.method_note.empty()) {
            r.warnings.push_back("run " + a.run.id + ": " + a.method_note);
            break; // the same reason for every such run; the count is in the method line
        }
    group_seeds(r);
    locate_transitions(r, scene);
    tabulate_eta(r, scene, log);
    return r;
}

AnalysisResults run_analysis(const std::string& dir, const AnalysisOptions& options,
                             std::ostream* log) {
    AnalysisResults r = analyse_study(dir, options, log);
    write_tables(r);
    make_figures(r, log);
    write_report(r);
    if (log) {
        *log << "wrote " << r.files.size() << " files to " << r.out_dir << "\n";
        if (!r.figures_made)
            *log << "figures skipped: " << r.figures_note << "\n";
        else if (!r.figures_note.empty())
            *log << "figures: " << r.figures_note << "\n";
    }
    return r;
}

} // namespace gs::analysis
