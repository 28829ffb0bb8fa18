// Study analysis pipeline and its tables (see pipeline.hpp; file formats in README, "Analysis").
#include "analysis/report/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>

#include "analysis/fields/kernel.hpp"
#include "analysis/fields/surface.hpp"
#include "analysis/plot/figures.hpp"
#include "analysis/report/files.hpp"
#include "analysis/report/json.hpp"
#include "analysis/report/report.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/layout.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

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

void write_file(AnalysisResults& r, const std::string& name, const std::string& text) {
    const fs::path p = fs::path(r.out_dir) / name;
    std::ofstream out(p);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + p.string());
    if (std::find(r.files.begin(), r.files.end(), name) == r.files.end()) r.files.push_back(name);
}

Json transition_json(const Transition& t) {
    Json j;
    j.set("key", t.key);
    j.set("name", t.name);
    j.set("indicator", t.indicator);
    j.set("method", t.method);
    j.set("status", t.status);
    j.set("paper_value", t.paper);
    j.set("range", Json::numbers({t.range_min, t.range_max}));
    if (t.status == "absent")
        j.set("result", "absent in [" + num(t.range_min) + ", " + num(t.range_max) + "]");
    j.set("estimate", t.estimate);
    j.set("present", t.status == "located"
                         ? (t.present_below ? "below the estimate" : "above the estimate")
                         : "");
    j.set("bootstrap_median", t.median);
    j.set("interval_16_84", Json::numbers({t.q16, t.q84}));
    j.set("grid_half_spacing_ln", t.half_spacing_log);
    j.set("interval_total", Json::numbers({t.total_lo, t.total_hi}));
    j.set("bracket", Json::numbers({t.bracket_lo, t.bracket_hi}));
    j.set("sign_changes", t.sign_changes);
    Json b;
    b.set("count", t.bootstrap_count);
    b.set("seed", t.bootstrap_seed);
    b.set("located_fraction", t.located_fraction);
    j.set("bootstrap", std::move(b));
    j.set("note", t.note);
    j.set("runs_used", Json::strings(t.runs));
    return j;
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
    const engine::Scene& scene = d.used.front().scene;
    resolve_options(o, scene);
    r.options = o;
    if (log)
        *log << "analysing " << d.used.size() << " runs of " << dir << " (" << d.left_out.size()
             << " left out)\n";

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
        r.runs.push_back(std::move(a));
    }
    if (o.kernel.type == KernelType::none)
        r.method = r.runs.front().field.method;
    else if (kernel_runs == static_cast<int>(r.runs.size()))
        r.method = "kernel " + o.kernel.describe();
    else
        r.method = "kernel " + o.kernel.describe() + " for " + std::to_string(kernel_runs) +
                   " of " + std::to_string(r.runs.size()) +
                   " runs (the others have no particle frames: binning)";

    // Groups of equal gamma_n (descending, as discovery sorted them).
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
    }

    // Transitions.
    const BootstrapSpec bs{o.bootstrap, o.bootstrap_seed};
    const std::string band = num(o.surface_band);
    {
        Transition t = find_transition(series(r, [](const RunAnalysis& a) { return a.ind.S; }),
                                       PresentWhen::positive, bs);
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
        Transition t = find_transition(series(r, [](const RunAnalysis& a) { return a.ind.D; }),
                                       PresentWhen::negative, bs);
        t.key = "gamma_2_columns";
        t.name = "bulk rolls disappear (gamma_2)";
        t.indicator = "D";
        t.method = "columns: D = (1/H) int min(u_y, 0) dy + noise floor over (" + num(o.bottom) +
                   ", h - " + band + ") at x = " + num(o.bulk_x) +
                   " (and mirrored x = " + num(scene.container.width - o.bulk_x) +
                   "); sign change of the seed mean (present: D < 0), linear in ln gamma_n";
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

    // eta on the grid and at the located transitions.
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
    return r;
}

std::string csv_preamble(const AnalysisResults& r, const std::string& what) {
    std::ostringstream s;
    s << "# " << what << "\n";
    s << "# grainshake analysis (git " << r.git_revision << ", " << r.created << ") of " << r.dir
      << ": sweep '" << r.discovery.sweep << "', scene '" << r.discovery.scene_name << "', "
      << r.runs.size() << " runs used, " << r.discovery.left_out.size() << " left out\n";
    s << "# method: " << r.method << "\n";
    s << "# options: " << option_line(r.options) << "\n";
    return s.str();
}

