// Study analysis pipeline (see pipeline.hpp): discovery, then four stages (per run, seed groups,
// transitions, eta); the tables are written by tables.cpp, the figures and report.md after them.
#include "analysis/report/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <utility>

#include "analysis/fields/kernel.hpp"
#include "analysis/fields/surface.hpp"
#include "analysis/plot/figures.hpp"
#include "analysis/report/files.hpp"
#include "analysis/report/regimes.hpp"
#include "analysis/report/report.hpp"
#include "analysis/report/tables.hpp"
#include "analysis/transitions/crossing.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/layout.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
    return format_g(v, 8);
}

/// The field a run is analysed with, per the options.
Field analysed_field(const RunRecord& run, const AnalysisOptions& o, std::string& note) {
    Field stored = load_binned_field(run);
    if (o.kernel.type == KernelType::none) {
        if (o.cell > 0 && std::abs(o.cell - stored.grid.cell) > 1e-9 * stored.grid.cell) {
            const double ratio = o.cell / stored.grid.cell;
            const int k = static_cast<int>(std::lround(ratio));
            if (k < 1 || std::abs(ratio - k) > 1e-6)
                throw InputError("analysis option cell: " + num(o.cell) +
                                 " cm is not a whole multiple of the stored cell " +
                                 num(stored.grid.cell) + " cm (" + run.path +
                                 "); re-binning merges whole cells");
            return rebin(stored, k);
        }
        return stored;
    }
    const std::optional<Frames> fr = load_frames(run);
    if (!fr) {
        note = "kernel requested, but the run has no particle frames in its averaging window "
               "(scene output.snapshot_every = 0): binned field used";
        return stored;
    }
    const double w = run.scene.container.width;
    const double want = o.cell > 0 ? o.cell : stored.grid.cell;
    Grid g;
    g.nx = std::max(1, static_cast<int>(std::lround(w / want)));
    g.cell = w / g.nx;
    g.ny = std::max(1, static_cast<int>(std::floor(stored.grid.height() / g.cell + 1e-9)));
    return coarse_grain(*fr, g, o.kernel);
}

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

/// The decision by significance of a column transition (crossing.hpp).
DecisionSpec decide(const AnalysisOptions& o, Expect e, const std::string& symbol) {
    DecisionSpec d;
    d.significance = true;
    d.alpha = one_sided_level(o.significance);
    d.expect = e;
    d.symbol = symbol;
    return d;
}

bool overlaps(const Transition& a, const Transition& b) {
    return a.total_lo <= b.total_hi && b.total_lo <= a.total_hi;
}

CrossCheck cross_check(const std::string& name, const Transition& col, const Transition& pat) {
    CrossCheck c;
    c.transition = name;
    const bool lc = col.status == "located", lp = pat.status == "located";
    if (lc && lp) {
        c.agree = overlaps(col, pat);
        c.note = "columns " + num(col.estimate) + " [" + num(col.total_lo) + ", " +
                 num(col.total_hi) + "], pattern " + num(pat.estimate) + " [" + num(pat.total_lo) +
                 ", " + num(pat.total_hi) + "]: intervals " +
                 (c.agree ? "overlap" : "do not overlap");
    } else if (!lc && !lp) {
        c.agree = col.status == pat.status;
        c.note = "columns " + col.status + ", pattern " + pat.status;
    } else {
        c.agree = false;
        c.note = "columns " + (lc ? "located at " + num(col.estimate) : col.status) + ", pattern " +
                 (lp ? "located at " + num(pat.estimate) : pat.status);
    }
    return c;
}

/// +1/2 present, -1/2 absent, NaN undetermined (left out of the seed mean).
double presence_value(const std::string& p) {
    return p == "present" ? 0.5 : (p == "absent" ? -0.5 : std::numeric_limits<double>::quiet_NaN());
}
double topo_surface(const RunAnalysis& a) {
    return presence_value(a.topo.surface);
}
double topo_bulk(const RunAnalysis& a) {
    return presence_value(a.topo.bulk);
}
double topo_dominance(const RunAnalysis& a) {
    return a.topo.dominance;
}

