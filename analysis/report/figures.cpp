// Figure data and gnuplot scripts (see figures.hpp).
#include "analysis/report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>

#include "analysis/fields/surface.hpp"
#include "analysis/output/files.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "analysis/report/tables.hpp"

namespace gs::analysis {

namespace fs = std::filesystem;

namespace {

/// text for an enhanced-text gnuplot label in single quotes: literal underscores and carets.
std::string esc(const std::string& t) {
    std::string o;
    for (const char c : t) {
        if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}')
            o += '\\';
        if (c == '\'')
            o += "''";
        else
            o += c;
    }
    return o;
}

/// "P_cw" -> "P_{cw}" (subscript the whole tail in enhanced text).
std::string indicator_label(const std::string& ind) {
    const auto u = ind.find('_');
    return u == std::string::npos ? ind : ind.substr(0, u) + "_{" + ind.substr(u + 1) + "}";
}

/// A figure: its data files and script (written into the output folder).
using Figure = FigureFiles;

double quantile_abs(std::vector<double> v, double q) {
    std::vector<double> a;
    for (double x : v)
        if (std::isfinite(x)) a.push_back(std::abs(x));
    if (a.empty()) return 0;
    std::sort(a.begin(), a.end());
    return a[static_cast<std::size_t>(std::floor(q * static_cast<double>(a.size() - 1)))];
}

std::string header(const AnalysisResults& r, const std::string& name, const std::string& what,
                   int w, int h) {
    std::ostringstream s;
    s << "# " << what << "\n";
    s << "# grainshake analysis (git " << r.git_revision << ", " << r.created << ") of " << r.dir
      << "\n# method: " << r.method << "\n# options: " << option_line(r.options) << "\n";
    s << "# Re-run in this folder with: gnuplot " << name << ".gp\n";
    s << "set terminal pngcairo size " << w << "," << h << " enhanced font 'Sans,10'\n";
    s << "set output '" << name << ".png'\n";
    return s.str();
}

/// gnuplot commands drawing a located transition as a vertical line (and its total interval as
/// a shaded band) on a log-gamma_n axis; an absent one becomes a label.
std::string mark(const Transition* t, const std::string& colour, const std::string& dash, int& obj,
                 double label_y, bool shade = true) {
    if (!t) return "";
    std::ostringstream s;
    if (t->status == "located") {
        // Over a colour map a shaded band would change the colours a reader compares: there the
        // interval is a bar with end marks at the top of the frame instead.
        if (!shade && std::isfinite(t->total_lo) && std::isfinite(t->total_hi))
            s << "set arrow from " << format_g(t->total_lo, 7, "NaN") << ", graph "
              << label_y - 0.03 << " to " << format_g(t->total_hi, 7, "NaN") << ", graph "
              << label_y - 0.03 << " heads size screen 0.005,90 lc rgb '" << colour
              << "' lw 2 front\n";
        else if (std::isfinite(t->total_lo) && std::isfinite(t->total_hi))
            s << "set object " << ++obj << " rect from " << format_g(t->total_lo, 7, "NaN")
              << ", graph 0 to " << format_g(t->total_hi, 7, "NaN") << ", graph 1 front fc rgb '"
              << colour << "' fs transparent solid 0.12 noborder\n";
        s << "set arrow from " << format_g(t->estimate, 7, "NaN") << ", graph 0 to "
          << format_g(t->estimate, 7, "NaN") << ", graph 1 nohead lc rgb '" << colour
          << "' lw 2 dt " << dash << " front\n";
        s << "set label '" << indicator_label(t->indicator) << ": "
          << format_g(std::round(t->estimate), 7, "NaN") << "' at "
          << format_g(t->estimate, 7, "NaN") << ", graph " << label_y << " offset 0.5,0 tc rgb '"
          << colour << "' front\n";
    } else {
        s << "set label '" << indicator_label(t->indicator) << ": " << t->status
          << "' at graph 0.02, graph " << label_y << " tc rgb '" << colour << "' front\n";
    }
    return s.str();
}

/// The marks of the transitions the table (analysis/transitions/table.hpp) puts on `panel`, in
/// their rank order, the label of rank k at height label_y[k] (the last one for higher ranks).
std::string panel_marks(const AnalysisResults& r, Panel panel, int& obj,
                        const std::vector<double>& label_y, bool shade = true) {
    std::string s;
    for (int rank = 0; rank < static_cast<int>(transition_specs().size()); ++rank)
        for (const TransitionSpec& spec : transition_specs())
            if (spec.mark.panel == panel && spec.mark.rank == rank)
                s += mark(transition_of(r, spec.key), spec.mark.colour, spec.mark.dash, obj,
                          label_y[std::min<std::size_t>(static_cast<std::size_t>(rank),
                                                        label_y.size() - 1)],
                          shade);
    return s;
}

/// x-range edges of a log axis showing the groups, decreasing.
std::pair<double, double> gamma_range(const AnalysisResults& r) {
    double lo = r.groups.back().gamma_n, hi = r.groups.front().gamma_n;
    return {hi * 1.25, lo / 1.25};
}

/// Displacements are stored per snapshot interval 1/(f m); with `units: cm/s` the figures show
/// velocities, u f m (m = snapshots per cycle).
double unit_factor(const AnalysisResults& r) {
    if (r.options.units != "cm/s" || r.runs.empty()) return 1.0;
    const engine::Scene& sc = r.runs.front().run.scene;
    return sc.drive.frequency * sc.schedule.snapshots_per_cycle;
}
std::string unit_label(const AnalysisResults& r) {
    return r.options.units == "cm/s" ? "cm/s" : "cm per snapshot interval";
}

/// A label for a grid value: 1e4 -> "10000", 316.2278 -> "316".
std::string tic_label(double g) {
    char b[32];
    std::snprintf(b, sizeof b, g >= 100 ? "%.0f" : "%.3g", g);
    return b;
}

/// gnuplot commands for a log gamma_n axis labelled at every grid value (gnuplot's own log tics
/// label only the decades: a 5-value study between 100 and 1000 showed two labels), rotated when
/// there are many, with margins wide enough that no label is cut at the frame.
std::string gamma_tics(const AnalysisResults& r) {
    std::ostringstream s;
    s << "set xtics (";
    for (std::size_t i = 0; i < r.groups.size(); ++i)
        s << (i ? ", " : "") << "'" << tic_label(r.groups[i].gamma_n) << "' "
          << format_g(r.groups[i].gamma_n, 7, "NaN");
    s << ")";
    if (r.groups.size() > 6) s << " rotate by 45 right";
    s << "\nset mxtics 1\nset bmargin " << (r.groups.size() > 6 ? 5 : 4)
      << "\nset lmargin 11\nset rmargin 5\n";
    return s.str();
}

Figure fig1(const AnalysisResults& r) {
    Figure f;
    f.name = "fig1_fields";
    const AnalysisOptions& o = r.options;
    double gmin = r.groups.back().gamma_n, gmax = r.groups.front().gamma_n;
    struct Panel {
        std::vector<int> ks; // targets base / 2^k this group is the nearest run of
        const GammaGroup* g;
    };
    std::vector<Panel> panels;
    for (int k = 0; k < o.fig1_count; ++k) {
        const double t = o.fig1_base / std::pow(2.0, k);
        if (t > gmax * std::sqrt(2.0) || t < gmin / std::sqrt(2.0)) continue;
        const GammaGroup* best = nullptr;
        for (const GammaGroup& g : r.groups)
            if (!best || std::abs(std::log(g.gamma_n / t)) < std::abs(std::log(best->gamma_n / t)))
                best = &g;
        if (!panels.empty() && panels.back().g == best)
            panels.back().ks.push_back(k);
        else
            panels.push_back({{k}, best});
    }
    if (panels.empty()) // the grid lies outside base / 2^k: show the largest gamma_n
        panels.push_back({{}, &r.groups.front()});
    const Grid& g0 = panels.front().g->pooled.grid;
    double hmax = 0;
    for (const Panel& p : panels)
        if (std::isfinite(p.g->h)) hmax = std::max(hmax, p.g->h);
    const double ymax = std::min(g0.height(), (hmax > 0 ? hmax : g0.height()) + 3 * g0.cell);
    const int cols = std::min<int>(3, static_cast<int>(panels.size()));
    const int rows = static_cast<int>((panels.size() + 2) / 3);
    const int pw = 480;
    const int ph = static_cast<int>(pw * ymax / g0.width()) + 70;
    std::ostringstream s;
    s << header(r, f.name,
                "Fig. 1-like: seed-pooled displacement field (" + unit_label(r) +
                    ", container frame); arrows scaled by S_k (edit to restyle), red arrow: "
                    "scale key; dashed: surface; grey +: cells below " +
                    format_g(o.fig1_min_phi, 7, "NaN") +
                    " x the bed's median solid fraction (masked)",
                cols * pw, rows * ph + 40);
    s << "set multiplot layout " << rows << "," << cols << " title '"
      << esc("cycle-averaged displacement field (" + r.method + "; " + unit_label(r) +
             "; red: arrow-scale key; grey +: masked dilute cells)")
      << "'\n";
    s << "unset key\nset size ratio -1\nset xrange [0:" << format_g(g0.width(), 7, "NaN")
      << "]\nset yrange [0:" << format_g(ymax, 7, "NaN")
      << "]\nset xlabel 'x (cm)'\nset ylabel 'y (cm)'\n";
    for (std::size_t pi = 0; pi < panels.size(); ++pi) {
        const Panel& p = panels[pi];
        const Field& fl = p.g->pooled;
        const std::string dat = "fig1_panel" + std::to_string(pi + 1) + ".dat";
        const std::string sdat = "fig1_panel" + std::to_string(pi + 1) + "_surface.dat";
        std::ostringstream d, sd;
        const double uf = unit_factor(r);
        d << "# x y ux uy (cm, " << unit_label(r)
          << "); gamma_n = " << format_g(p.g->gamma_n, 7, "NaN") << ", " << p.g->runs.size()
          << " seeds; cells with solid fraction < fig1.min_phi x the bed's "
             "median are in "
          << "fig1_panel" << pi + 1 << "_masked.dat\n";
        // The bed's typical solid fraction: the median over the sampled cells below the surface.
        std::vector<double> bed_phi;
        for (int iy = 0; iy < fl.grid.ny; ++iy)
            for (int ix = 0; ix < fl.grid.nx; ++ix) {
                const std::size_t c = fl.grid.at(ix, iy);
                if (c < fl.phi.size() && fl.samples[c] > 0 && fl.grid.y(iy) < p.g->h)
                    bed_phi.push_back(fl.phi[c]);
            }
        std::sort(bed_phi.begin(), bed_phi.end());
        const double phi_cut =
            o.fig1_min_phi * (bed_phi.empty() ? 1.0 : bed_phi[bed_phi.size() / 2]);
        std::ostringstream md;
        md << "# x y phi: cells with solid fraction below " << format_g(phi_cut, 7, "NaN")
           << " = fig1.min_phi " << format_g(o.fig1_min_phi, 7, "NaN")
           << " x the bed's median (no arrow drawn)\n";
        std::vector<double> mag;
        for (int iy = 0; iy < fl.grid.ny; ++iy)
            for (int ix = 0; ix < fl.grid.nx; ++ix) {
                const std::size_t c = fl.grid.at(ix, iy);
                if (fl.grid.y(iy) > ymax || !(fl.samples[c] > 0) || !std::isfinite(fl.ux[c]))
                    continue;
                // A nearly empty cell (the gap beside the wall particles, the dilute top) holds a
                // few fast grains: its mean displacement is large and noisy, and would dominate
                // the arrows and their scale.
                if (c < fl.phi.size() && fl.phi[c] < phi_cut) {
                    md << format_g(fl.grid.x(ix), 7, "NaN") << " "
                       << format_g(fl.grid.y(iy), 7, "NaN") << " " << format_g(fl.phi[c], 7, "NaN")
                       << "\n";
                    continue;
                }
                d << format_g(fl.grid.x(ix), 7, "NaN") << " " << format_g(fl.grid.y(iy), 7, "NaN")
                  << " " << format_g(uf * fl.ux[c], 7, "NaN") << " "
                  << format_g(uf * fl.uy[c], 7, "NaN") << "\n";
                mag.push_back(uf * std::hypot(fl.ux[c], fl.uy[c]));
            }
        const std::vector<double> h = surface_heights(fl, {o.surface_fraction, o.bottom});
        sd << "# x h (cm)\n";
        for (int ix = 0; ix < fl.grid.nx; ++ix)
            sd << format_g(fl.grid.x(ix), 7, "NaN") << " "
               << format_g(h[static_cast<std::size_t>(ix)], 7, "NaN") << "\n";
        const double q = quantile_abs(mag, 0.95);
        const double scale = q > 0 ? 1.5 * fl.grid.cell / q : 1.0;
        // The arrow-scale key: an arrow of a round length near the 95 % quantile, top left.
        const double ref = q > 0 ? std::pow(10.0, std::floor(std::log10(q))) *
                                       (q / std::pow(10.0, std::floor(std::log10(q))) >= 5   ? 5
                                        : q / std::pow(10.0, std::floor(std::log10(q))) >= 2 ? 2
                                                                                             : 1)
                                 : 0.0;
        const std::string kdat = "fig1_panel" + std::to_string(pi + 1) + "_key.dat";
        std::ostringstream kd;
        kd << "# x y dx dy label: the arrow-scale key (" << unit_label(r) << ")\n"
           << format_g(0.04 * g0.width(), 7, "NaN") << " "
           << format_g(ymax - 1.5 * g0.cell, 7, "NaN") << " " << format_g(ref, 7, "NaN") << " 0 "
           << "\"" << format_g(ref, 3) << " " << (uf == 1.0 ? "cm/interval" : "cm/s") << "\"\n";
        f.data.emplace_back(dat, d.str());
        f.data.emplace_back(sdat, sd.str());
        f.data.emplace_back(kdat, kd.str());
        f.data.emplace_back("fig1_panel" + std::to_string(pi + 1) + "_masked.dat", md.str());
        const std::string sk = std::string("S_").append(std::to_string(pi + 1));
        std::string ks;
        for (int k : p.ks) {
            if (!ks.empty()) ks.push_back(',');
            ks.append(std::to_string(k));
        }
        s << sk << " = " << format_g(scale, 7, "NaN") << "\n";
        s << "set title sprintf('{/Symbol g}_n = %g";
        if (!p.ks.empty())
            s << " (nearest to " << format_g(o.fig1_base, 7, "NaN") << "/2^{" << ks << "})";
        s << ", %d seeds', " << format_g(p.g->gamma_n, 7, "NaN") << ", " << p.g->runs.size()
          << ")\n";
        s << "plot '" << dat << "' using 1:2:($3*" << sk << "):($4*" << sk
          << ") with vectors head size 0.6,20 filled lc rgb 'black', '" << sdat
          << "' using 1:2 with lines dt 2 lc rgb 'grey40', '"
          << "fig1_panel" << pi + 1
          << "_masked.dat' using 1:2 with points pt 1 ps 0.4 lc rgb 'grey70', '" << kdat
          << "' using 1:2:($3*" << sk
          << "):4 with vectors head size 0.6,20 filled lw 2 lc rgb "
             "'red', '"
          << kdat << "' using ($1+$3*" << sk
          << "):2:5 with labels left offset 0.5,0 tc rgb 'red'\n";
    }
    s << "unset multiplot\n";
    f.script = s.str();
    return f;
}

Figure fig2(const AnalysisResults& r) {
    Figure f;
    f.name = "fig2_map";
    const std::size_t n = r.groups.size();
    std::vector<double> lg(n);
    for (std::size_t i = 0; i < n; ++i)
        lg[i] = std::log(r.groups[i].gamma_n);
    auto edges = [&](std::size_t i) {
        double up, down; // log edges above and below gamma_i (groups are descending)
        if (n == 1) return std::pair{lg[0] + std::log(1.1), lg[0] - std::log(1.1)};
        up = i == 0 ? lg[0] + 0.5 * (lg[0] - lg[1]) : 0.5 * (lg[i - 1] + lg[i]);
        down = i + 1 == n ? lg[i] - 0.5 * (lg[i - 1] - lg[i]) : 0.5 * (lg[i] + lg[i + 1]);
        return std::pair{up, down};
    };
    double hmax = 0;
    for (const GammaGroup& g : r.groups)
        hmax = std::max({hmax, std::isfinite(g.h_surface_col) ? g.h_surface_col : 0.0,
                         std::isfinite(g.h_bulk_col) ? g.h_bulk_col : 0.0});
    const Grid& g0 = r.groups.front().pooled.grid;
    const double ymax = std::min(g0.height(), (hmax > 0 ? hmax : g0.height()) + 2 * g0.cell);
    std::ostringstream du, dv, ds;
    const std::string cols =
        "# gamma_lo gamma_hi y_lo y_hi value gamma_n y (value: seed mean, " + unit_label(r) + ")\n";
    du << "# u_x at x = " << format_g(r.options.surface_x, 7, "NaN")
       << " (folded with x = " << format_g(g0.width() - r.options.surface_x, 7, "NaN") << ")\n"
       << cols;
    dv << "# u_y at x = " << format_g(r.options.bulk_x, 7, "NaN")
       << " (folded with x = " << format_g(g0.width() - r.options.bulk_x, 7, "NaN") << ")\n"
       << cols;
    ds << "# gamma_n h_surface_col h_bulk_col (cm)\n";
    std::vector<double> vu, vv;
    for (std::size_t i = 0; i < n; ++i) {
        const GammaGroup& g = r.groups[i];
        const auto [up, down] = edges(i);
        const double cell = g.pooled.grid.cell;
        for (std::size_t k = 0; k < g.ux_surface.y.size(); ++k) {
            const double y = g.ux_surface.y[k];
            if (y > ymax) continue;
            const std::string row =
                format_g(std::exp(down), 7, "NaN") + " " + format_g(std::exp(up), 7, "NaN") + " " +
                format_g(y - 0.5 * cell, 7, "NaN") + " " + format_g(y + 0.5 * cell, 7, "NaN") + " ";
            const double uf = unit_factor(r);
            du << row << format_g(uf * g.ux_surface.mean[k], 7, "NaN") << " "
               << format_g(g.gamma_n, 7, "NaN") << " " << format_g(y, 7, "NaN") << "\n";
            dv << row << format_g(uf * g.uy_bulk.mean[k], 7, "NaN") << " "
               << format_g(g.gamma_n, 7, "NaN") << " " << format_g(y, 7, "NaN") << "\n";
            vu.push_back(uf * g.ux_surface.mean[k]);
            vv.push_back(uf * g.uy_bulk.mean[k]);
        }
        ds << format_g(g.gamma_n, 7, "NaN") << " " << format_g(g.h_surface_col, 7, "NaN") << " "
           << format_g(g.h_bulk_col, 7, "NaN") << "\n";
    }
    f.data.emplace_back("fig2_ux_surface.dat", du.str());
    f.data.emplace_back("fig2_uy_bulk.dat", dv.str());
    f.data.emplace_back("fig2_surface.dat", ds.str());
    const double mu = std::max(quantile_abs(vu, 0.95), 1e-12);
    const double mv = std::max(quantile_abs(vv, 0.95), 1e-12);
    const auto [xa, xb] = gamma_range(r);
    std::ostringstream s;
    s << header(r, f.name,
                "Fig. 2-like: seed-mean displacement (" + unit_label(r) +
                    ") vs height and decreasing gamma_n; white = positive (right/up), black = "
                    "negative; orange: column surface; lines: transitions (red dashed: columns, "
                    "blue dotted: pattern; bar at the top: total interval)",
                1200, 560);
    s << "set multiplot layout 1,2\nset logscale x\nset xrange [" << format_g(xa, 7, "NaN") << ":"
      << format_g(xb, 7, "NaN") << "]\nset yrange [0:" << format_g(ymax, 7, "NaN") << "]\n";
    s << "set palette defined (0 'black', 0.5 'grey50', 1 'white')\nunset key\n";
    s << gamma_tics(r) << "set cblabel '" << esc(unit_label(r)) << "'\n";
    s << "set xlabel '{/Symbol g}_n (decreasing)'\nset ylabel 'y (cm)'\n";
    int obj = 0;
    s << "set title 'u_x at x = " << format_g(r.options.surface_x, 7, "NaN")
      << " (and mirrored)'\n";
    s << "set cbrange [" << format_g(-mu, 7, "NaN") << ":" << format_g(mu, 7, "NaN") << "]\n";
    s << panel_marks(r, Panel::surface, obj, {0.95, 0.88}, false);
    s << "plot 'fig2_ux_surface.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror "
         "fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:2 with linespoints pt 7 "
         "ps 0.4 lc rgb 'orange'\n";
    s << "unset arrow\nunset label\nunset object\n";
    s << "set title 'u_y at x = " << format_g(r.options.bulk_x, 7, "NaN") << " (and mirrored)'\n";
    s << "set cbrange [" << format_g(-mv, 7, "NaN") << ":" << format_g(mv, 7, "NaN") << "]\n";
    s << panel_marks(r, Panel::bulk, obj, {0.95, 0.88}, false);
    s << "plot 'fig2_uy_bulk.dat' using (sqrt($1*$2)):(($3+$4)/2):1:2:3:4:5 with boxxyerror "
         "fs solid 1.0 noborder lc palette, 'fig2_surface.dat' using 1:3 with linespoints pt 7 "
         "ps 0.4 lc rgb 'orange'\n";
    s << "unset multiplot\n";
    f.script = s.str();
    return f;
}

} // namespace

