// Global sensitivity from design and response tables (tables.hpp): grouping by grid point and
// replica, Saltelli groups and Morris trajectories checked whole, replicas averaged, then the
// estimators of estimators.hpp per response; gsa.csv and report.md.
#include "analysis/gsa/tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "analysis/gsa/estimators.hpp"
#include "analysis/output/files.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/csv.hpp"

namespace gs::analysis::gsa {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool parse_number(const std::string& s, double& v) {
    if (s.empty()) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(v);
}

[[noreturn]] void fail(const std::string& what) {
    throw InputError("gsa: " + what);
}

/// A run of the design: its row, grid label, replica, block, group and step.
struct Run {
    std::size_t row;
    std::string grid, block;
    std::string replica;
    int group = 0, step = 0;
};

/// Factor values of one column as numbers: numeric text as is, other text by its rank among
/// the column's distinct values (sorted), so that a categorical factor has an order.
std::vector<double> column_numbers(const Table& t, std::size_t col) {
    std::vector<double> out(t.rows.size());
    std::set<std::string> text;
    bool numeric = true;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        double v;
        if (!parse_number(t.rows[r][col], v)) numeric = false;
        text.insert(t.rows[r][col]);
    }
    const std::vector<std::string> sorted(text.begin(), text.end());
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (numeric)
            parse_number(t.rows[r][col], out[r]);
        else
            out[r] = static_cast<double>(
                std::lower_bound(sorted.begin(), sorted.end(), t.rows[r][col]) - sorted.begin());
    }
    return out;
}

/// One design point after averaging replicas: response values per response (NaN: none).
struct PointY {
    std::size_t row; // a representative design row (the first replica's)
    std::string block;
    int group = 0, step = 0;
    std::vector<double> y;
};

} // namespace

