// The order-parameter figure (analysis/report/figures.hpp, order_parameters_figure) on a
// synthetic study: its data file holds the groups' pooled topology as topology.csv writes it
// (read back and compared cell by cell and as numbers), Q's error is the propagation formula
// (hand-computed), and the transitions the table marks on Panel::order are drawn on all four
// panels (a located one as a line with its shaded interval, an unlocated one as a label) while
// those of the other panels are not; the last panel's data are the column step fits' own points
// (seed mean and t-scaled error, by hand) with their marks there; gnuplot renders the script.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "analysis/plot/gnuplot.hpp"
#include "analysis/report/figures.hpp"
#include "analysis/report/tables.hpp"
#include "capture.hpp"

using namespace gs::analysis;
using namespace gs::analysis::test;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
        ++n;
    return n;
}

Transition transition(const std::string& key, const std::string& indicator,
                      const std::string& status, double estimate, double lo, double hi) {
    Transition t;
    t.key = key;
    t.indicator = indicator;
    t.status = status;
    t.estimate = estimate;
    t.total_lo = lo;
    t.total_hi = hi;
    return t;
}

/// Five grid values with hand-set pooled topologies; the last has G_s + G_b = 0 (no Q error).
AnalysisResults synthetic_study() {
    AnalysisResults r;
    r.dir = "synthetic";
    r.method = "binning";
    const double gammas[] = {8000, 4000, 2000, 1000, 500};
    for (int i = 0; i < 5; ++i) {
        GammaGroup g;
        g.gamma_n = gammas[i];
        // 3 or 4 seeds; S = 0.1 i + 0.1 k^2, D_ho = -0.5 + 0.1 i + 0.05 k for seed k.
        for (int k = 0; k < 3 + i % 2; ++k) {
            RunAnalysis a;
            a.ind.S = 0.1 * i + 0.1 * k * k;
            a.ind.D_ho = -0.5 + 0.1 * i + 0.05 * k;
            g.runs.push_back(r.runs.size());
            r.runs.push_back(a);
        }
        Topology& t = g.topo;
        t.gamma_surface = 1.0 + 0.731 * i;
        t.gamma_surface_se = 0.1 + 0.01 * i;
        t.gamma_bulk = 4.0 - 0.7 * i;
        t.gamma_bulk_se = 0.2 / 3.0;
        t.area_surface = 120.5 * i;
        t.area_bulk = 900 - 100.25 * i;
        t.boundary_depth = i ? 3.5 + i : 0.0;
        t.dominance = (t.gamma_surface - t.gamma_bulk) / (t.gamma_surface + t.gamma_bulk);
        r.groups.push_back(g);
    }
    // A hand case: G_s = 3, G_b = 1, se 0.2 and 0.1: dQ = 2 hypot(1 x 0.2, 3 x 0.1) / 16.
    Topology& h = r.groups[1].topo;
    h.gamma_surface = 3;
    h.gamma_surface_se = 0.2;
    h.gamma_bulk = 1;
    h.gamma_bulk_se = 0.1;
    h.dominance = 0.5;
    Topology& z = r.groups[4].topo;
    z.gamma_surface = z.gamma_bulk = 0;
    z.dominance = std::nan("");
    for (const TransitionSpec& s : transition_specs())
        r.transitions.push_back(transition(s.key, s.indicator, "absent", NAN, NAN, NAN));
    for (Transition& t : r.transitions) {
        if (t.key == "gamma_1_flow") t = transition(t.key, "G_s", "located", 2345, 1500, 2600);
        if (t.key == "gamma_2_flow") t = transition(t.key, "G_b", "undetermined", NAN, NAN, NAN);
        if (t.key == "dominance_flow") t = transition(t.key, "Q", "located", 777, 650, 910);
        // Marked on the column panels only: must not appear in this figure.
        if (t.key == "gamma_1_columns") t = transition(t.key, "S", "located", 3210, 3000, 3300);
        // Marked on its last panel only.
        if (t.key == "gamma_1_columns_fit") t = transition(t.key, "S", "located", 1234, 1100, 1400);
        if (t.key == "gamma_2_columns_fit") t = transition(t.key, "D_ho", "absent", NAN, NAN, NAN);
    }
    return r;
}

std::vector<std::vector<std::string>> rows(const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) {
        if (l.empty() || l[0] == '#') continue;
        std::istringstream ls(l);
        std::vector<std::string> cells;
        for (std::string c; ls >> c;)
            cells.push_back(c);
        out.push_back(cells);
    }
    return out;
}

} // namespace