FigureFiles order_parameters_figure(const AnalysisResults& r) {
    Figure f;
    f.name = "order_parameters";
    // The numbers of topology.csv (level point), written as the table writes them, so that the
    // figure shows what the table says; dominance_se is the error dominance_flow fits Q with.
    std::ostringstream d;
    d << "# the seed-pooled flow's order parameters per gamma_n: topology.csv's numbers (level "
         "point), G in g per interval, areas in cm^2, depth in cm; dominance_se propagated from "
         "G_surface_se and G_bulk_se (analysis/transitions/table.hpp dominance_se)\n";
    d << "# gamma_n seeds G_surface G_surface_se G_bulk G_bulk_se area_surface area_bulk "
         "boundary_depth dominance dominance_se\n";
    for (const GammaGroup& g : r.groups) {
        const Topology& t = g.topo;
        d << table_number(g.gamma_n) << " " << g.runs.size();
        for (const double v :
             {t.gamma_surface, t.gamma_surface_se, t.gamma_bulk, t.gamma_bulk_se, t.area_surface,
              t.area_bulk, t.boundary_depth, t.dominance, dominance_se(t)})
            d << " " << table_number(v);
        d << "\n";
    }
    f.data.emplace_back("order_parameters.dat", d.str());
    // The last panel: the series the rows marked on Panel::order_columns fit (the paper's column
    // readings), exactly the points of their step fits (series_point, table.hpp).
    std::vector<const TransitionSpec*> col_rows;
    for (int rank = 0; rank < static_cast<int>(transition_specs().size()); ++rank)
        for (const TransitionSpec& spec : transition_specs())
            if (spec.mark.panel == Panel::order_columns && spec.mark.rank == rank)
                col_rows.push_back(&spec);
    std::ostringstream dc;
    // The panel's y range from the points and their errors (gnuplot's autoscale fails on a
    // panel whose points are all undefined, e.g. one seed per grid value with no column).
    double col_lo = std::numeric_limits<double>::infinity(), col_hi = -col_lo;
    dc << "# the points the column step fits are fitted to, per gamma_n: the seed mean of each "
          "row's per-run value and its error (sd / sqrt(n) over the seeds x t_{0.84, n - 1}), "
          "cm per snapshot interval\n# gamma_n seeds";
    for (const TransitionSpec* spec : col_rows)
        dc << " " << spec->indicator << " " << spec->indicator << "_se";
    dc << "\n";
    for (const GammaGroup& g : r.groups) {
        dc << table_number(g.gamma_n) << " " << g.runs.size();
        for (const TransitionSpec* spec : col_rows) {
            std::vector<double> v;
            for (const std::size_t i : g.runs)
                v.push_back(spec->value(r.runs[i]));
            const CurvePoint p = series_point(*spec, g.gamma_n, g.topo, v);
            dc << " " << table_number(p.y) << " " << table_number(p.se);
            for (const double e : {p.y, p.y - p.se, p.y + p.se})
                if (std::isfinite(e)) {
                    col_lo = std::min(col_lo, e);
                    col_hi = std::max(col_hi, e);
                }
        }
        dc << "\n";
    }
    f.data.emplace_back("order_parameters_columns.dat", dc.str());
    // y ranges from 0 (every quantity is >= 0) to a tenth above the largest value (1 when there
    // is none, where gnuplot would warn of an empty range).
    auto top = [&](auto value) {
        double m = 0;
        for (const GammaGroup& g : r.groups)
            if (const double v = value(g.topo); std::isfinite(v)) m = std::max(m, v);
        return "set yrange [0:" + format_g(m > 0 ? 1.1 * m : 1.0, 7, "NaN") + "]\n";
    };
    const auto [xa, xb] = gamma_range(r);
    std::ostringstream s;
    s << header(r, f.name,
                "order parameters of the seed-pooled flow (topology.csv, level point) against "
                "gamma_n: cell amplitudes G with +-1 se bands, areas of the significant cells, "
                "depth of the surface cells, dominance Q with its +-1 se band; last panel: the "
                "paper's column readings (seed means with their errors); vertical lines and "
                "shaded bands: the step-fit transitions and their 68 % intervals",
                900, 1750);
    // A fixed right margin holds the keys outside the frames, so that the five panels share one
    // x axis whatever their keys' widths.
    s << "set multiplot layout 5,1\nset logscale x\nset xrange [" << format_g(xa, 7, "NaN") << ":"
      << format_g(xb, 7, "NaN") << "]\nset grid\n"
      << gamma_tics(r) << "set rmargin 24\nset key outside right top Left reverse\n"
      << "set xlabel '{/Symbol g}_n (decreasing)'\n";
    // Labels of the marks (ranks 0, 1, 2) near the top of each frame.
    const std::vector<double> label_y = {0.92, 0.82, 0.72};
    const std::string band = " with filledcurves fs transparent solid 0.25 noborder lc rgb ";
    const std::string line = " with linespoints pt 7 ps 0.5 lw 1.5 lc rgb ";
    const char* cs = "'dark-orange'";
    const char* cb = "'steelblue'";
    int obj = 0;
    const std::string reset = "unset arrow\nunset label\nunset object\n";
    s << top([](const Topology& t) {
        return std::max(t.gamma_surface + t.gamma_surface_se, t.gamma_bulk + t.gamma_bulk_se);
    });
    s << "set ylabel 'G (g per interval)'\nset title 'cell amplitudes: G_s (clockwise, at the "
         "surface), G_b (counter-clockwise, bulk)'\n";
    s << panel_marks(r, Panel::order, obj, label_y);
    s << "plot 'order_parameters.dat' using 1:($3-$4):($3+$4)" << band << cs
      << " title 'G_s ± se', '' using 1:3" << line << cs
      << " title 'G_s', '' using 1:($5-$6):($5+$6)" << band << cb
      << " title 'G_b ± se', '' using 1:5" << line << cb << " title 'G_b'\n";
    s << reset;
    s << top([](const Topology& t) { return std::max(t.area_surface, t.area_bulk); });
    s << "set ylabel 'area (cm^2)'\nset title 'areas of the significant cells'\n";
    s << panel_marks(r, Panel::order, obj, label_y);
    s << "plot 'order_parameters.dat' using 1:7" << line << cs << " title 'surface cells', '' "
      << "using 1:8" << line << cb << " title 'bulk cells'\n";
    s << reset;
    s << top([](const Topology& t) { return t.boundary_depth; });
    s << "set ylabel 'depth (cm)'\nset title 'how deep below the surface the surface cells "
         "reach'\n";
    s << panel_marks(r, Panel::order, obj, label_y);
    s << "plot 'order_parameters.dat' using 1:9" << line << cs << " title 'surface cells'\n";
    s << reset;
    s << "set ylabel 'Q'\nset yrange [-1.05:1.05]\nset xzeroaxis lt -1\nset title 'dominance Q = "
         "(G_s - G_b) / (G_s + G_b): > 0 the surface cell outweighs the bulk cell'\n";
    s << panel_marks(r, Panel::order, obj, label_y);
    s << "plot 'order_parameters.dat' using 1:($10-$11):($10+$11)" << band
      << "'grey50' title 'Q ± se', '' using 1:10" << line << "'black' title 'Q'\n";
    s << reset;
    if (!(col_hi > col_lo)) {
        col_lo = std::isfinite(col_lo) ? col_lo - 1 : -1;
        col_hi = col_lo + 2;
    }
    const double pad = 0.05 * (col_hi - col_lo);
    s << "set yrange [" << format_g(col_lo - pad, 7, "NaN") << ":"
      << format_g(col_hi + pad, 7, "NaN") << "]\n";
    s << "set ylabel 'cm per interval'\nset title \"the paper's column "
         "readings: S (u_x, top "
      << format_g(r.options.surface_band, 7, "NaN")
      << " cm at x = " << format_g(r.options.surface_x, 7, "NaN")
      << "), D_{ho} (downward u_y at x = " << format_g(r.options.bulk_x, 7, "NaN") << ")\"\n";
    s << panel_marks(r, Panel::order_columns, obj, label_y);
    s << "plot ";
    for (std::size_t k = 0; k < col_rows.size(); ++k) {
        const std::string c = k % 2 ? cb : cs;
        const std::size_t y = 3 + 2 * k; // the row's mean; its error in the next column
        const std::string label = indicator_label(col_rows[k]->indicator);
        s << (k ? ", " : "") << "'order_parameters_columns.dat' using 1:($" << y << "-$" << y + 1
          << "):($" << y << "+$" << y + 1 << ")" << band << c << " title '" << label
          << " ± se', '' using 1:" << y << line << c << " title '" << label << "'";
    }
    s << (col_rows.empty() ? "NaN notitle" : "") << "\n";
    s << "unset multiplot\n";
    f.script = s.str();
    return f;
}