void write_tables(AnalysisResults& r) {
    fs::create_directories(r.out_dir);
    const AnalysisOptions& o = r.options;

    // runs.csv
    {
        std::ostringstream s;
        s << csv_preamble(r, "runs.csv: one row per run used; indicators in cm per snapshot "
                             "interval, heights in cm, psi in g per interval");
        s << "run_id,gamma_n,seed,replica,path,method,surface_h,h_surface_col,h_bulk_col,S,S_se,"
             "R,R_se,R_lo,R_hi,D_raw,D,D_se,surface_rolls,bulk_rolls,regime_columns,psi_ccw_max,"
             "psi_cw_max,psi_threshold,n_ccw,n_cw,regime_pattern,agree,note\n";
        for (const RunAnalysis& a : r.runs) {
            int nccw = 0, ncw = 0;
            for (const Roll& x : a.pattern.rolls)
                (x.sign > 0 ? nccw : ncw)++;
            const ColumnIndicators& c = a.ind;
            s << a.run.id << "," << num(a.run.gamma_n) << "," << a.run.seed << "," << a.run.replica
              << "," << a.run.path << "," << a.field.method << "," << num(a.h) << ","
              << num(c.h_surface_col) << "," << num(c.h_bulk_col) << "," << num(c.S) << ","
              << num(c.S_se) << "," << num(c.R) << "," << num(c.R_se) << "," << num(c.R_lo) << ","
              << num(c.R_hi) << "," << num(c.D_raw) << "," << num(c.D) << "," << num(c.D_se) << ","
              << presence_name(c.surface) << "," << presence_name(c.bulk) << "," << c.regime << ","
              << num(a.pattern.ccw_max) << "," << num(a.pattern.cw_max) << ","
              << num(a.pattern.threshold) << "," << nccw << "," << ncw << "," << a.pattern.regime
              << "," << (a.agree ? "yes" : "no") << ","
              << "\"" << a.method_note << "\"\n";
        }
        write_file(r, "runs.csv", s.str());
    }
    // left_out.csv
    {
        std::ostringstream s;
        s << csv_preamble(r, "left_out.csv: files under runs/ that were not analysed, and why");
        s << "path,reason\n";
        for (const LeftOut& l : r.discovery.left_out) {
            std::string why = l.reason;
            std::replace(why.begin(), why.end(), '"', '\'');
            s << l.path << ",\"" << why << "\"\n";
        }
        write_file(r, "left_out.csv", s.str());
    }
    // surface.csv
    {
        std::ostringstream s;
        s << csv_preamble(r, "surface.csv: free surface per column: highest y where the area "
                             "fraction exceeds " +
                                 num(o.surface_fraction) +
                                 " x its bulk value (max 3-cell mean above y = " + num(o.bottom) +
                                 " cm)");
        s << "run_id,gamma_n,seed,ix,x,h\n";
        for (const RunAnalysis& a : r.runs)
            for (int ix = 0; ix < a.field.grid.nx; ++ix)
                s << a.run.id << "," << num(a.run.gamma_n) << "," << a.run.seed << "," << ix << ","
                  << num(a.field.grid.x(ix)) << "," << num(a.surface[static_cast<std::size_t>(ix)])
                  << "\n";
        write_file(r, "surface.csv", s.str());
    }
    // profiles.csv
    {
        std::ostringstream s;
        s << csv_preamble(
            r, "profiles.csv: one row per (gamma_n, seed, height): u_x of the column x = " +
                   num(o.surface_x) + " folded with its mirror (sign flipped) and u_y of x = " +
                   num(o.bulk_x) + " folded with its mirror; column width " + num(o.column_width) +
                   " cm; cm per snapshot interval");
        s << "gamma_n,seed,replica,run_id,iy,y,depth,ux_surface_col,ux_surface_col_se,ux_left,"
             "ux_left_se,ux_right_mirrored,ux_right_se,uy_bulk_col,uy_bulk_col_se,uy_left,"
             "uy_left_se,uy_right,uy_right_se,phi_surface_col,phi_bulk_col,samples_surface_col,"
             "samples_bulk_col\n";
        for (const RunAnalysis& a : r.runs) {
            const FoldedColumn& sc = a.surface_col;
            const FoldedColumn& bc = a.bulk_col;
            for (std::size_t k = 0; k < sc.folded.y.size(); ++k) {
                s << num(a.run.gamma_n) << "," << a.run.seed << "," << a.run.replica << ","
                  << a.run.id << "," << k << "," << num(sc.folded.y[k]) << ","
                  << num(sc.h - sc.folded.y[k]) << "," << num(sc.folded.u[k]) << ","
                  << num(sc.folded.se[k]) << "," << num(sc.left.u[k]) << "," << num(sc.left.se[k])
                  << "," << num(sc.right.u[k]) << "," << num(sc.right.se[k]) << ","
                  << num(bc.folded.u[k]) << "," << num(bc.folded.se[k]) << "," << num(bc.left.u[k])
                  << "," << num(bc.left.se[k]) << "," << num(bc.right.u[k]) << ","
                  << num(bc.right.se[k]) << "," << num(sc.folded.phi[k]) << ","
                  << num(bc.folded.phi[k]) << "," << num(sc.folded.samples[k]) << ","
                  << num(bc.folded.samples[k]) << "\n";
            }
        }
        write_file(r, "profiles.csv", s.str());
    }
    // profiles_mean.csv
    {
        std::ostringstream s;
        s << csv_preamble(r, "profiles_mean.csv: seed averages per (gamma_n, height) of the "
                             "folded columns (equal weight per seed); se_seeds = sd / sqrt(n), "
                             "se_within = sqrt(sum se^2) / n");
        s << "gamma_n,n_seeds,iy,y,ux_surface_col,ux_se_seeds,ux_se_within,uy_bulk_col,"
             "uy_se_seeds,uy_se_within,h_surface_col,h_bulk_col\n";
        for (const GammaGroup& g : r.groups)
            for (std::size_t k = 0; k < g.ux_surface.y.size(); ++k)
                s << num(g.gamma_n) << "," << g.runs.size() << "," << k << ","
                  << num(g.ux_surface.y[k]) << "," << num(g.ux_surface.mean[k]) << ","
                  << num(g.ux_surface.se_seeds[k]) << "," << num(g.ux_surface.se_within[k]) << ","
                  << num(g.uy_bulk.mean[k]) << "," << num(g.uy_bulk.se_seeds[k]) << ","
                  << num(g.uy_bulk.se_within[k]) << "," << num(g.h_surface_col) << ","
                  << num(g.h_bulk_col) << "\n";
        write_file(r, "profiles_mean.csv", s.str());
    }
    // fields_mean.csv
    {
        std::ostringstream s;
        s << csv_preamble(r, "fields_mean.csv: seed-pooled field per gamma_n and cell "
                             "(container frame; u in cm per snapshot interval, j in g/cm per "
                             "interval, psi = int j_x dy in g per interval; psi_fold on the "
                             "left half only)");
        s << "gamma_n,n_seeds,ix,iy,x,y,ux,uy,ux_se,uy_se,samples,phi,jx,jy,psi,psi_fold\n";
        for (const GammaGroup& g : r.groups) {
            const Field& f = g.pooled;
            const std::vector<double> psi = stream_function(f);
            const Pattern pat = stream_pattern(
                f, g.h,
                PatternSpec{o.bottom, o.psi_significance, o.psi_threshold, o.psi_min_cells, true});
            for (int iy = 0; iy < f.grid.ny; ++iy)
                for (int ix = 0; ix < f.grid.nx; ++ix) {
                    const std::size_t c = f.grid.at(ix, iy);
                    s << num(g.gamma_n) << "," << g.runs.size() << "," << ix << "," << iy << ","
                      << num(f.grid.x(ix)) << "," << num(f.grid.y(iy)) << "," << num(f.ux[c]) << ","
                      << num(f.uy[c]) << "," << num(f.ux_se[c]) << "," << num(f.uy_se[c]) << ","
                      << num(f.samples[c]) << "," << num(f.phi[c]) << "," << num(f.jx[c]) << ","
                      << num(f.jy[c]) << "," << num(psi[c]) << ","
                      << (ix < pat.half.nx ? num(pat.psi_fold[pat.half.at(ix, iy)]) : "") << "\n";
                }
        }
        write_file(r, "fields_mean.csv", s.str());
    }
    // rolls.csv
    {
        std::ostringstream s;
        s << csv_preamble(r, "rolls.csv: significant circulation cells of each run's folded "
                             "stream function (left half); sign +1 counter-clockwise (bulk "
                             "roll), -1 clockwise (surface-type roll)");
        s << "run_id,gamma_n,seed,sign,psi,x,y,cells,regime_pattern\n";
        for (const RunAnalysis& a : r.runs)
            for (const Roll& x : a.pattern.rolls)
                s << a.run.id << "," << num(a.run.gamma_n) << "," << a.run.seed << "," << x.sign
                  << "," << num(x.psi) << "," << num(x.x) << "," << num(x.y) << "," << x.cells
                  << "," << a.pattern.regime << "\n";
        write_file(r, "rolls.csv", s.str());
    }
    // eta.csv
    {
        std::ostringstream s;
        s << csv_preamble(
            r, "eta.csv: relative energy loss eta = 1 - eps^2 of head-on collisions at v = " +
                   num(r.eta_setup.v) +
                   " cm/s (2 pi f A): paper formula (physics.md §2.3), "
                   "Pade (§2.2), exact ODE (GSL odeiv2), engine collision (" +
                   std::string(r.eta_setup.integrator == engine::IntegratorKind::gear6 ? "gear6"
                                                                                       : "verlet") +
                   ", dt " + num(r.eta_setup.dt) +
                   " s); pair = two free spheres, wall = "
                   "sphere vs immovable wall particle of equal radius; point = grid or a "
                   "located transition");
        s << eta_csv_header() << "\n";
        for (const EtaRow& e : r.eta)
            s << eta_csv_row(e) << "\n";
        write_file(r, "eta.csv", s.str());
    }
    // transitions.json
    {
        Json j;
        j.set("study", r.dir);
        j.set("sweep", r.discovery.sweep);
        j.set("scene", r.discovery.scene_name);
        if (!r.discovery.note.empty()) j.set("sweep_note", r.discovery.note);
        j.set("created", r.created);
        j.set("git_revision", r.git_revision);
        j.set("method", r.method);
        Json opts;
        for (const auto& [k, v] : option_list(o))
            opts.set(k, v);
        j.set("options", std::move(opts));
        std::vector<double> gs_;
        std::vector<double> ns;
        for (const GammaGroup& g : r.groups) {
            gs_.push_back(g.gamma_n);
            ns.push_back(static_cast<double>(g.runs.size()));
        }
        Json grid;
        grid.set("gamma_n", Json::numbers(gs_));
        grid.set("seeds", Json::numbers(ns));
        j.set("grid", std::move(grid));
        Json ts = Json(Json::Array{});
        for (const Transition& t : r.transitions) {
            Json tj = transition_json(t);
            Json eta;
            for (const EtaRow& e : r.eta) {
                if (e.point.rfind(t.key + " ", 0) != 0) continue;
                const std::string at = e.point.substr(t.key.size() + 1);
                eta.set(at + " " + e.kind, Json(Json::Object{{"gamma_n", e.gamma_n},
                                                             {"r", e.r1},
                                                             {"eta_exact", e.eta_exact},
                                                             {"eta_paper", e.eta_paper},
                                                             {"eta_engine", e.eta_engine}}));
            }
            tj.set("eta", std::move(eta));
            ts.push(std::move(tj));
        }
        j.set("transitions", std::move(ts));
        Json cc = Json(Json::Array{});
        for (const CrossCheck& c : r.cross_checks) {
            Json x;
            x.set("transition", c.transition);
            x.set("agree", c.agree);
            x.set("note", c.note);
            cc.push(std::move(x));
        }
        j.set("cross_check", std::move(cc));
        Json runs = Json(Json::Array{});
        int disagree = 0;
        for (const RunAnalysis& a : r.runs) {
            Json x;
            x.set("run_id", a.run.id);
            x.set("gamma_n", a.run.gamma_n);
            x.set("seed", a.run.seed);
            x.set("regime_columns", a.ind.regime);
            x.set("regime_pattern", a.pattern.regime);
            x.set("agree", a.agree);
            if (!a.agree) ++disagree;
            runs.push(std::move(x));
        }
        j.set("runs", std::move(runs));
        j.set("runs_disagreeing", disagree);
        Json lo = Json(Json::Array{});
        for (const LeftOut& l : r.discovery.left_out) {
            Json x;
            x.set("path", l.path);
            x.set("reason", l.reason);
            lo.push(std::move(x));
        }
        j.set("left_out", std::move(lo));
        write_file(r, "transitions.json", j.dump() + "\n");
    }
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