TEST_CASE("order figure: the data file is the pooled topology as the tables write it",
          "[figures]") {
    const AnalysisResults r = synthetic_study();
    const FigureFiles f = order_parameters_figure(r);
    CHECK(f.name == "order_parameters");
    REQUIRE(f.data.size() == 2);
    CHECK(f.data[0].first == "order_parameters.dat");
    const std::string& text = f.data[0].second;
    CHECK(text.find("# gamma_n seeds G_surface G_surface_se G_bulk G_bulk_se area_surface "
                    "area_bulk boundary_depth dominance dominance_se\n") != std::string::npos);
    const auto data = rows(text);
    REQUIRE(data.size() == r.groups.size());
    for (std::size_t i = 0; i < data.size(); ++i) {
        INFO("row " << i);
        const GammaGroup& g = r.groups[i];
        const Topology& t = g.topo;
        REQUIRE(data[i].size() == 11);
        // The cells are the tables' strings (topology.csv writes these fields with table_number).
        const double fields[] = {g.gamma_n,    t.gamma_surface,  t.gamma_surface_se,
                                 t.gamma_bulk, t.gamma_bulk_se,  t.area_surface,
                                 t.area_bulk,  t.boundary_depth, t.dominance};
        const int cols[] = {0, 2, 3, 4, 5, 6, 7, 8, 9};
        for (int k = 0; k < 9; ++k) {
            CHECK(data[i][static_cast<std::size_t>(cols[k])] == table_number(fields[k]));
            // 8 significant digits: read back within half a unit of the 8th digit.
            if (std::isfinite(fields[k]))
                CHECK(std::stod(data[i][static_cast<std::size_t>(cols[k])]) ==
                      Approx(fields[k]).epsilon(5e-8).margin(1e-300));
        }
        CHECK(data[i][1] == std::to_string(g.runs.size()));
    }
    // Q's error by hand: 2 sqrt(0.2^2 + 0.3^2) / 16 = 0.045069391.
    CHECK(std::stod(data[1][10]) == Approx(0.0450693909).epsilon(1e-7));
    // G_s + G_b = 0: no Q and no error, written as the tables write a missing number.
    CHECK(data[4][9] == table_number(NAN));
    CHECK(data[4][10] == table_number(NAN));
    // The other rows' errors follow the same formula (dominance_se, table.hpp).
    for (std::size_t i : {0u, 2u, 3u}) {
        const Topology& t = r.groups[i].topo;
        const double s = t.gamma_surface, b = t.gamma_bulk;
        CHECK(std::stod(data[i][10]) ==
              Approx(2 * std::hypot(b * t.gamma_surface_se, s * t.gamma_bulk_se) /
                     ((s + b) * (s + b)))
                  .epsilon(5e-8));
    }
}

TEST_CASE("order figure: the column panel's data are the column fits' points", "[figures]") {
    const AnalysisResults r = synthetic_study();
    const FigureFiles f = order_parameters_figure(r);
    REQUIRE(f.data.size() == 2);
    CHECK(f.data[1].first == "order_parameters_columns.dat");
    const std::string& text = f.data[1].second;
    CHECK(text.find("# gamma_n seeds S S_se D_ho D_ho_se\n") != std::string::npos);
    const auto data = rows(text);
    REQUIRE(data.size() == r.groups.size());
    // Row 0 (i = 0, 3 seeds): S = {0, 0.1, 0.4}, mean 1/6, deviations -5/30, -2/30, 7/30, sum
    // of squares 78/900, sd^2 = 39/900, se = sqrt(13/900) = sqrt(13)/30, times t_{0.8413, 2} =
    // 1.3212774 (test_column_fit.cpp). D_ho = {-0.5, -0.45, -0.4}: mean -0.45, sd 0.05, se
    // 0.05/sqrt(3), times the same t.
    REQUIRE(data[0].size() == 6);
    CHECK(data[0][0] == table_number(8000));
    CHECK(data[0][1] == "3");
    CHECK(std::stod(data[0][2]) == Approx(0.5 / 3).epsilon(5e-8));
    CHECK(std::stod(data[0][3]) == Approx(std::sqrt(13.0) / 30 * 1.3212774).epsilon(1e-6));
    CHECK(std::stod(data[0][4]) == Approx(-0.45).epsilon(5e-8));
    CHECK(std::stod(data[0][5]) == Approx(0.05 / std::sqrt(3.0) * 1.3212774).epsilon(1e-6));
    // Every row: the cells are the rows' own points (series_point), as the tables write numbers.
    for (std::size_t i = 0; i < data.size(); ++i) {
        const GammaGroup& g = r.groups[i];
        int c = 2;
        for (const char* key : {"gamma_1_columns_fit", "gamma_2_columns_fit"}) {
            const TransitionSpec& s = transition_spec(key);
            std::vector<double> v;
            for (std::size_t k : g.runs)
                v.push_back(s.value(r.runs[k]));
            const CurvePoint p = series_point(s, g.gamma_n, g.topo, v);
            CHECK(data[i][static_cast<std::size_t>(c++)] == table_number(p.y));
            CHECK(data[i][static_cast<std::size_t>(c++)] == table_number(p.se));
        }
    }
}