namespace {

Figure fig_indicators(const AnalysisResults& r) {
    Figure f;
    f.name = "fig_indicators";
    std::ostringstream dr, dm;
    const double uf = unit_factor(r);
    dr << "# gamma_n S S_se D D_se seed run_id W W_se (" << unit_label(r) << ")\n";
    dm << "# gamma_n S_mean S_err D_mean D_err n W_mean W_err (err: sd/sqrt(n) over seeds for n "
          ">= 2, else the run's own standard error; "
       << unit_label(r) << ")\n";
    for (const GammaGroup& g : r.groups) {
        double ss = 0, ss2 = 0, sd = 0, sd2 = 0;
        int ns = 0, nd = 0;
        double se_s = 0, se_d = 0;
        for (std::size_t i : g.runs) {
            const ColumnIndicators& c = r.runs[i].ind;
            dr << format_g(g.gamma_n, 7, "NaN") << " " << format_g(uf * c.S, 7, "NaN") << " "
               << format_g(uf * c.S_se, 7, "NaN") << " " << format_g(uf * c.D, 7, "NaN") << " "
               << format_g(uf * c.D_se, 7, "NaN") << " " << r.runs[i].run.seed << " "
               << r.runs[i].run.id << " " << format_g(uf * r.runs[i].W, 7, "NaN") << " "
               << format_g(uf * r.runs[i].W_se, 7, "NaN") << "\n";
            if (std::isfinite(c.S)) {
                ss += c.S;
                ss2 += c.S * c.S;
                ++ns;
                se_s = c.S_se;
            }
            if (std::isfinite(c.D)) {
                sd += c.D;
                sd2 += c.D * c.D;
                ++nd;
                se_d = c.D_se;
            }
        }
        auto err = [](double s, double s2, int n, double single) {
            if (n >= 2) return std::sqrt(std::max(0.0, (s2 - s * s / n) / (n - 1)) / n);
            return single;
        };
        dm << format_g(g.gamma_n, 7, "NaN") << " " << format_g(uf * (ns ? ss / ns : NAN), 7, "NaN")
           << " " << format_g(uf * err(ss, ss2, ns, se_s), 7, "NaN") << " "
           << format_g(uf * (nd ? sd / nd : NAN), 7, "NaN") << " "
           << format_g(uf * err(sd, sd2, nd, se_d), 7, "NaN") << " " << g.runs.size() << " "
           << format_g(uf * g.W, 7, "NaN") << " " << format_g(uf * g.W_se, 7, "NaN") << "\n";
    }
    f.data.emplace_back("indicators_runs.dat", dr.str());
    f.data.emplace_back("indicators_mean.dat", dm.str());
    const auto [xa, xb] = gamma_range(r);
    std::ostringstream s;
    s << header(r, f.name,
                "roll indicators and wall flow against gamma_n: grey = seeds (own standard "
                "errors), black = seed means (errors over seeds); lines: located transitions",
                900, 1150);
    s << "set multiplot layout 3,1\nset logscale x\nset xrange [" << format_g(xa, 7, "NaN") << ":"
      << format_g(xb, 7, "NaN")
      << "]\nset xzeroaxis lt -1\nset key top right opaque box\nset grid\n"
      << gamma_tics(r);
    const std::string ul = esc(unit_label(r));
    s << "set xlabel '{/Symbol g}_n (decreasing)'\n";
    int obj = 0;
    s << "set ylabel 'S (" << ul << ")'\nset title 'surface-roll indicator S (top "
      << format_g(r.options.surface_band, 7, "NaN")
      << " cm at x = " << format_g(r.options.surface_x, 7, "NaN") << "): > 0 surface rolls'\n";
    s << panel_marks(r, Panel::surface, obj, {0.12, 0.05});
    s << "plot 'indicators_runs.dat' using 1:2:3 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' "
         "title 'seeds', 'indicators_mean.dat' using 1:2:3 with yerrorlines pt 7 lc rgb "
         "'black' title 'seed mean'\n";
    s << "unset arrow\nunset label\nunset object\n";
    s << "set ylabel 'D (" << ul
      << ")'\nset title 'bulk-roll indicator D (downward flow at x "
         "= "
      << format_g(r.options.bulk_x, 7, "NaN") << ", debiased): < 0 bulk rolls'\n";
    s << panel_marks(r, Panel::bulk, obj, {0.12, 0.05});
    s << "plot 'indicators_runs.dat' using 1:4:5 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' "
         "title 'seeds', 'indicators_mean.dat' using 1:4:5 with yerrorlines pt 7 lc rgb "
         "'black' title 'seed mean'\n";
    s << "unset arrow\nunset label\nunset object\n";
    s << "set ylabel 'W (" << ul << ")'\nset title 'wall flow W (mean u_y over the bed at x = "
      << format_g(r.options.bulk_x, 7, "NaN") << "): > 0 up along the walls, < 0 down'\n";
    s << panel_marks(r, Panel::wall, obj, {0.12});
    s << "plot 'indicators_runs.dat' using 1:8:9 with yerrorbars pt 6 ps 0.6 lc rgb 'grey60' "
         "title 'seeds', 'indicators_mean.dat' using 1:7:8 with yerrorlines pt 7 lc rgb "
         "'black' title 'seed mean'\n";
    s << "unset multiplot\n";
    f.script = s.str();
    return f;
}

Figure fig_eta(const AnalysisResults& r) {
    Figure f;
    f.name = "fig_eta";
    std::ostringstream d;
    d << "# blocks (gnuplot index) per (kind, R): gamma_n eta_paper eta_pade eta_exact "
         "eta_engine\n";
    std::vector<std::string> titles;
    for (const char* kind : {"pair", "wall"})
        for (double rad : r.radii) {
            d << "# " << kind << " R = " << format_g(rad, 7, "NaN") << "\n";
            std::vector<const EtaRow*> rows;
            for (const EtaRow& e : r.eta)
                if (e.point == "grid" && e.kind == kind && std::abs(e.r1 - rad) < 1e-12)
                    rows.push_back(&e);
            std::sort(rows.begin(), rows.end(),
                      [](const EtaRow* a, const EtaRow* b) { return a->gamma_n < b->gamma_n; });
            for (const EtaRow* e : rows)
                d << format_g(e->gamma_n, 7, "NaN") << " " << format_g(e->eta_paper, 7, "NaN")
                  << " " << format_g(e->eta_pade, 7, "NaN") << " "
                  << format_g(e->eta_exact, 7, "NaN") << " " << format_g(e->eta_engine, 7, "NaN")
                  << "\n";
            d << "\n\n";
            titles.push_back(std::string(kind) + " R = " + format_g(rad, 7, "NaN"));
        }
    f.data.emplace_back("fig_eta.dat", d.str());
    const auto [xa, xb] = gamma_range(r);
    std::ostringstream s;
    s << header(r, f.name,
                "eta = 1 - eps^2 at v = 2 pi f A: lines exact ODE, dashed paper formula, points "
                "engine collision; red/blue lines: located transitions",
                900, 650);
    s << "set logscale xy\nset xrange [" << format_g(xb, 7, "NaN") << ":" << format_g(xa, 7, "NaN")
      << "]\nset grid\nset key top left opaque box\nset xlabel '{/Symbol g}_n'\nset ylabel "
         "'{/Symbol h} = 1 - {/Symbol e}^2'\n"
      << gamma_tics(r);
    s << "set title sprintf('relative energy loss at v = %.1f cm/s', "
      << format_g(r.eta_setup.v, 7, "NaN") << ")\n";
    int obj = 0;
    for (const auto& [panel, label_y] :
         {std::pair{Panel::surface, 0.1}, std::pair{Panel::bulk, 0.15}})
        if (const TransitionSpec* spec = first_marked(panel))
            s << mark(transition_of(r, spec->key), spec->mark.colour, spec->mark.dash, obj,
                      label_y);
    s << "plot ";
    for (std::size_t i = 0; i < titles.size(); ++i) {
        const int lc = static_cast<int>(i) + 1;
        s << (i ? ", \\\n     " : "") << "'fig_eta.dat' index " << i
          << " using 1:4 with lines lw 2 lc " << lc << " title '" << titles[i] << "', '' index "
          << i << " using 1:2 with lines dt 2 lc " << lc << " notitle, '' index " << i
          << " using 1:5 with points pt 7 ps 0.6 lc " << lc << " notitle";
    }
    // What the line styles mean (the colours name the case, as titled above).
    s << ", \\\n     NaN with lines lw 2 lc rgb 'black' title 'solid: exact ODE', NaN with "
         "lines dt 2 lc rgb 'black' title 'dashed: paper formula', NaN with points pt 7 lc rgb "
         "'black' title 'points: engine collision'";
    s << "\n";
    f.script = s.str();
    return f;
}

Figure fig_particles(const AnalysisResults& r, std::string& note) {
    Figure f;
    f.name = "fig_particles";
    const AnalysisOptions& o = r.options;
    const RunAnalysis* pick = nullptr;
    if (!o.particles_run.empty()) {
        for (const RunAnalysis& a : r.runs)
            if (a.run.id == o.particles_run) pick = &a;
        if (!pick) note = "particles.run '" + o.particles_run + "' not among the runs used; ";
    }
    if (!pick) {
        const double mid =
            std::sqrt(r.groups.front().gamma_n * r.groups.back().gamma_n); // geometric centre
        for (const RunAnalysis& a : r.runs)
            if (!pick || std::abs(std::log(a.run.gamma_n / mid)) <
                             std::abs(std::log(pick->run.gamma_n / mid)))
                pick = &a;
    }
    const ParticlePicture p = load_particles(pick->run);
    std::ostringstream d, w;
    d << "# final state of run " << pick->run.id
      << " (gamma_n = " << format_g(pick->run.gamma_n, 7, "NaN") << ", seed " << pick->run.seed
      << "), container frame: x y r speed (cm, cm/s)\n";
    double ymax = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        d << format_g(p.x[i], 7, "NaN") << " " << format_g(p.y[i], 7, "NaN") << " "
          << format_g(p.r[i], 7, "NaN") << " " << format_g(p.speed[i], 7, "NaN") << "\n";
        ymax = std::max(ymax, p.y[i] + p.r[i]);
    }
    const double width = pick->run.scene.container.width;
    ymax = std::min(ymax + 2.0, 1.5 * width + 10);
    w << "# wall particles: x y r (cm)\n";
    for (std::size_t i = 0; i < p.wx.size(); ++i)
        if (p.wy[i] <= ymax)
            w << format_g(p.wx[i], 7, "NaN") << " " << format_g(p.wy[i], 7, "NaN") << " "
              << format_g(p.wr[i], 7, "NaN") << "\n";
    f.data.emplace_back("fig_particles.dat", d.str());
    f.data.emplace_back("fig_walls.dat", w.str());
    const bool speed = o.particles_colour == "speed";
    const int h = static_cast<int>(800 * (ymax + 2) / (width + 4)) + 80;
    std::ostringstream s;
    s << header(r, f.name,
                "one run's grains at the end of the run, coloured by " +
                    std::string(speed ? "speed (cm/s)" : "radius (cm)") + "; grey: wall particles",
                900, std::min(std::max(h, 300), 2000));
    s << "set size ratio -1\nunset key\nset xrange [-2:" << format_g(width + 2, 7, "NaN")
      << "]\nset yrange [-2:" << format_g(ymax, 7, "NaN")
      << "]\nset xlabel 'x (cm)'\nset ylabel 'y (cm)'\n";
    s << "set palette rgb 33,13,10\nset cblabel '" << (speed ? "speed (cm/s)" : "radius (cm)")
      << "'\n";
    s << "set title sprintf('run %s: {/Symbol g}_n = %g, seed %d', '" << esc(pick->run.id) << "', "
      << format_g(pick->run.gamma_n, 7, "NaN") << ", " << pick->run.seed << ")\n";
    s << "plot 'fig_walls.dat' using 1:2:3 with circles fc rgb 'grey70' fs solid noborder, "
         "'fig_particles.dat' using 1:2:3:"
      << (speed ? 4 : 3) << " with circles lc palette fs solid 0.9 border lc rgb 'grey30'\n";
    f.script = s.str();
    return f;
}

} // namespace

