// The outputs of the sensitivity-global kind (see global_study.hpp): gsa.csv, classes.csv,
// sequence.csv, the scatter and class-map figures and report.md.
#include "analysis/gsa/global_study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <tuple>

#include "analysis/accuracy/common.hpp"
#include "analysis/gsa/global_common.hpp"
#include "analysis/output/files.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/text/csv.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis::gsa {

namespace layout = engine::layout;
namespace fs = std::filesystem;
using detail::column;
using detail::grid_label;
using detail::parse_number;
using detail::read_table;
using detail::read_text;
using engine::io::RunFileReader;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A file-name stem of a response name: letters, digits and '_'.
std::string stem(const std::string& name) {
    std::string s;
    for (const char c : name) {
        const bool ok = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
        if (ok)
            s += c;
        else if (!s.empty() && s.back() != '_')
            s += '_';
    }
    while (!s.empty() && s.back() == '_')
        s.pop_back();
    return s.empty() ? "response" : s;
}

std::string gp_quote(const std::string& s) {
    std::string o = "'";
    for (const char c : s)
        o += c == '\'' ? std::string("''") : std::string(1, c);
    return o + "'";
}
} // namespace

void write_global(GlobalStudy& st, std::ostream* log) {
    const TableResult& res = st.result;
    fs::create_directories(st.out_dir);
    auto put = [&](const std::string& name, const std::string& text) {
        write_text(st.files, st.out_dir, name, text);
    };
    put("gsa.csv", gsa_csv(res));
    const bool grid = !res.grid_keys.empty();
    {
        std::string c = text::csv_row(
            {"response", "factor", "bin", "lo", "hi", "runs", "class", "count", "fraction"});
        if (grid) c.insert(c.size() - 1, ",grid");
        for (const ClassRow& r : st.classes) {
            std::vector<std::string> row = {r.response,
                                            r.factor,
                                            r.bin,
                                            format_g(r.lo, 10, ""),
                                            format_g(r.hi, 10, ""),
                                            std::to_string(r.runs),
                                            r.cls,
                                            std::to_string(r.count),
                                            format_g(r.fraction, 6)};
            if (grid) row.push_back(r.grid);
            c += text::csv_row(row);
        }
        put("classes.csv", c);
    }
    if (st.has_sequence) put("sequence.csv", sequence_csv(st.sequence));

    // Scatter figures: scatter.dat, one gnuplot index per grid point; per numeric response one
    // script with a panel per factor.
    std::vector<std::string> scripts;
    std::vector<std::size_t> fcol, gcol;
    for (const std::string& f : res.factors)
        fcol.push_back(column(st.design, f));
    for (const std::string& g : res.grid_keys)
        gcol.push_back(column(st.design, g));
    std::vector<std::size_t> rcol;
    for (const std::string& r : res.responses)
        rcol.push_back(column(st.table, r));
    std::map<std::string, std::size_t> rrow;
    for (std::size_t r = 0; r < st.table.rows.size(); ++r)
        rrow[st.table.rows[r][0]] = r;
    // Text factors as codes 0 .. m-1 (sorted values), with their tick labels.
    std::vector<std::vector<std::string>> codes(fcol.size());
    std::vector<bool> logx(fcol.size(), false);
    for (std::size_t f = 0; f < fcol.size(); ++f) {
        std::set<std::string> vals;
        bool numeric = true;
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (const auto& row : st.design.rows) {
            double x = 0;
            vals.insert(row[fcol[f]]);
            if (parse_number(row[fcol[f]], x)) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            } else {
                numeric = false;
            }
        }
        if (!numeric) codes[f].assign(vals.begin(), vals.end());
        logx[f] = numeric && lo > 0 && hi >= 10 * lo;
    }
    if (!res.responses.empty()) {
        std::ostringstream d;
        d << "# scatter data of " << st.dir << ": one index per grid point; columns: ";
        for (const std::string& f : res.factors)
            d << f << " ";
        for (const std::string& r : res.responses)
            d << r << " ";
        d << "(text factors as the codes of their sorted values)\n";
        for (const std::string& gp : res.grid_points) {
            d << "# grid point: " << (gp.empty() ? "(none)" : gp) << "\n";
            std::set<std::string> ids;
            for (std::size_t r = 0; r < st.design.rows.size(); ++r) {
                const auto& row = st.design.rows[r];
                if (grid_label(st.design, gcol, r) != gp || !ids.insert(row[0]).second) continue;
                for (std::size_t f = 0; f < fcol.size(); ++f) {
                    if (codes[f].empty())
                        d << row[fcol[f]] << " ";
                    else
                        d << (std::find(codes[f].begin(), codes[f].end(), row[fcol[f]]) -
                              codes[f].begin())
                          << " ";
                }
                const auto it = rrow.find(row[0]);
                for (const std::size_t c : rcol) {
                    const std::string v = it == rrow.end() ? "" : st.table.rows[it->second][c];
                    d << (v.empty() || v == "nan" ? "NaN" : v) << " ";
                }
                d << "\n";
            }
            d << "\n\n";
        }
        put("scatter.dat", d.str());
        const std::size_t k = fcol.size();
        const std::size_t cols = std::min<std::size_t>(3, k), rows = (k + 2) / 3;
        std::set<std::string> used;
        for (std::size_t r = 0; r < res.responses.size(); ++r) {
            std::string name = "fig_scatter_" + stem(res.responses[r]);
            while (!used.insert(name).second)
                name += "_";
            std::ostringstream g;
            g << "# " << res.responses[r] << " against each factor, one colour per grid point; "
              << "re-run in this folder with: gnuplot " << name << ".gp\n"
              << "set terminal pngcairo size " << 420 * cols << "," << 340 * rows
              << " noenhanced font 'Sans,9'\nset output '" << name << ".png'\n"
              << "set multiplot layout " << rows << "," << cols << " title "
              << gp_quote(res.responses[r] + " (" + res.method + " design, " + st.dir + ")")
              << "\nset grid\nset key below\n";
            for (std::size_t f = 0; f < k; ++f) {
                g << "unset logscale x\nunset xtics\nset xtics\nset autoscale x\n";
                if (logx[f]) g << "set logscale x\n";
                if (!codes[f].empty()) {
                    g << "set xrange [-0.5:" << codes[f].size() - 0.5 << "]\nset xtics (";
                    for (std::size_t c = 0; c < codes[f].size(); ++c)
                        g << (c ? ", " : "") << gp_quote(codes[f][c]) << " " << c;
                    g << ")\n";
                }
                g << "set xlabel " << gp_quote(res.factors[f]) << "\nset ylabel "
                  << gp_quote(res.responses[r]) << "\nplot ";
                for (std::size_t p = 0; p < res.grid_points.size(); ++p)
                    g << (p ? ", " : "") << "'scatter.dat' index " << p << " using " << f + 1 << ":"
                      << k + r + 1 << " with points pt 7 ps 0.9 lc " << p + 1 << " title "
                      << gp_quote(res.grid_points[p].empty() ? "runs" : res.grid_points[p]);
                g << "\n";
            }
            g << "unset multiplot\n";
            put(name + ".gp", g.str());
            scripts.push_back(name);
        }
    }
    // Class maps: per categorical response one figure, a panel per grid point, the runs over
    // the two top factors coloured by class.
    {
        std::vector<std::string> cat;
        for (const ClassMap& cm : st.maps)
            if (std::find(cat.begin(), cat.end(), cm.response) == cat.end())
                cat.push_back(cm.response);
        for (const std::string& resp : cat) {
            std::vector<const ClassMap*> maps;
            std::set<std::string> classes;
            for (const ClassMap& cm : st.maps)
                if (cm.response == resp) {
                    maps.push_back(&cm);
                    classes.insert(cm.cls.begin(), cm.cls.end());
                }
            const std::vector<std::string> cl(classes.begin(), classes.end());
            const std::string name = "fig_classes_" + stem(resp);
            std::ostringstream d;
            d << "# " << resp << ": runs over the two top factors of each grid point; one index "
              << "per (grid point, class), classes ";
            for (const std::string& c : cl)
                d << "'" << c << "' ";
            d << "\n";
            for (const ClassMap* cm : maps)
                for (const std::string& c : cl) {
                    d << "# " << (cm->grid.empty() ? "(no grid)" : cm->grid) << ", " << c << "\n";
                    for (std::size_t i = 0; i < cm->cls.size(); ++i)
                        if (cm->cls[i] == c)
                            d << format_g(cm->x[i], 10, "NaN") << " "
                              << format_g(cm->y[i], 10, "NaN") << "\n";
                    d << "NaN NaN\n\n\n"; // every index non-empty, so the numbering holds
                }
            put(name + ".dat", d.str());
            const std::size_t n = maps.size(), cols = std::min<std::size_t>(3, n),
                              rows = (n + 2) / 3;
            std::ostringstream g;
            g << "# " << resp << " over the two top factors per grid point; re-run in this "
              << "folder with: gnuplot " << name << ".gp\n"
              << "set terminal pngcairo size " << 440 * cols << "," << 360 * rows
              << " noenhanced font 'Sans,9'\nset output '" << name << ".png'\n"
              << "set multiplot layout " << rows << "," << cols << " title "
              << gp_quote(resp + " (" + st.dir + ")") << "\nset grid\nset key below\n";
            for (std::size_t p = 0; p < n; ++p) {
                const ClassMap& cm = *maps[p];
                g << "unset logscale\nset autoscale\nset xtics autofreq\nset ytics autofreq\n";
                for (const auto& [axis, ticks, vals] : {std::tuple{"x", &cm.row_ticks, &cm.x},
                                                        std::tuple{"y", &cm.col_ticks, &cm.y}}) {
                    if (!ticks->empty()) {
                        g << "set " << axis << "range [-0.5:" << ticks->size() - 0.5 << "]\nset "
                          << axis << "tics (";
                        for (std::size_t c = 0; c < ticks->size(); ++c)
                            g << (c ? ", " : "") << gp_quote((*ticks)[c]) << " " << c;
                        g << ")\n";
                    } else if (!vals->empty()) {
                        const auto [lo, hi] = std::minmax_element(vals->begin(), vals->end());
                        if (*lo > 0 && *hi >= 10 * *lo) g << "set logscale " << axis << "\n";
                    }
                }
                g << "set title " << gp_quote(cm.grid.empty() ? "runs" : cm.grid) << "\nset xlabel "
                  << gp_quote(cm.row_factor) << "\nset ylabel " << gp_quote(cm.col_factor)
                  << "\nplot ";
                for (std::size_t c = 0; c < cl.size(); ++c)
                    g << (c ? ", " : "") << "'" << name << ".dat' index " << p * cl.size() + c
                      << " using 1:2 with points pt 7 ps 1.2 lc " << c + 1 << " title "
                      << gp_quote(cl[c]);
                g << "\n";
            }
            g << "unset multiplot\n";
            put(name + ".gp", g.str());
            scripts.push_back(name);
        }
    }
    st.figures_note = accuracy::render(st.out_dir, scripts, st.options.figures, st.files, log);

    // report.md
    std::ostringstream m;
    m << "# Global sensitivity study: " << st.dir << "\n\n"
      << analysis_stamp() << ". Design: `" << (fs::path(st.dir) / layout::kDesignCsv).string()
      << "`, " << res.runs << " design rows, " << (st.runs + st.failed + st.missing)
      << " distinct runs: " << st.runs << " complete, " << st.failed << " failed, " << st.missing
      << " missing (not run yet, or not found). Method " << res.method << ", factors ";
    for (std::size_t f = 0; f < res.factors.size(); ++f)
        m << (f ? ", " : "") << "`" << res.factors[f] << "`";
    if (grid) {
        m << "; grid keys ";
        for (std::size_t g = 0; g < res.grid_keys.size(); ++g)
            m << (g ? ", " : "") << "`" << res.grid_keys[g] << "`";
        m << " (indices per grid point)";
    }
    m << ".\n\nResponses (`responses.csv`: id and one column per response; failed and missing "
         "runs empty): ";
    for (std::size_t r = 0; r < st.responses.size(); ++r)
        m << (r ? ", " : "") << "`" << st.responses[r].name << "`";
    m << ". The indices in `gsa.csv` are computed from `design.csv` and `responses.csv` as "
         "`study gsa` computes them; this command reproduces `gsa.csv` byte for byte:\n\n"
         "```sh\n"
      << st.gsa_command << "\n```\n\n## Indices\n\n";
    // The tables of study gsa's report, one heading level down.
    std::istringstream gr(gsa_report(res, st.gsa_command));
    std::string line;
    bool first = true, blank = true;
    while (std::getline(gr, line)) {
        if (first) { // its title and stamp are replaced by the lines above
            first = false;
            continue;
        }
        if (line.rfind("Written by", 0) == 0) continue;
        if (line.empty() && blank) continue;
        blank = line.empty();
        m << (line.rfind('#', 0) == 0 ? "#" : "") << line << "\n";
    }
    m << (blank ? "" : "\n") << "## Categorical responses: class fractions\n\n";
    if (st.classes.empty()) {
        m << "No categorical response with a value.\n\n";
    } else {
        m << "`classes.csv`: per categorical response, grid point, factor and factor bin ("
          << st.options.class_bins
          << " quantile bins of the runs' values, or one bin per value for factors with at most "
             "that many values), the runs in the bin and the fraction of each class. The class "
             "map below shows, over the two factors ranked first, the majority class of each "
             "pair of bins with its count of the runs there.\n\n";
        for (const ClassMap& cm : st.maps) {
            m << "### " << cm.response << (cm.grid.empty() ? "" : " at " + cm.grid) << "\n\n"
              << "Factors ranked by " << cm.ranked_by << ": rows `" << cm.row_factor
              << "`, columns `" << cm.col_factor << "`.\n\n| " << cm.row_factor << " \\ "
              << cm.col_factor << " |";
            for (const std::string& b : cm.col_bins)
                m << " " << b << " |";
            m << "\n|---|";
            for (std::size_t b = 0; b < cm.col_bins.size(); ++b)
                m << "---|";
            m << "\n";
            for (std::size_t a = 0; a < cm.row_bins.size(); ++a) {
                m << "| " << cm.row_bins[a] << " |";
                for (const std::string& c : cm.cells[a])
                    m << " " << c << " |";
                m << "\n";
            }
            m << "\n";
        }
    }
    if (st.has_sequence) m << sequence_report(st.sequence, 10);
    m << "## Figures\n\n";
    for (const std::string& f : st.files)
        if (f.ends_with(".png")) m << "![" << f << "](" << f << ")\n\n";
    m << "Per numeric response `fig_scatter_<response>.png`: the response against each factor "
         "(text factors at the codes of their sorted values), one colour per grid point; data "
         "`scatter.dat`, scripts `fig_scatter_*.gp`. Per categorical response "
         "`fig_classes_<response>.png`: the runs over the two factors of its class map, one "
         "panel per grid point, one colour per class.";
    if (!st.figures_note.empty()) m << " Figures: " << st.figures_note;
    m << "\n\n";
    if (!st.notes.empty() || !st.failures.empty() || !st.left_out.empty()) {
        m << "## Runs and responses left out\n\n";
        for (const std::string& n : st.notes)
            m << "- " << n << "\n";
        for (const std::string& f : st.failures)
            m << "- " << (f.find(": missing (") != std::string::npos ? "" : "failed ") << "run "
              << f << "\n";
        for (const LeftOut& l : st.left_out)
            m << "- " << l.path << ": " << l.reason << "\n";
        m << "\n";
    }
    m << "## Options\n\n"
      << option_line(st.options) << "\n\nIndices: method "
      << (st.gsa.method.empty() ? res.method + " (from the blocks)" : st.gsa.method)
      << ", Morris levels " << st.gsa.levels << ", bootstrap " << st.gsa.bootstrap
      << " resamples, seed " << st.gsa.seed << ", confidence "
      << format_roundtrip(st.gsa.confidence) << ".\n\n## Files\n\n";
    st.files.push_back("report.md");
    for (const std::string& f : st.files)
        m << "- `" << f << "`\n";
    st.files.pop_back();
    put("report.md", m.str());
}

} // namespace gs::analysis::gsa