TEST_CASE("order figure: the step-fit transitions are marked on every panel", "[figures]") {
    const AnalysisResults r = synthetic_study();
    const FigureFiles f = order_parameters_figure(r);
    const std::string& s = f.script;
    CHECK(count(s, "set multiplot layout 5,1") == 1);
    CHECK(count(s, "\nplot 'order_parameters.dat'") == 4);
    CHECK(count(s, "\nplot 'order_parameters_columns.dat'") == 1);
    // Located: the line at the estimate and the shaded total interval, once per panel, in the
    // colours of the rows' FigureMark.
    const TransitionSpec& g1 = transition_spec("gamma_1_flow");
    const TransitionSpec& q = transition_spec("dominance_flow");
    REQUIRE(g1.mark.panel == Panel::order);
    REQUIRE(q.mark.panel == Panel::order);
    CHECK(count(s, "set arrow from 2345, graph 0 to 2345, graph 1 nohead lc rgb '" +
                       std::string(g1.mark.colour) + "'") == 4);
    CHECK(count(s, "rect from 1500, graph 0 to 2600, graph 1") == 4);
    CHECK(count(s, "set label 'G_{s}: 2345'") == 4);
    CHECK(count(s, "set arrow from 777, graph 0 to 777, graph 1 nohead lc rgb '" +
                       std::string(q.mark.colour) + "'") == 4);
    CHECK(count(s, "rect from 650, graph 0 to 910, graph 1") == 4);
    // Not located: its status as a label.
    CHECK(count(s, "set label 'G_{b}: undetermined'") == 4);
    // A transition of the column panels is not drawn here.
    CHECK(count(s, "3210") == 0);
    // The column step fits on the last panel only: once each.
    CHECK(count(s, "set arrow from 1234, graph 0 to 1234, graph 1 nohead lc rgb '" +
                       std::string(transition_spec("gamma_1_columns_fit").mark.colour) + "'") == 1);
    CHECK(count(s, "rect from 1100, graph 0 to 1400, graph 1") == 1);
    CHECK(count(s, "set label 'D_{ho}: absent'") == 1);
    // Every mark is cleared before the next panel.
    CHECK(count(s, "unset arrow\nunset label\nunset object\n") == 4);

    if (!gnuplot_check().ok) return;
    ScratchDir dir("gs_order_figure");
    for (const auto& [name, text] : f.data)
        std::ofstream(dir.path() / name) << text;
    std::ofstream(dir.path() / (f.name + ".gp")) << f.script;
    CHECK(run_gnuplot(dir.str(), f.name + ".gp") == "");
    CHECK(is_png(dir.file(f.name + ".png"), 1000));
}

TEST_CASE("order figure: a column panel without any point still renders", "[figures]") {
    AnalysisResults r = synthetic_study();
    for (RunAnalysis& a : r.runs)
        a.ind.S = a.ind.D_ho = NAN;
    const FigureFiles f = order_parameters_figure(r);
    // No finite point: a fixed range of [-1, 1] with 5 % margins (gnuplot's autoscale would fail).
    CHECK(count(f.script, "set yrange [-1.1:1.1]\n") == 1);
    if (!gnuplot_check().ok) return;
    ScratchDir dir("gs_order_figure_empty");
    for (const auto& [name, text] : f.data)
        std::ofstream(dir.path() / name) << text;
    std::ofstream(dir.path() / (f.name + ".gp")) << f.script;
    CHECK(run_gnuplot(dir.str(), f.name + ".gp") == "");
    CHECK(is_png(dir.file(f.name + ".png"), 1000));
}