void make_figures(AnalysisResults& r, std::ostream* log) {
    r.figures.clear();
    r.figure_errors = 0;
    fs::create_directories(r.out_dir);
    std::string note;
    std::vector<Figure> figs;
    figs.push_back(fig1(r));
    figs.push_back(fig2(r));
    figs.push_back(order_parameters_figure(r)); // beside the column maps in report.md
    figs.push_back(fig_indicators(r));
    figs.push_back(fig_eta(r));
    figs.push_back(fig_particles(r, note));
    if (!note.empty()) // an option that fell back: said in the report and on the terminal too
        r.warnings.push_back(
            note.substr(0, note.size() - 2) +
            " (the particle picture shows the run nearest the middle of the grid)");
    for (const Figure& f : figs) {
        for (const auto& [name, text] : f.data) {
            std::ofstream(fs::path(r.out_dir) / name) << text;
            r.files.push_back(name);
        }
        std::ofstream(fs::path(r.out_dir) / (f.name + ".gp")) << f.script;
        r.files.push_back(f.name + ".gp");
    }
    GnuplotCheck gc;
    if (!r.options.figures)
        gc.reason = "disabled by the options (figures: false / --no-figures)";
    else
        gc = gnuplot_check();
    if (!gc.ok) {
        r.figures_made = false;
        r.figures_note = gc.reason +
                         "; the data files and gnuplot scripts are written, run "
                         "'gnuplot <name>.gp' in " +
                         r.out_dir + " to make them";
        return;
    }
    r.figures_made = true;
    for (const Figure& f : figs) {
        const std::string png = f.name + ".png";
        std::error_code ec;
        fs::remove(fs::path(r.out_dir) / png, ec);
        const std::string err = run_gnuplot(r.out_dir, f.name + ".gp");
        if (err.empty() && is_png((fs::path(r.out_dir) / png).string())) {
            r.figures.push_back(png);
            r.files.push_back(png);
            if (log) *log << "figure " << png << "\n";
        } else {
            ++r.figure_errors;
            note += (err.empty() ? png + ": no valid PNG written" : err) + "; ";
        }
    }
    r.figures_note = note;
}

} // namespace gs::analysis