/// Stage 1: each run's field, surface, columns, indicators and stream pattern; the method.
void analyse_runs(AnalysisResults& r) {
    const AnalysisOptions& o = r.options;
    const Discovery& d = r.discovery;
    const SurfaceSpec ss{o.surface_fraction, o.bottom};
    const IndicatorSpec is{o.bottom, o.surface_band, o.significance};
    const PatternSpec ps{o.bottom, o.psi_significance, o.psi_threshold, o.psi_min_cells, true};
    int kernel_runs = 0;
    for (const RunRecord& run : d.used) {
        RunAnalysis a;
        a.run = run;
        a.field = analysed_field(run, o, a.method_note);
        if (a.field.method.rfind("kernel", 0) == 0) ++kernel_runs;
        a.surface = surface_heights(a.field, ss);
        a.h = median_surface(a.surface);
        a.surface_col =
            folded_column(a.field, a.surface, o.surface_x, o.column_width, Component::ux);
        a.bulk_col = folded_column(a.field, a.surface, o.bulk_x, o.column_width, Component::uy);
        a.ind = column_indicators(a.surface_col, a.bulk_col, a.field.grid.cell, is);
        a.pattern = stream_pattern(a.field, a.h, ps);
        a.agree = a.ind.regime == a.pattern.regime;
        a.topo_in = topology_input(a.field, a.surface, o.bottom);
        a.topo = classify_topology(a.topo_in, TopologySpec{});
        a.topo_disagreement = regime_disagreement(a.ind, a.topo, o);
        const BandMean w =
            band_mean(a.bulk_col.folded, a.field.grid.cell, o.bottom, a.ind.h_bulk_col);
        a.W = w.mean;
        a.W_se = w.se;
        r.runs.push_back(std::move(a));
    }
    // Per-run presences: the three one-sided tests of every run (S, R, D_ho) with the
    // Benjamini-Hochberg control over the study (analysis/transitions/indicators.hpp).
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
                             num(alpha) + " over the " + std::to_string(3 * r.runs.size()) +
                             " tests of the study (largest rejected p-value " + num(thr) + ")";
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
            few += (few.empty() ? "" : ", ") + num(g.gamma_n) + " (" +
                   std::to_string(g.runs.size()) + ")";
    if (!few.empty())
        r.warnings.push_back("fewer than three seeds at gamma_n " + few +
                             ": standard errors (and bootstrap intervals) from so few seeds are "
                             "unreliable; add seeds (sweep `replicas`)");
}