TableResult gsa_tables(const Table& design, const Table& responses, const TableOptions& o) {
    TableResult res;
    res.options = o;
    const auto& h = design.header;
    if (h.size() < 5 || h[0] != "id" || h[1] != "seed" || h[2] != "replica" || h[3] != "block")
        fail("the design table must start with the columns id,seed,replica,block and list at "
             "least one factor after them (as `study design --csv` writes it)");
    if (responses.header.empty() || responses.header[0] != "id")
        fail("the response table must start with the column id");
    if (responses.header.size() < 2) fail("the response table has no response column");
    for (std::size_t r = 0; r < design.rows.size(); ++r)
        if (design.rows[r].size() != h.size())
            fail("design row " + std::to_string(r + 2) + " has " +
                 std::to_string(design.rows[r].size()) + " fields, the header " +
                 std::to_string(h.size()));
    res.runs = static_cast<int>(design.rows.size());
    if (design.rows.empty()) fail("the design table has no rows");

    // Method from the blocks.
    const std::regex morris_block("T([0-9]+)S([0-9]+)"), ab_block("(AB|BA)([0-9]+)");
    int max_ab = 0, max_step = 0;
    bool any_morris = false, any_saltelli = false;
    for (const auto& row : design.rows) {
        std::smatch m;
        if (std::regex_match(row[3], m, morris_block)) {
            any_morris = true;
            max_step = std::max(max_step, std::stoi(m[2]));
        } else if (row[3] == "A" || row[3] == "B") {
            any_saltelli = true;
        } else if (std::regex_match(row[3], m, ab_block)) {
            any_saltelli = true;
            max_ab = std::max(max_ab, std::stoi(m[2]));
        } else if (!row[3].empty()) {
            fail("design block '" + row[3] + "' is none of A, B, AB<i>, BA<i>, T<t>S<s>");
        }
    }
    if (any_morris && any_saltelli) fail("the design mixes Morris and Saltelli blocks");
    res.method = o.method.empty() ? (any_morris     ? "morris"
                                     : any_saltelli ? "saltelli"
                                                    : "rank")
                                  : o.method;
    if (res.method != "morris" && res.method != "saltelli" && res.method != "rank")
        fail("unknown method '" + res.method + "' (expected morris, saltelli or rank)");
    if (res.method == "morris" && !any_morris)
        fail("method morris needs a design with blocks T<t>S<s> (a morris sample)");
    if (res.method == "saltelli" && !any_saltelli)
        fail("method saltelli needs a design with blocks A, B, AB<i> (a saltelli sample)");

    // Factor and grid columns.
    std::vector<std::size_t> fcol;
    if (!o.factors.empty()) {
        for (const std::string& f : o.factors) {
            const auto it = std::find(h.begin() + 4, h.end(), f);
            if (it == h.end()) fail("factor '" + f + "' is not a column of the design table");
            fcol.push_back(static_cast<std::size_t>(it - h.begin()));
        }
    } else {
        const std::size_t k = res.method == "saltelli" ? static_cast<std::size_t>(max_ab)
                              : res.method == "morris" ? static_cast<std::size_t>(max_step)
                                                       : h.size() - 4;
        if (k == 0 || k > h.size() - 4)
            fail("cannot tell the factors from the blocks; name them with --factors");
        for (std::size_t c = h.size() - k; c < h.size(); ++c)
            fcol.push_back(c);
    }
    const std::size_t k = fcol.size();
    if (res.method == "saltelli" && static_cast<std::size_t>(max_ab) != k)
        fail("the design has AB blocks for " + std::to_string(max_ab) + " factors, but " +
             std::to_string(k) + " factors are named");
    std::vector<std::size_t> gcol;
    for (std::size_t c = 4; c < h.size(); ++c)
        if (std::find(fcol.begin(), fcol.end(), c) == fcol.end()) gcol.push_back(c);
    for (const std::size_t c : fcol)
        res.factors.push_back(h[c]);
    for (const std::size_t c : gcol)
        res.grid_keys.push_back(h[c]);

    // Responses by id; numeric columns only.
    std::map<std::string, std::size_t> rrow;
    for (std::size_t r = 0; r < responses.rows.size(); ++r) {
        if (responses.rows[r].size() != responses.header.size())
            fail("response row " + std::to_string(r + 2) + " has " +
                 std::to_string(responses.rows[r].size()) + " fields, the header " +
                 std::to_string(responses.header.size()));
        rrow[responses.rows[r][0]] = r;
    }
    std::vector<std::size_t> rcols;
    for (std::size_t c = 1; c < responses.header.size(); ++c) {
        bool numeric = false, text = false;
        for (const auto& row : responses.rows) {
            double v;
            if (parse_number(row[c], v))
                numeric = true;
            else if (!row[c].empty() && row[c] != "nan" && row[c] != "NaN")
                text = true;
        }
        if (numeric && !text) {
            rcols.push_back(c);
            res.responses.push_back(responses.header[c]);
        } else if (text) {
            res.notes.push_back(
                "response '" + responses.header[c] +
                "' is categorical (text values): no variance-based or rank indices");
        }
    }
    if (rcols.empty()) fail("the response table has no numeric response column");
    auto y_of = [&](std::size_t design_row, std::size_t rc) {
        const auto it = rrow.find(design.rows[design_row][0]);
        double v;
        if (it == rrow.end() || !parse_number(responses.rows[it->second][rc], v)) return kNaN;
        return v;
    };

    // Runs grouped by grid point and replica, in file order.
    std::vector<std::string> grid_order;
    std::map<std::string, std::vector<std::string>> replicas_of;
    std::map<std::pair<std::string, std::string>, std::vector<Run>> seq;
    for (std::size_t r = 0; r < design.rows.size(); ++r) {
        const auto& row = design.rows[r];
        std::string label;
        for (const std::size_t c : gcol)
            label += (label.empty() ? "" : ", ") + h[c] + "=" + row[c];
        if (std::find(grid_order.begin(), grid_order.end(), label) == grid_order.end())
            grid_order.push_back(label);
        auto& reps = replicas_of[label];
        if (std::find(reps.begin(), reps.end(), row[2]) == reps.end()) reps.push_back(row[2]);
        Run run{r, label, row[3], row[2]};
        std::smatch m;
        if (std::regex_match(row[3], m, morris_block)) {
            run.group = std::stoi(m[1]);
            run.step = std::stoi(m[2]);
        }
        seq[{label, row[2]}].push_back(run);
        if (rrow.find(row[0]) == rrow.end()) ++res.missing;
    }
    res.grid_points = grid_order;
    if (res.missing > 0)
        res.notes.push_back(std::to_string(res.missing) + " of " + std::to_string(res.runs) +
                            " design runs have no response row (not run, or failed)");

    const std::vector<std::vector<double>> fnum = [&] {
        std::vector<std::vector<double>> v;
        for (const std::size_t c : fcol)
            v.push_back(column_numbers(design, c));
        return v;
    }();
    Options eo;
    eo.bootstrap = o.bootstrap;
    eo.confidence = o.confidence;
    eo.seed = o.seed;
    auto emit = [&](const std::string& grid, const std::string& resp, const std::string& factor,
                    const std::string& index, const Interval& v) {
        res.rows.push_back({grid, resp, factor, index, v.estimate, v.lo, v.hi});
    };

    for (const std::string& grid : grid_order) {
        // Points of each replica: assign Saltelli groups (a new one at each A).
        std::vector<std::vector<PointY>> per_rep;
        for (const std::string& rep : replicas_of[grid]) {
            std::vector<PointY> pts;
            int g = -1, step = 0;
            for (const Run& run : seq[{grid, rep}]) {
                PointY p{run.row, run.block, run.group, run.step, {}};
                if (res.method == "saltelli") {
                    if (run.block == "A") {
                        ++g;
                        step = 0;
                    }
                    if (g < 0)
                        fail("design row " + std::to_string(run.row + 2) + " (block " + run.block +
                             ") comes before the A block of its Saltelli group");
                    p.group = g;
                    p.step = step++;
                } else if (res.method == "rank") {
                    p.group = static_cast<int>(pts.size());
                }
                for (const std::size_t rc : rcols)
                    p.y.push_back(y_of(run.row, rc));
                pts.push_back(std::move(p));
            }
            per_rep.push_back(std::move(pts));
        }
        // Replicas must list the same design points; average their responses.
        std::vector<PointY> pts = per_rep.front();
        for (const auto& rep : per_rep) {
            if (rep.size() != pts.size())
                fail("grid point '" + grid +
                     "': the replicas list different numbers of design points");
            for (std::size_t q = 0; q < pts.size(); ++q)
                for (std::size_t f = 0; f < k; ++f)
                    if (design.rows[rep[q].row][fcol[f]] != design.rows[pts[q].row][fcol[f]] ||
                        rep[q].block != pts[q].block)
                        fail("design rows " + std::to_string(pts[q].row + 2) + " and " +
                             std::to_string(rep[q].row + 2) +
                             ": replicas of one design point differ in their factors");
        }
        for (std::size_t q = 0; q < pts.size(); ++q) {
            for (std::size_t rc = 0; rc < rcols.size(); ++rc) {
                double s = 0;
                int n = 0;
                for (const auto& rep : per_rep) {
                    const PointY& p = rep[q];
                    if (std::isfinite(p.y[rc])) {
                        s += p.y[rc];
                        ++n;
                    }
                }
                pts[q].y[rc] = n > 0 ? s / n : kNaN;
            }
        }
        const std::string where = grid.empty() ? "" : " at " + grid;

        for (std::size_t rc = 0; rc < rcols.size(); ++rc) {
            const std::string& resp = res.responses[rc];
            // Rank correlations on independent points: saltelli's A and B, else all.
            std::vector<std::vector<double>> X(k);
            std::vector<double> Y;
            for (const PointY& p : pts) {
                if (res.method == "saltelli" && p.block != "A" && p.block != "B") continue;
                if (!std::isfinite(p.y[rc])) continue;
                for (std::size_t f = 0; f < k; ++f)
                    X[f].push_back(fnum[f][p.row]);
                Y.push_back(p.y[rc]);
            }
            if (Y.size() >= 4) {
                const auto sp = spearman(X, Y, o.confidence);
                const auto pr = Y.size() > k + 3 ? prcc(X, Y, o.confidence)
                                                 : std::vector<Interval>(k, {kNaN, kNaN, kNaN});
                for (std::size_t f = 0; f < k; ++f) {
                    emit(grid, resp, res.factors[f], "spearman", sp[f]);
                    emit(grid, resp, res.factors[f], "prcc", pr[f]);
                }
            } else {
                res.notes.push_back("response '" + resp + "'" + where +
                                    ": fewer than 4 points, "
                                    "no rank correlations");
            }

            if (res.method == "saltelli") {
                // Complete groups only: A, B, AB1..ABk (and BA1..BAk for all or none).
                std::map<int, std::map<std::string, double>> groups;
                for (const PointY& p : pts)
                    groups[p.group][p.block] = p.y[rc];
                SaltelliOutputs so;
                so.AB.assign(k, {});
                bool second = true;
                for (const auto& [g, b] : groups)
                    for (std::size_t i = 1; i <= k; ++i)
                        second = second && b.count("BA" + std::to_string(i));
                if (second) so.BA.assign(k, {});
                int dropped = 0;
                for (const auto& [g, b] : groups) {
                    bool ok = b.count("A") && b.count("B");
                    for (std::size_t i = 1; i <= k && ok; ++i) {
                        ok = b.count("AB" + std::to_string(i)) > 0;
                        if (second) ok = ok && b.count("BA" + std::to_string(i)) > 0;
                    }
                    if (!ok)
                        fail("grid point '" + grid + "': Saltelli group " + std::to_string(g) +
                             " lacks some of its blocks A, B, AB1..AB" + std::to_string(k));
                    bool finite = true;
                    for (const auto& [name, v] : b)
                        finite = finite && std::isfinite(v);
                    if (!finite) {
                        ++dropped;
                        continue;
                    }
                    so.A.push_back(b.at("A"));
                    so.B.push_back(b.at("B"));
                    for (std::size_t i = 0; i < k; ++i) {
                        so.AB[i].push_back(b.at("AB" + std::to_string(i + 1)));
                        if (second) so.BA[i].push_back(b.at("BA" + std::to_string(i + 1)));
                    }
                }
                if (dropped > 0)
                    res.notes.push_back("response '" + resp + "'" + where + ": " +
                                        std::to_string(dropped) +
                                        " Saltelli base rows left out (a run without response)");
                if (so.A.size() < 2) {
                    res.notes.push_back("response '" + resp + "'" + where +
                                        ": fewer than 2 complete base rows, no Sobol indices");
                    continue;
                }
                const SaltelliIndices s = saltelli(so, eo);
                for (std::size_t i = 0; i < k; ++i) {
                    emit(grid, resp, res.factors[i], "S1", s.S1[i]);
                    emit(grid, resp, res.factors[i], "ST", s.ST[i]);
                }
                if (!s.S2.empty())
                    for (std::size_t i = 0; i < k; ++i)
                        for (std::size_t j = i + 1; j < k; ++j)
                            emit(grid, resp, res.factors[i], "S2:" + res.factors[j], s.S2[i][j]);
            } else if (res.method == "morris") {
                std::map<int, std::vector<const PointY*>> traj;
                for (const PointY& p : pts)
                    traj[p.group].push_back(&p);
                std::vector<MorrisTrajectory> ts;
                int dropped = 0;
                for (auto& [t, steps] : traj) {
                    std::sort(steps.begin(), steps.end(),
                              [](const PointY* a, const PointY* b) { return a->step < b->step; });
                    if (steps.size() != k + 1)
                        fail("grid point '" + grid + "': Morris trajectory " + std::to_string(t) +
                             " has " + std::to_string(steps.size()) +
                             " points, not k + 1 = " + std::to_string(k + 1));
                    MorrisTrajectory tr;
                    bool finite = true;
                    for (std::size_t s = 0; s <= k; ++s) {
                        if (steps[s]->step != static_cast<int>(s))
                            fail("grid point '" + grid + "': Morris trajectory " +
                                 std::to_string(t) + " lacks step " + std::to_string(s));
                        tr.y.push_back(steps[s]->y[rc]);
                        finite = finite && std::isfinite(steps[s]->y[rc]);
                        if (s == 0) continue;
                        int changed = -1;
                        for (std::size_t f = 0; f < k; ++f)
                            if (design.rows[steps[s]->row][fcol[f]] !=
                                design.rows[steps[s - 1]->row][fcol[f]]) {
                                if (changed >= 0)
                                    fail("design row " + std::to_string(steps[s]->row + 2) +
                                         ": a Morris step changes more than one factor");
                                changed = static_cast<int>(f);
                            }
                        if (changed < 0)
                            fail("design row " + std::to_string(steps[s]->row + 2) +
                                 ": a Morris step changes no factor");
                        tr.factor.push_back(changed);
                        const auto cf = static_cast<std::size_t>(changed);
                        tr.sign.push_back(
                            fnum[cf][steps[s]->row] > fnum[cf][steps[s - 1]->row] ? 1.0 : -1.0);
                    }
                    if (!finite) {
                        ++dropped;
                        continue;
                    }
                    ts.push_back(std::move(tr));
                }
                if (dropped > 0)
                    res.notes.push_back("response '" + resp + "'" + where + ": " +
                                        std::to_string(dropped) +
                                        " Morris trajectories left out (a run without response)");
                if (ts.size() < 2) {
                    res.notes.push_back("response '" + resp + "'" + where +
                                        ": fewer than 2 complete trajectories, no Morris indices");
                    continue;
                }
                const double delta = o.levels / (2.0 * (o.levels - 1));
                const MorrisIndices m = morris(ts, static_cast<int>(k), delta, eo);
                for (std::size_t i = 0; i < k; ++i) {
                    emit(grid, resp, res.factors[i], "mu", m.mu[i]);
                    emit(grid, resp, res.factors[i], "mu_star", m.mu_star[i]);
                    emit(grid, resp, res.factors[i], "sigma", m.sigma[i]);
                }
            }
        }
    }
    if (res.method == "morris")
        res.notes.push_back("Morris screening ranks factors (mu*) and flags non-linearity or "
                            "interactions (sigma); it does not apportion variance");
    if (res.method == "rank")
        res.notes.push_back("rank correlations measure monotone association only; a factor "
                            "acting non-monotonically or through interactions can show none");
    return res;
}

