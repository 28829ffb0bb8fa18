// The study analysis's tables (see tables.hpp; file formats in docs/analysis.md): each CSV is
// a preamble and a CsvTable whose columns give both the header and the cells.
#include "analysis/report/tables.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "analysis/output/csv_table.hpp"
#include "analysis/output/files.hpp"
#include "analysis/output/json.hpp"
#include "engine/scene/scene.hpp"

namespace gs::analysis {

namespace fs = std::filesystem;

namespace {

template <class T>
std::string str(T v) {
    return std::to_string(v);
}

/// In double quotes.
std::string in_quotes(const std::string& s) {
    return "\"" + s + "\"";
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
        j.set("result", "absent in [" + table_number(t.range_min) + ", " +
                            table_number(t.range_max) + "]" +
                            (t.bound.empty() ? std::string() : ": " + t.bound));
    j.set("decision", t.decision);
    j.set("expected", t.expected);
    j.set("side", t.side);
    j.set("bound", t.bound);
    j.set("evidence", t.evidence);
    j.set("seeds_per_point",
          Json::numbers({static_cast<double>(t.min_seeds), static_cast<double>(t.max_seeds)}));
    j.set("estimate", t.estimate);
    j.set("present", t.status == "located"
                         ? (t.present_below ? "below the estimate" : "above the estimate")
                         : "");
    j.set("bootstrap_median", t.median);
    j.set("interval_16_84", Json::numbers({t.q16, t.q84}));
    j.set("interval_68_expanded", Json::numbers({t.ci_lo, t.ci_hi}));
    j.set("interval_68_dof", t.ci_dof);
    j.set("grid_half_spacing_ln", t.half_spacing_log);
    j.set("interval_total", Json::numbers({t.total_lo, t.total_hi}));
    j.set("bracket", Json::numbers({t.bracket_lo, t.bracket_hi}));
    j.set("sign_changes", t.sign_changes);
    Json b;
    b.set("count", t.bootstrap_count);
    b.set("seed", t.bootstrap_seed);
    b.set("located_fraction", t.located_fraction);
    b.set("unlocated_fraction", t.unlocated_fraction);
    j.set("bootstrap", std::move(b));
    j.set("note", t.note);
    if (!t.tests.empty()) {
        Json::Array pts;
        for (const PointTest& p : t.tests) {
            Json q;
            q.set("gamma_n", p.gamma_n);
            q.set("seeds", p.n);
            q.set("mean", p.mean);
            q.set("se_seeds", p.se);
            q.set("t", p.t);
            q.set("p_present", p.p_present);
            q.set("p_absent", p.p_absent);
            q.set("state", p.state);
            pts.push_back(std::move(q));
        }
        j.set("grid_tests", Json(std::move(pts)));
    }
    j.set("warnings", Json::strings(t.warnings));
    j.set("runs_used", Json::strings(t.runs));
    return j;
}

/// runs.csv: one row per run used.
std::string runs_csv(const AnalysisResults& r) {
    using A = RunAnalysis;
    auto rolls = [](const A& a, int sign) {
        int n = 0;
        for (const Roll& x : a.pattern.rolls)
            n += (x.sign > 0) == (sign > 0);
        return str(n);
    };
    CsvTable<A> t{
        {"run_id", [](const A& a) { return a.run.id; }},
        {"gamma_n", [](const A& a) { return table_number(a.run.gamma_n); }},
        {"seed", [](const A& a) { return str(a.run.seed); }},
        {"replica", [](const A& a) { return a.run.replica; }},
        {"path", [](const A& a) { return a.run.path; }},
        {"method", [](const A& a) { return a.field.method; }},
        {"surface_h", [](const A& a) { return table_number(a.h); }},
        {"h_surface_col", [](const A& a) { return table_number(a.ind.h_surface_col); }},
        {"h_bulk_col", [](const A& a) { return table_number(a.ind.h_bulk_col); }},
        {"S", [](const A& a) { return table_number(a.ind.S); }},
        {"S_se", [](const A& a) { return table_number(a.ind.S_se); }},
        {"R", [](const A& a) { return table_number(a.ind.R); }},
        {"R_se", [](const A& a) { return table_number(a.ind.R_se); }},
        {"R_lo", [](const A& a) { return table_number(a.ind.R_lo); }},
        {"R_hi", [](const A& a) { return table_number(a.ind.R_hi); }},
        {"D_raw", [](const A& a) { return table_number(a.ind.D_raw); }},
        {"D", [](const A& a) { return table_number(a.ind.D); }},
        {"D_se", [](const A& a) { return table_number(a.ind.D_se); }},
        {"surface_rolls", [](const A& a) { return std::string(presence_name(a.ind.surface)); }},
        {"bulk_rolls", [](const A& a) { return std::string(presence_name(a.ind.bulk)); }},
        {"regime_columns", [](const A& a) { return a.ind.regime; }},
        {"psi_ccw_max", [](const A& a) { return table_number(a.pattern.ccw_max); }},
        {"psi_cw_max", [](const A& a) { return table_number(a.pattern.cw_max); }},
        {"psi_threshold", [](const A& a) { return table_number(a.pattern.threshold); }},
        {"n_ccw", [&](const A& a) { return rolls(a, +1); }},
        {"n_cw", [&](const A& a) { return rolls(a, -1); }},
        {"regime_pattern", [](const A& a) { return a.pattern.regime; }},
        {"agree", [](const A& a) { return std::string(a.agree ? "yes" : "no"); }},
        {"note", [](const A& a) { return in_quotes(a.method_note); }},
        {"W", [](const A& a) { return table_number(a.W); }},
        {"W_se", [](const A& a) { return table_number(a.W_se); }},
        {"regime_topology", [](const A& a) { return a.topo.regime; }},
        {"topology_disagreement", [](const A& a) { return in_quotes(a.topo_disagreement); }},
        {"D_ho", [](const A& a) { return table_number(a.ind.D_ho); }},
        {"D_ho_se", [](const A& a) { return table_number(a.ind.D_ho_se); }},
        {"p_S", [](const A& a) { return table_number(a.ind.p_S); }},
        {"p_R", [](const A& a) { return table_number(a.ind.p_R); }},
        {"p_D", [](const A& a) { return table_number(a.ind.p_D); }},
    };
    for (const A& a : r.runs)
        t.add(a);
    return csv_preamble(r, "runs.csv: one row per run used; indicators in cm per snapshot "
                           "interval, heights in cm, psi in g per interval") +
           t.text();
}

/// left_out.csv: the files not analysed and why.
std::string left_out_csv(const AnalysisResults& r) {
    CsvTable<LeftOut> t{
        {"path", [](const LeftOut& l) { return l.path; }},
        {"reason",
         [](const LeftOut& l) {
             std::string why = l.reason;
             std::replace(why.begin(), why.end(), '"', '\'');
             return in_quotes(why);
         }},
    };
    for (const LeftOut& l : r.discovery.left_out)
        t.add(l);
    return csv_preamble(r, "left_out.csv: files under runs/ that were not analysed, and why") +
           t.text();
}

/// surface.csv: the free surface per run and column.
std::string surface_csv(const AnalysisResults& r) {
    const AnalysisOptions& o = r.options;
    struct Row {
        const RunAnalysis& a;
        int ix;
    };
    CsvTable<Row> t{
        {"run_id", [](const Row& w) { return w.a.run.id; }},
        {"gamma_n", [](const Row& w) { return table_number(w.a.run.gamma_n); }},
        {"seed", [](const Row& w) { return str(w.a.run.seed); }},
        {"ix", [](const Row& w) { return str(w.ix); }},
        {"x", [](const Row& w) { return table_number(w.a.field.grid.x(w.ix)); }},
        {"h",
         [](const Row& w) { return table_number(w.a.surface[static_cast<std::size_t>(w.ix)]); }},
    };
    for (const RunAnalysis& a : r.runs)
        for (int ix = 0; ix < a.field.grid.nx; ++ix)
            t.add({a, ix});
    return csv_preamble(r, "surface.csv: free surface per column: highest y where the area "
                           "fraction exceeds " +
                               table_number(o.surface_fraction) +
                               " x its bulk value (max 3-cell mean above y = " +
                               table_number(o.bottom) + " cm)") +
           t.text();
}

/// profiles.csv: the folded columns per run and height.
std::string profiles_csv(const AnalysisResults& r) {
    const AnalysisOptions& o = r.options;
    struct Row {
        const RunAnalysis& a;
        std::size_t k;
        const FoldedColumn& sc() const { return a.surface_col; }
        const FoldedColumn& bc() const { return a.bulk_col; }
    };
    CsvTable<Row> t{
        {"gamma_n", [](const Row& w) { return table_number(w.a.run.gamma_n); }},
        {"seed", [](const Row& w) { return str(w.a.run.seed); }},
        {"replica", [](const Row& w) { return w.a.run.replica; }},
        {"run_id", [](const Row& w) { return w.a.run.id; }},
        {"iy", [](const Row& w) { return str(w.k); }},
        {"y", [](const Row& w) { return table_number(w.sc().folded.y[w.k]); }},
        {"depth", [](const Row& w) { return table_number(w.sc().h - w.sc().folded.y[w.k]); }},
        {"ux_surface_col", [](const Row& w) { return table_number(w.sc().folded.u[w.k]); }},
        {"ux_surface_col_se", [](const Row& w) { return table_number(w.sc().folded.se[w.k]); }},
        {"ux_left", [](const Row& w) { return table_number(w.sc().left.u[w.k]); }},
        {"ux_left_se", [](const Row& w) { return table_number(w.sc().left.se[w.k]); }},
        {"ux_right_mirrored", [](const Row& w) { return table_number(w.sc().right.u[w.k]); }},
        {"ux_right_se", [](const Row& w) { return table_number(w.sc().right.se[w.k]); }},
        {"uy_bulk_col", [](const Row& w) { return table_number(w.bc().folded.u[w.k]); }},
        {"uy_bulk_col_se", [](const Row& w) { return table_number(w.bc().folded.se[w.k]); }},
        {"uy_left", [](const Row& w) { return table_number(w.bc().left.u[w.k]); }},
        {"uy_left_se", [](const Row& w) { return table_number(w.bc().left.se[w.k]); }},
        {"uy_right", [](const Row& w) { return table_number(w.bc().right.u[w.k]); }},
        {"uy_right_se", [](const Row& w) { return table_number(w.bc().right.se[w.k]); }},
        {"phi_surface_col", [](const Row& w) { return table_number(w.sc().folded.phi[w.k]); }},
        {"phi_bulk_col", [](const Row& w) { return table_number(w.bc().folded.phi[w.k]); }},
        {"samples_surface_col",
         [](const Row& w) { return table_number(w.sc().folded.samples[w.k]); }},
        {"samples_bulk_col", [](const Row& w) { return table_number(w.bc().folded.samples[w.k]); }},
    };
    for (const RunAnalysis& a : r.runs)
        for (std::size_t k = 0; k < a.surface_col.folded.y.size(); ++k)
            t.add({a, k});
    return csv_preamble(
               r, "profiles.csv: one row per (gamma_n, seed, height): u_x of the column x = " +
                      table_number(o.surface_x) +
                      " folded with its mirror (sign flipped) and u_y of x = " +
                      table_number(o.bulk_x) + " folded with its mirror; column width " +
                      table_number(o.column_width) + " cm; cm per snapshot interval") +
           t.text();
}

/// profiles_mean.csv: seed averages of the folded columns per gamma_n and height.
std::string profiles_mean_csv(const AnalysisResults& r) {
    struct Row {
        const GammaGroup& g;
        std::size_t k;
    };
    CsvTable<Row> t{
        {"gamma_n", [](const Row& w) { return table_number(w.g.gamma_n); }},
        {"n_seeds", [](const Row& w) { return str(w.g.runs.size()); }},
        {"iy", [](const Row& w) { return str(w.k); }},
        {"y", [](const Row& w) { return table_number(w.g.ux_surface.y[w.k]); }},
        {"ux_surface_col", [](const Row& w) { return table_number(w.g.ux_surface.mean[w.k]); }},
        {"ux_se_seeds", [](const Row& w) { return table_number(w.g.ux_surface.se_seeds[w.k]); }},
        {"ux_se_within", [](const Row& w) { return table_number(w.g.ux_surface.se_within[w.k]); }},
        {"uy_bulk_col", [](const Row& w) { return table_number(w.g.uy_bulk.mean[w.k]); }},
        {"uy_se_seeds", [](const Row& w) { return table_number(w.g.uy_bulk.se_seeds[w.k]); }},
        {"uy_se_within", [](const Row& w) { return table_number(w.g.uy_bulk.se_within[w.k]); }},
        {"h_surface_col", [](const Row& w) { return table_number(w.g.h_surface_col); }},
        {"h_bulk_col", [](const Row& w) { return table_number(w.g.h_bulk_col); }},
    };
    for (const GammaGroup& g : r.groups)
        for (std::size_t k = 0; k < g.ux_surface.y.size(); ++k)
            t.add({g, k});
    return csv_preamble(r, "profiles_mean.csv: seed averages per (gamma_n, height) of the "
                           "folded columns (equal weight per seed); se_seeds = sd / sqrt(n), "
                           "se_within = sqrt(sum se^2) / n") +
           t.text();
}

/// fields_mean.csv: the seed-pooled field per gamma_n and cell, with its stream function.
std::string fields_mean_csv(const AnalysisResults& r) {
    const AnalysisOptions& o = r.options;
    struct Row {
        const GammaGroup& g;
        const std::vector<double>& psi;
        const Pattern& pat;
        int ix, iy;
        const Field& f() const { return g.pooled; }
        std::size_t c() const { return f().grid.at(ix, iy); }
    };
    CsvTable<Row> t{
        {"gamma_n", [](const Row& w) { return table_number(w.g.gamma_n); }},
        {"n_seeds", [](const Row& w) { return str(w.g.runs.size()); }},
        {"ix", [](const Row& w) { return str(w.ix); }},
        {"iy", [](const Row& w) { return str(w.iy); }},
        {"x", [](const Row& w) { return table_number(w.f().grid.x(w.ix)); }},
        {"y", [](const Row& w) { return table_number(w.f().grid.y(w.iy)); }},
        {"ux", [](const Row& w) { return table_number(w.f().ux[w.c()]); }},
        {"uy", [](const Row& w) { return table_number(w.f().uy[w.c()]); }},
        {"ux_se", [](const Row& w) { return table_number(w.f().ux_se[w.c()]); }},
        {"uy_se", [](const Row& w) { return table_number(w.f().uy_se[w.c()]); }},
        {"samples", [](const Row& w) { return table_number(w.f().samples[w.c()]); }},
        {"phi", [](const Row& w) { return table_number(w.f().phi[w.c()]); }},
        {"jx", [](const Row& w) { return table_number(w.f().jx[w.c()]); }},
        {"jy", [](const Row& w) { return table_number(w.f().jy[w.c()]); }},
        {"psi", [](const Row& w) { return table_number(w.psi[w.c()]); }},
        {"psi_fold",
         [](const Row& w) {
             return w.ix < w.pat.half.nx ? table_number(w.pat.psi_fold[w.pat.half.at(w.ix, w.iy)])
                                         : "";
         }},
    };
    for (const GammaGroup& g : r.groups) {
        const Field& f = g.pooled;
        const std::vector<double> psi = stream_function(f);
        const Pattern pat = stream_pattern(
            f, g.h,
            PatternSpec{o.bottom, o.psi_significance, o.psi_threshold, o.psi_min_cells, true});
        for (int iy = 0; iy < f.grid.ny; ++iy)
            for (int ix = 0; ix < f.grid.nx; ++ix)
                t.add({g, psi, pat, ix, iy});
    }
    return csv_preamble(r, "fields_mean.csv: seed-pooled field per gamma_n and cell "
                           "(container frame; u in cm per snapshot interval, j in g/cm per "
                           "interval, psi = int j_x dy in g per interval; psi_fold on the "
                           "left half only)") +
           t.text();
}

/// rolls.csv: the significant circulation cells of each run.
std::string rolls_csv(const AnalysisResults& r) {
    struct Row {
        const RunAnalysis& a;
        const Roll& x;
    };
    CsvTable<Row> t{
        {"run_id", [](const Row& w) { return w.a.run.id; }},
        {"gamma_n", [](const Row& w) { return table_number(w.a.run.gamma_n); }},
        {"seed", [](const Row& w) { return str(w.a.run.seed); }},
        {"sign", [](const Row& w) { return str(w.x.sign); }},
        {"psi", [](const Row& w) { return table_number(w.x.psi); }},
        {"x", [](const Row& w) { return table_number(w.x.x); }},
        {"y", [](const Row& w) { return table_number(w.x.y); }},
        {"cells", [](const Row& w) { return str(w.x.cells); }},
        {"regime_pattern", [](const Row& w) { return w.a.pattern.regime; }},
    };
    for (const RunAnalysis& a : r.runs)
        for (const Roll& x : a.pattern.rolls)
            t.add({a, x});
    return csv_preamble(r, "rolls.csv: significant circulation cells of each run's folded "
                           "stream function (left half); sign +1 counter-clockwise (bulk "
                           "roll), -1 clockwise (surface-type roll)") +
           t.text();
}

/// One run's or one seed-averaged point's topology, for cells.csv and topology.csv.
struct TopoRow {
    std::string level; // "run" or "point"
    std::string run_id;
    double gamma_n;
    std::string seeds; // seed (run) or number of seeds (point)
    const Topology& t;
    const RunAnalysis* run; // null for a point
    const GammaGroup* group;
};

std::vector<TopoRow> topo_rows(const AnalysisResults& r) {
    std::vector<TopoRow> v;
    for (const RunAnalysis& a : r.runs)
        v.push_back({"run", a.run.id, a.run.gamma_n, str(a.run.seed), a.topo, &a, nullptr});
    for (const GammaGroup& g : r.groups)
        v.push_back({"point", "", g.gamma_n, str(g.runs.size()), g.topo, nullptr, &g});
    return v;
}

/// cells.csv: the significant roll cells of every run and every seed-averaged point.
std::string cells_csv(const AnalysisResults& r) {
    struct Row {
        const TopoRow& w;
        std::size_t i;
        const RollCell& c() const { return w.t.cells[i]; }
    };
    auto yes = [](bool b) { return std::string(b ? "yes" : "no"); };
    CsvTable<Row> t{
        {"level", [](const Row& x) { return x.w.level; }},
        {"run_id", [](const Row& x) { return x.w.run_id; }},
        {"gamma_n", [](const Row& x) { return table_number(x.w.gamma_n); }},
        {"seed_or_seeds", [](const Row& x) { return x.w.seeds; }},
        {"cell", [](const Row& x) { return str(x.i); }},
        {"kind", [](const Row& x) { return x.c().kind; }},
        {"sense", [](const Row& x) { return str(x.c().sense); }},
        {"wall_flow",
         [](const Row& x) { return std::string(x.c().wall_flow < 0 ? "down" : "up"); }},
        {"extremum", [](const Row& x) { return table_number(x.c().extremum); }},
        {"extremum_se", [](const Row& x) { return table_number(x.c().extremum_se); }},
        {"z", [](const Row& x) { return table_number(x.c().z); }},
        {"saddle", [](const Row& x) { return table_number(x.c().saddle); }},
        {"x", [](const Row& x) { return table_number(x.c().x); }},
        {"y", [](const Row& x) { return table_number(x.c().y); }},
        {"centroid_x", [](const Row& x) { return table_number(x.c().cx); }},
        {"centroid_y", [](const Row& x) { return table_number(x.c().cy); }},
        {"x_min", [](const Row& x) { return table_number(x.c().x_min); }},
        {"x_max", [](const Row& x) { return table_number(x.c().x_max); }},
        {"y_min", [](const Row& x) { return table_number(x.c().y_min); }},
        {"y_max", [](const Row& x) { return table_number(x.c().y_max); }},
        {"area", [](const Row& x) { return table_number(x.c().area); }},
        {"circulation", [](const Row& x) { return table_number(x.c().circulation); }},
        {"depth", [](const Row& x) { return table_number(x.c().depth); }},
        {"touches_wall", [&](const Row& x) { return yes(x.c().touches_wall); }},
        {"touches_surface", [&](const Row& x) { return yes(x.c().touches_surface); }},
        {"touches_bottom", [&](const Row& x) { return yes(x.c().touches_bottom); }},
        {"touches_centre", [&](const Row& x) { return yes(x.c().touches_centre); }},
        {"regime", [](const Row& x) { return x.w.t.regime; }},
    };
    const std::vector<TopoRow> rows = topo_rows(r);
    for (const TopoRow& w : rows)
        for (std::size_t i = 0; i < w.t.cells.size(); ++i)
            t.add({w, i});
    return csv_preamble(r, "cells.csv: roll cells (significant extrema of the folded stream "
                           "function, left half, x from the side wall) of every run (level run) "
                           "and seed-averaged point (level point); psi in g per interval, "
                           "lengths in cm, areas in cm^2; kind bulk (counter-clockwise, wall-side "
                           "flow down), surface (clockwise, at the free surface), buried "
                           "(clockwise, below it)") +
           t.text();
}

/// topology.csv: class, presences and order parameters of every run and point.
std::string topology_csv(const AnalysisResults& r) {
    using W = TopoRow;
    auto kinds = [](const Topology& t, const char* k) {
        int n = 0;
        for (const RollCell& c : t.cells)
            n += c.kind == k;
        return str(n);
    };
    CsvTable<W> t{
        {"level", [](const W& w) { return w.level; }},
        {"run_id", [](const W& w) { return w.run_id; }},
        {"gamma_n", [](const W& w) { return table_number(w.gamma_n); }},
        {"seed_or_seeds", [](const W& w) { return w.seeds; }},
        {"regime", [](const W& w) { return w.t.regime; }},
        {"bulk", [](const W& w) { return w.t.bulk; }},
        {"surface", [](const W& w) { return w.t.surface; }},
        {"n_bulk", [&](const W& w) { return kinds(w.t, "bulk"); }},
        {"n_surface", [&](const W& w) { return kinds(w.t, "surface"); }},
        {"n_buried", [&](const W& w) { return kinds(w.t, "buried"); }},
        {"tests", [](const W& w) { return str(w.t.tests); }},
        {"z_detect", [](const W& w) { return table_number(w.t.z_detect); }},
        {"z_present", [](const W& w) { return table_number(w.t.z_present); }},
        {"G_bulk", [](const W& w) { return table_number(w.t.gamma_bulk); }},
        {"G_bulk_se", [](const W& w) { return table_number(w.t.gamma_bulk_se); }},
        {"z_bulk", [](const W& w) { return table_number(w.t.z_bulk); }},
        {"G_surface", [](const W& w) { return table_number(w.t.gamma_surface); }},
        {"G_surface_se", [](const W& w) { return table_number(w.t.gamma_surface_se); }},
        {"z_surface", [](const W& w) { return table_number(w.t.z_surface); }},
        {"dominance", [](const W& w) { return table_number(w.t.dominance); }},
        {"area_bulk", [](const W& w) { return table_number(w.t.area_bulk); }},
        {"area_surface", [](const W& w) { return table_number(w.t.area_surface); }},
        {"bed_area", [](const W& w) { return table_number(w.t.bed_area); }},
        {"boundary_depth", [](const W& w) { return table_number(w.t.boundary_depth); }},
        {"kappa",
         [](const W& w) { return w.group ? table_number(w.group->kappa) : std::string(); }},
        {"regime_columns", [](const W& w) { return w.run ? w.run->ind.regime : std::string(); }},
        {"runs_classes", [](const W& w) { return in_quotes(w.group ? w.group->topo_runs : ""); }},
        {"reason", [](const W& w) { return in_quotes(w.t.reason); }},
        {"disagreement",
         [](const W& w) { return in_quotes(w.run ? w.run->topo_disagreement : ""); }},
    };
    const std::vector<TopoRow> rows = topo_rows(r);
    for (const TopoRow& w : rows)
        t.add(w);
    return csv_preamble(r,
                        "topology.csv: roll regime from the topology of the folded stream "
                        "function per run (level run) and seed-averaged point (level point), "
                        "with the order parameters: G = strongest |psi| extremum of each kind "
                        "(g per interval), dominance = (G_surface - G_bulk) / (G_surface + "
                        "G_bulk), areas of the significant cells (cm^2), boundary_depth = how "
                        "deep the surface cells reach (cm); kappa = seed scatter / block error") +
           t.text();
}

} // namespace

std::string table_number(double v) {
    return format_g(v, 8);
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
    write_file(r, "runs.csv", runs_csv(r));
    write_file(r, "left_out.csv", left_out_csv(r));
    write_file(r, "surface.csv", surface_csv(r));
    write_file(r, "profiles.csv", profiles_csv(r));
    write_file(r, "profiles_mean.csv", profiles_mean_csv(r));
    write_file(r, "fields_mean.csv", fields_mean_csv(r));
    write_file(r, "rolls.csv", rolls_csv(r));
    write_file(r, "cells.csv", cells_csv(r));
    write_file(r, "topology.csv", topology_csv(r));
    // eta.csv
    {
        std::ostringstream s;
        s << csv_preamble(
            r, "eta.csv: relative energy loss eta = 1 - eps^2 of head-on collisions at v = " +
                   table_number(r.eta_setup.v) +
                   " cm/s (2 pi f A): paper formula (docs/model.md §2.3), "
                   "Pade (§2.2), exact ODE (GSL odeiv2), engine collision (" +
                   std::string(r.eta_setup.integrator == engine::IntegratorKind::gear6 ? "gear6"
                                                                                       : "verlet") +
                   ", dt " + table_number(r.eta_setup.dt) +
                   " s); pair = two free spheres, wall = "
                   "sphere vs immovable wall particle of equal radius; point = grid or a "
                   "located transition");
        s << eta_csv_header() << "\n";
        for (const EtaRow& e : r.eta)
            s << eta_csv_row(e) << "\n";
        write_file(r, "eta.csv", s.str());
    }
    // wall_flow.csv
    {
        CsvTable<GammaGroup> t{
            {"gamma_n", [](const GammaGroup& g) { return table_number(g.gamma_n); }},
            {"seeds", [](const GammaGroup& g) { return str(g.runs.size()); }},
            {"W", [](const GammaGroup& g) { return table_number(g.W); }},
            {"W_se", [](const GammaGroup& g) { return table_number(g.W_se); }},
            {"W_se_from", [](const GammaGroup& g) { return in_quotes(g.W_se_from); }},
            {"direction", [](const GammaGroup& g) { return g.wall_flow; }},
        };
        for (const GammaGroup& g : r.groups)
            t.add(g);
        write_file(r, "wall_flow.csv",
                   csv_preamble(r, "wall_flow.csv: per gamma_n, W = seed mean of the mean u_y of "
                                   "the wall column over (bottom, h), cm per snapshot interval, "
                                   "its standard error and direction (up: W > k se, down: W < "
                                   "-k se)") +
                       t.text());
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
        j.set("warnings", Json::strings(r.warnings));
        Json wf = Json(Json::Array{});
        for (const GammaGroup& g : r.groups)
            wf.push(Json(Json::Object{{"gamma_n", g.gamma_n},
                                      {"seeds", static_cast<double>(g.runs.size())},
                                      {"W", g.W},
                                      {"W_se", g.W_se},
                                      {"W_se_from", g.W_se_from},
                                      {"direction", g.wall_flow}}));
        j.set("wall_flow", std::move(wf));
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
            x.set("regime_topology", a.topo.regime);
            x.set("topology_disagreement", a.topo_disagreement);
            if (!a.agree) ++disagree;
            runs.push(std::move(x));
        }
        j.set("runs", std::move(runs));
        j.set("runs_disagreeing", disagree);
        int topo_disagree = 0;
        for (const RunAnalysis& a : r.runs)
            topo_disagree += !a.topo_disagreement.empty();
        j.set("runs_disagreeing_topology", topo_disagree);
        Json pts = Json(Json::Array{});
        for (const GammaGroup& g : r.groups)
            pts.push(Json(Json::Object{{"gamma_n", g.gamma_n},
                                       {"seeds", static_cast<double>(g.runs.size())},
                                       {"regime_topology", g.topo.regime},
                                       {"runs", g.topo_runs},
                                       {"kappa", g.kappa},
                                       {"dominance", g.topo.dominance}}));
        j.set("points_topology", std::move(pts));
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

} // namespace gs::analysis