/// Stage 3: the four transitions (columns and pattern, gamma_1 and gamma_2) with bootstrap
/// intervals, and the cross-checks of the two methods.
void locate_transitions(AnalysisResults& r, const engine::Scene& scene) {
    const AnalysisOptions& o = r.options;
    const BootstrapSpec bs{o.bootstrap, o.bootstrap_seed};
    const std::string band = num(o.surface_band);
    {
        Transition t =
            find_transition(series(r, [](const RunAnalysis& a) { return a.ind.S; }),
                            PresentWhen::positive, bs, decide(o, Expect::present_below, "gamma_1"));
        t.key = "gamma_1_columns";
        t.name = "surface rolls appear (gamma_1)";
        t.indicator = "S";
        t.method = "columns: S = mean u_x over the top " + band + " cm at x = " + num(o.surface_x) +
                   " (and mirrored x = " + num(scene.container.width - o.surface_x) +
                   "); sign change of the seed mean (present: S > 0), linear in ln gamma_n";
        t.paper = 2000;
        r.transitions.push_back(std::move(t));
    }
    {
        Transition t =
            find_transition(series(r, [](const RunAnalysis& a) { return a.ind.D_ho; }),
                            PresentWhen::negative, bs, decide(o, Expect::present_above, "gamma_2"));
        t.key = "gamma_2_columns";
        t.name = "bulk rolls disappear (gamma_2)";
        t.indicator = "D_ho";
        t.method = "columns: D_ho = (1/H) int u_y dy over the downward region of (" +
                   num(o.bottom) + ", h - " + band + ") at x = " + num(o.bulk_x) +
                   " (and mirrored x = " + num(scene.container.width - o.bulk_x) +
                   "), the region chosen on the mirror column (cross-fitted); sign change of "
                   "the seed mean (present: D_ho < 0), linear in ln gamma_n";
        t.paper = 200;
        r.transitions.push_back(std::move(t));
    }
    {
        Transition t = find_transition(
            series(r, [](const RunAnalysis& a) { return a.pattern.cw ? 0.5 : -0.5; }),
            PresentWhen::positive, bs);
        t.key = "gamma_1_pattern";
        t.name = "surface rolls appear (gamma_1)";
        t.indicator = "P_cw";
        t.method = "pattern: fraction of seeds whose folded stream function psi = int j_x dy "
                   "has a significant clockwise cell, minus 1/2; crossing linear in ln gamma_n";
        t.paper = 2000;
        r.transitions.push_back(std::move(t));
    }
    {
        Transition t = find_transition(
            series(r, [](const RunAnalysis& a) { return a.pattern.ccw ? 0.5 : -0.5; }),
            PresentWhen::positive, bs);
        t.key = "gamma_2_pattern";
        t.name = "bulk rolls disappear (gamma_2)";
        t.indicator = "P_ccw";
        t.method = "pattern: fraction of seeds whose folded stream function has a significant "
                   "counter-clockwise cell, minus 1/2; crossing linear in ln gamma_n";
        t.paper = 200;
        r.transitions.push_back(std::move(t));
    }
    r.cross_checks.push_back(cross_check("gamma_1", r.transitions[0], r.transitions[2]));
    r.cross_checks.push_back(cross_check("gamma_2", r.transitions[1], r.transitions[3]));
    {
        Transition t =
            find_transition(series(r, [](const RunAnalysis& a) { return a.W; }),
                            PresentWhen::positive, bs, decide(o, Expect::either, "gamma_w"));
        t.key = "wall_flow";
        t.name = "wall flow changes direction";
        t.indicator = "W";
        t.method = "columns: W = mean u_y over (" + num(o.bottom) + ", h) at x = " + num(o.bulk_x) +
                   " (and mirrored x = " + num(scene.container.width - o.bulk_x) +
                   "); sign change of the seed mean (present: W > 0, grains rise along the "
                   "wall), linear in ln gamma_n";
        t.paper = 0; // the paper does not report it
        r.transitions.push_back(std::move(t));
    }
    // The topology: the fraction of seeds whose run has a cell of each kind present (seeds where
    // the classifier cannot decide do not count), and the dominance order parameter.
    {
        // Binary seed values: decided per grid value by the exact sign test (6 agreeing seeds
        // reach p = 1/64 < alpha; 5 do not), so a few agreeing seeds do not decide alone.
        DecisionSpec ds = decide(o, Expect::present_below, "gamma_1");
        ds.sign_test = true;
        Transition t = find_transition(series(r, topo_surface), PresentWhen::positive, bs, ds);
        t.key = "gamma_1_topology";
        t.name = "surface rolls appear (gamma_1)";
        t.indicator = "T_s";
        t.method = "topology: fraction of seeds whose folded stream function has a significant "
                   "clockwise cell at the free surface (field-wide level), minus 1/2 (undecided "
                   "seeds left out); crossing linear in ln gamma_n";
        t.paper = 2000;
        r.transitions.push_back(std::move(t));
    }
    {
        DecisionSpec ds = decide(o, Expect::present_above, "gamma_2");
        ds.sign_test = true;
        Transition t = find_transition(series(r, topo_bulk), PresentWhen::positive, bs, ds);
        t.key = "gamma_2_topology";
        t.name = "bulk rolls disappear (gamma_2)";
        t.indicator = "T_b";
        t.method = "topology: fraction of seeds with a significant counter-clockwise cell "
                   "(wall-side flow down), minus 1/2 (undecided seeds left out); crossing linear "
                   "in ln gamma_n";
        t.paper = 200;
        r.transitions.push_back(std::move(t));
    }
    {
        Transition t = find_transition(series(r, topo_dominance), PresentWhen::positive, bs,
                                       decide(o, Expect::present_below, "Q"));
        t.key = "dominance_topology";
        t.name = "surface rolls outweigh bulk rolls";
        t.indicator = "Q";
        t.method = "topology: Q = (G_s - G_b) / (G_s + G_b), G_s the strongest clockwise extremum "
                   "reaching the surface, G_b the strongest counter-clockwise one, |psi| in g per "
                   "interval; sign change of the seed mean (present: Q > 0), linear in ln "
                   "gamma_n";
        t.paper = 0;
        r.transitions.push_back(std::move(t));
    }
    r.cross_checks.push_back(
        cross_check("gamma_1 (columns vs topology)", r.transitions[0], r.transitions[5]));
    r.cross_checks.push_back(
        cross_check("gamma_2 (columns vs topology)", r.transitions[1], r.transitions[6]));
    static constexpr double (*kIndicator[])(const RunAnalysis&) = {
        [](const RunAnalysis& a) { return a.ind.S; },
        [](const RunAnalysis& a) { return a.ind.D_ho; },
        [](const RunAnalysis& a) { return a.pattern.cw ? 0.5 : -0.5; },
        [](const RunAnalysis& a) { return a.pattern.ccw ? 0.5 : -0.5; },
        [](const RunAnalysis& a) { return a.W; },
        topo_surface,
        topo_bulk,
        topo_dominance};
    for (std::size_t i = 0; i < r.transitions.size(); ++i)
        add_transition_warnings(r.transitions[i], series(r, kIndicator[i]));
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

} // namespace

std::string wall_flow_direction(double w, double se, double k) {
    if (!std::isfinite(w) || !std::isfinite(se)) return "unclear";
    if (w > k * se) return "up";
    if (w < -k * se) return "down";
    return "unclear";
}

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