std::string gsa_csv(const TableResult& r) {
    const bool grid = !r.grid_keys.empty();
    std::ostringstream csv;
    csv << "response,factor,index,estimate,lo,hi" << (grid ? ",grid" : "") << "\n";
    for (const IndexRow& x : r.rows) {
        csv << text::csv_field(x.response) << "," << text::csv_field(x.factor) << ","
            << text::csv_field(x.index) << "," << format_g(x.estimate, 8) << ","
            << format_g(x.lo, 8) << "," << format_g(x.hi, 8);
        if (grid) csv << "," << text::csv_field(x.grid);
        csv << "\n";
    }
    return csv.str();
}

std::string gsa_report(const TableResult& r, const std::string& command) {
    const bool grid = !r.grid_keys.empty();
    // Ranking key per method: ST (saltelli), mu_star (morris), |prcc| (rank).
    const std::string key = r.method == "saltelli" ? "ST"
                            : r.method == "morris" ? "mu_star"
                                                   : "prcc";
    std::ostringstream md;
    md << "# Global sensitivity (" << r.method << ")\n\n"
       << "Written by " << analysis_stamp() << " from `" << command << "`.\n\n"
       << "- design: " << r.runs << " runs, " << r.factors.size() << " factors (" <<
        [&] {
            std::string s;
            for (const auto& f : r.factors)
                s += (s.empty() ? "" : ", ") + f;
            return s;
        }()
       << ")" << (grid ? ", grid keys: " : "");
    for (std::size_t g = 0; g < r.grid_keys.size(); ++g)
        md << (g ? ", " : "") << r.grid_keys[g];
    md << "\n- intervals: " << format_g(100 * r.options.confidence, 4) << " %"
       << (r.method == "rank"
               ? " (Fisher z)"
               : ", percentile bootstrap with " + std::to_string(r.options.bootstrap) +
                     " resamples (seed " + std::to_string(r.options.seed) + ")")
       << "; replicas of a design point averaged\n";
    if (r.method == "morris")
        md << "- Morris levels " << r.options.levels
           << ", Delta = " << format_g(r.options.levels / (2.0 * (r.options.levels - 1)), 6)
           << " (elementary effects per unit of each factor's normalised range)\n";
    md << "\n";
    for (const std::string& gp : r.grid_points)
        for (const std::string& resp : r.responses) {
            std::vector<const IndexRow*> rank;
            for (const IndexRow& x : r.rows)
                if (x.grid == gp && x.response == resp && x.index == key) rank.push_back(&x);
            if (rank.empty()) continue;
            std::stable_sort(rank.begin(), rank.end(), [&](const IndexRow* a, const IndexRow* b) {
                const double va = key == "prcc" ? std::abs(a->estimate) : a->estimate;
                const double vb = key == "prcc" ? std::abs(b->estimate) : b->estimate;
                return (std::isnan(vb) && !std::isnan(va)) || va > vb;
            });
            md << "## " << resp << (gp.empty() ? "" : " at " + gp) << "\n\n";
            std::vector<std::string> cols =
                r.method == "saltelli" ? std::vector<std::string>{"S1", "ST", "prcc"}
                : r.method == "morris" ? std::vector<std::string>{"mu_star", "mu", "sigma", "prcc"}
                                       : std::vector<std::string>{"prcc", "spearman"};
            md << "| rank | factor |";
            for (const auto& c : cols)
                md << " " << c << " [CI] |";
            md << "\n|---|---|";
            for (std::size_t c = 0; c < cols.size(); ++c)
                md << "---|";
            md << "\n";
            int n = 0;
            for (const IndexRow* x : rank) {
                md << "| " << ++n << " | " << x->factor << " |";
                for (const auto& c : cols) {
                    const IndexRow* v = nullptr;
                    for (const IndexRow& y : r.rows)
                        if (y.grid == gp && y.response == resp && y.factor == x->factor &&
                            y.index == c)
                            v = &y;
                    if (v)
                        md << " " << format_g(v->estimate, 3) << " [" << format_g(v->lo, 3) << ", "
                           << format_g(v->hi, 3) << "] |";
                    else
                        md << " |";
                }
                md << "\n";
            }
            md << "\n";
        }
    if (!r.notes.empty()) {
        md << "## Notes\n\n";
        for (const std::string& n : r.notes)
            md << "- " << n << "\n";
    }
    return md.str();
}

void write_gsa(const TableResult& r, const std::string& dir, const std::string& command) {
    std::vector<std::string> files;
    std::filesystem::create_directories(dir);
    write_text(files, dir, "gsa.csv", gsa_csv(r));
    write_text(files, dir, "report.md", gsa_report(r, command));
}

} // namespace gs::analysis::gsa
