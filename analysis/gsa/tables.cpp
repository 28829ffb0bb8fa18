// Global sensitivity from design and response tables (tables.hpp): grouping by grid point and
// replica, Saltelli groups and Morris trajectories checked whole, replicas averaged, then the
// estimators of estimators.hpp per response; gsa.csv and report.md.
#include "analysis/gsa/tables.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>

#include "analysis/gsa/estimators.hpp"
#include "analysis/output/files.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/csv.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis::gsa {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kHeader = std::numeric_limits<std::size_t>::max();
constexpr std::size_t kNoColumn = std::numeric_limits<std::size_t>::max();

bool parse_number(const std::string& s, double& v) {
    const std::optional<double> x = text::parse_number(s);
    if (x) v = *x;
    return x.has_value();
}

/// A missing response value: an empty cell or nan in any letter case.
bool missing_cell(const std::string& s) {
    if (s.empty()) return true;
    std::string l;
    for (const char c : s)
        l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return l == "nan";
}

[[noreturn]] void fail(const std::string& what) {
    throw InputError(what);
}

/// Where a cell is: "file:line:column" when the table has a source, else "<what> row N, column
/// C" (N the line the row has in a file without blank lines or multi-line cells). `r` a row index
/// or kHeader, `c` a column index or kNoColumn.
std::string where(const Table& t, const std::string& what, std::size_t r, std::size_t c) {
    const std::size_t k = r == kHeader ? 0 : r + 1;
    const std::size_t line = k < t.lines.size() ? t.lines[k] : k + 1;
    const std::string col = c == kNoColumn ? "" : std::to_string(c + 1);
    if (!t.source.empty())
        return t.source + ":" + std::to_string(line) + (col.empty() ? "" : ":" + col);
    return what + (r == kHeader ? " header" : " row " + std::to_string(line)) +
           (col.empty() ? "" : ", column " + col);
}

std::string in_quotes(const std::string& s) {
    return "'" + s + "'";
}

/// Two columns of one name are refused (which one would be meant?).
void unique_columns(const Table& t, const std::string& what) {
    std::map<std::string, std::size_t> seen;
    for (std::size_t c = 0; c < t.header.size(); ++c) {
        const auto [it, added] = seen.emplace(t.header[c], c);
        if (!added)
            fail(where(t, what, kHeader, c) + ": the " + what + " table has two columns named " +
                 in_quotes(t.header[c]) + " (columns " + std::to_string(it->second + 1) + " and " +
                 std::to_string(c + 1) + ")");
    }
}

/// A run of the design: its row, grid label, replica, block, group and step.
struct Run {
    std::size_t row;
    std::string grid, block;
    std::string replica;
    int group = 0, step = 0;
};

/// A factor column: numeric when every cell is a number, nominal when none is (its values are
/// then codes of the sorted distinct levels, used for equality and, in Morris, the sign only).
/// A column mixing the two, or with an empty cell, is refused at its first odd cell.
std::vector<double> column_numbers(const Table& t, std::size_t col, bool& nominal) {
    std::vector<double> out(t.rows.size());
    std::size_t numbers = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (t.rows[r][col].empty())
            fail(where(t, "design", r, col) + ": factor " + in_quotes(t.header[col]) +
                 ": empty cell (every design run needs a value of every factor)");
        double v;
        if (parse_number(t.rows[r][col], v)) ++numbers;
    }
    nominal = numbers == 0;
    if (numbers > 0 && numbers < t.rows.size()) {
        // Point at the first cell of the minority kind (a typo in a numeric column is a text
        // cell among numbers).
        const bool want_number = 2 * numbers >= t.rows.size();
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            double v;
            if (parse_number(t.rows[r][col], v) == want_number) continue;
            fail(where(t, "design", r, col) + ": factor " + in_quotes(t.header[col]) + ": " +
                 in_quotes(t.rows[r][col]) +
                 (want_number ? " is not a finite number (nan and inf are not accepted), but "
                              : " is a number, but ") +
                 std::to_string(want_number ? numbers : t.rows.size() - numbers) + " of the " +
                 std::to_string(t.rows.size()) + " cells of the column are" +
                 (want_number ? "" : " text") +
                 " (a factor column holds numbers only, or text levels only)");
        }
    }
    if (!nominal) {
        for (std::size_t r = 0; r < t.rows.size(); ++r)
            parse_number(t.rows[r][col], out[r]);
        return out;
    }
    std::set<std::string> text;
    for (const auto& row : t.rows)
        text.insert(row[col]);
    const std::vector<std::string> sorted(text.begin(), text.end());
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        out[r] = static_cast<double>(
            std::lower_bound(sorted.begin(), sorted.end(), t.rows[r][col]) - sorted.begin());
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

TableResult gsa_tables(const Table& design_in, const Table& responses_in, const TableOptions& o) {
    TableResult res;
    res.options = o;
    // A UTF-8 byte-order mark before the first header cell (spreadsheets write one) is dropped.
    Table design = design_in, responses = responses_in;
    for (Table* t : {&design, &responses})
        if (!t->header.empty() && t->header[0].rfind("\xEF\xBB\xBF", 0) == 0)
            t->header[0].erase(0, 3);
    const auto& h = design.header;
    const std::string dname = design.source.empty() ? "the design table" : design.source;
    if (h.size() < 5 || h[0] != "id" || h[1] != "seed" || h[2] != "replica" || h[3] != "block")
        fail(dname +
             ": the design table must start with the columns id,seed,replica,block and list at "
             "least one factor after them (as `study design --csv` writes it)");
    if (responses.header.empty() || responses.header[0] != "id")
        fail((responses.source.empty() ? "the response table" : responses.source) +
             ": the response table must start with the column id");
    if (responses.header.size() < 2)
        fail(where(responses, "response", kHeader, kNoColumn) +
             ": the response table has no response column");
    unique_columns(design, "design");
    unique_columns(responses, "response");
    for (std::size_t r = 0; r < design.rows.size(); ++r) {
        if (design.rows[r].size() != h.size())
            fail(where(design, "design", r, kNoColumn) + ": " +
                 std::to_string(design.rows[r].size()) + " fields, the header " +
                 std::to_string(h.size()));
        if (design.rows[r][0].empty()) fail(where(design, "design", r, 0) + ": empty run id");
    }
    res.runs = static_cast<int>(design.rows.size());
    if (design.rows.empty()) fail(dname + ": the design table has no rows");

    // Method from the blocks.
    const std::regex morris_block("T([0-9]{1,9})S([0-9]{1,9})"), ab_block("(AB|BA)([0-9]{1,9})");
    int max_ab = 0, max_step = 0;
    bool any_morris = false, any_saltelli = false;
    for (std::size_t r = 0; r < design.rows.size(); ++r) {
        const auto& row = design.rows[r];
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
            fail(where(design, "design", r, 3) + ": design block " + in_quotes(row[3]) +
                 " is none of A, B, AB<i>, BA<i>, T<t>S<s>");
        }
    }
    if (any_morris && any_saltelli) fail(dname + ": the design mixes Morris and Saltelli blocks");
    res.method = o.method.empty() ? (any_morris     ? "morris"
                                     : any_saltelli ? "saltelli"
                                                    : "rank")
                                  : o.method;
    if (res.method != "morris" && res.method != "saltelli" && res.method != "rank")
        fail("unknown method '" + res.method + "' (expected morris, saltelli or rank)");
    if (res.method == "morris" && !any_morris)
        fail(dname + ": method morris needs a design with blocks T<t>S<s> (a morris sample)");
    if (res.method == "saltelli" && !any_saltelli)
        fail(dname +
             ": method saltelli needs a design with blocks A, B, AB<i> (a saltelli sample)");

    // Factor and grid columns.
    std::vector<std::size_t> fcol;
    if (!o.factors.empty()) {
        for (const std::string& f : o.factors) {
            const auto it = std::find(h.begin() + 4, h.end(), f);
            if (it == h.end())
                fail(dname + ": factor '" + f + "' is not a column of the design table");
            const auto c = static_cast<std::size_t>(it - h.begin());
            if (std::find(fcol.begin(), fcol.end(), c) != fcol.end())
                fail("factor '" + f + "' is named twice");
            fcol.push_back(c);
        }
    } else {
        const std::size_t k = res.method == "saltelli" ? static_cast<std::size_t>(max_ab)
                              : res.method == "morris" ? static_cast<std::size_t>(max_step)
                                                       : h.size() - 4;
        if (k == 0 || k > h.size() - 4)
            fail(dname + ": cannot tell the factors from the blocks; name them with --factors");
        for (std::size_t c = h.size() - k; c < h.size(); ++c)
            fcol.push_back(c);
    }
    const std::size_t k = fcol.size();
    if (res.method == "saltelli" && static_cast<std::size_t>(max_ab) != k)
        fail(dname + ": the design has AB blocks for " + std::to_string(max_ab) + " factors, but " +
             std::to_string(k) + " factors are named");
    std::vector<std::size_t> gcol;
    for (std::size_t c = 4; c < h.size(); ++c)
        if (std::find(fcol.begin(), fcol.end(), c) == fcol.end()) gcol.push_back(c);
    for (const std::size_t c : fcol)
        res.factors.push_back(h[c]);
    for (const std::size_t c : gcol)
        res.grid_keys.push_back(h[c]);
    // Factor values (refusing mixed and empty columns) and which factors are nominal.
    std::vector<std::vector<double>> fnum;
    std::vector<bool> nominal;
    for (const std::size_t c : fcol) {
        bool nom = false;
        fnum.push_back(column_numbers(design, c, nom));
        nominal.push_back(nom);
        if (nom) res.nominal.push_back(h[c]);
    }

    // Responses by id: duplicates must agree.
    std::set<std::string> design_ids;
    for (const auto& row : design.rows)
        design_ids.insert(row[0]);
    std::map<std::string, std::size_t> rrow;
    int merged = 0, unknown = 0;
    std::string first_unknown;
    for (std::size_t r = 0; r < responses.rows.size(); ++r) {
        const auto& row = responses.rows[r];
        if (row.size() != responses.header.size())
            fail(where(responses, "response", r, kNoColumn) + ": " + std::to_string(row.size()) +
                 " fields, the header " + std::to_string(responses.header.size()));
        const auto [it, added] = rrow.emplace(row[0], r);
        if (!added) {
            const auto& prev = responses.rows[it->second];
            for (std::size_t c = 1; c < row.size(); ++c) {
                double a, b;
                const bool same = prev[c] == row[c] ||
                                  (parse_number(prev[c], a) && parse_number(row[c], b) && a == b) ||
                                  (missing_cell(prev[c]) && missing_cell(row[c]));
                if (!same)
                    fail(where(responses, "response", r, c) + ": run " + in_quotes(row[0]) +
                         " is listed twice with different values of " +
                         in_quotes(responses.header[c]) + ": " + in_quotes(prev[c]) + " at " +
                         where(responses, "response", it->second, c) + " and " + in_quotes(row[c]) +
                         " here");
            }
            ++merged;
            continue;
        }
        if (!design_ids.count(row[0])) {
            if (unknown++ == 0)
                first_unknown = in_quotes(row[0]) + " at " + where(responses, "response", r, 0);
        }
    }
    if (merged > 0)
        res.notes.push_back(std::to_string(merged) +
                            " duplicate response rows with the same values were merged");
    if (unknown > 0)
        res.notes.push_back(std::to_string(unknown) +
                            " response ids are not in the design and "
                            "were ignored (the first: " +
                            first_unknown + ")");
    {
        bool any = false;
        for (const auto& id : design_ids)
            any = any || rrow.count(id) > 0;
        if (!any)
            fail("no design run has a response: none of the " + std::to_string(design_ids.size()) +
                 " ids of " + dname + " (e.g. " + in_quotes(design.rows.front()[0]) +
                 ") is an id of " +
                 (responses.source.empty() ? "the response table" : responses.source) +
                 (responses.rows.empty() ? " (it has no rows)"
                                         : " (e.g. " + in_quotes(responses.rows.front()[0]) + ")"));
    }
    // Numeric response columns: a number anywhere makes the column numeric; its empty and nan
    // cells are missing; other text (inf, a word) is refused. No number: categorical.
    std::vector<std::size_t> rcols;
    for (std::size_t c = 1; c < responses.header.size(); ++c) {
        bool numeric = false, text = false;
        std::size_t first_text = 0;
        for (std::size_t r = 0; r < responses.rows.size(); ++r) {
            const std::string& cell = responses.rows[r][c];
            double v;
            if (parse_number(cell, v)) {
                numeric = true;
            } else if (!missing_cell(cell) && !text) {
                text = true;
                first_text = r;
            }
        }
        if (numeric && text)
            fail(where(responses, "response", first_text, c) + ": response " +
                 in_quotes(responses.header[c]) + ": " + in_quotes(responses.rows[first_text][c]) +
                 " is not a finite number, but the column holds numbers (a missing value is an "
                 "empty cell or nan)");
        if (numeric) {
            rcols.push_back(c);
            res.responses.push_back(responses.header[c]);
        } else if (text) {
            res.notes.push_back(
                "response '" + responses.header[c] +
                "' is categorical (text values): no variance-based or rank indices");
        } else {
            res.notes.push_back("response '" + responses.header[c] +
                                "' has no value (every cell empty or nan)");
        }
    }
    if (rcols.empty())
        fail((responses.source.empty() ? "the response table" : responses.source) +
             ": the response table has no numeric response column");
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

    Options eo;
    eo.bootstrap = o.bootstrap;
    eo.confidence = o.confidence;
    eo.seed = o.seed;
    // boot: a bootstrap interval (none with bootstrap = 0: the row says so, lo and hi stay
    // empty in gsa.csv).
    auto emit = [&](const std::string& grid, const std::string& resp, const std::string& factor,
                    const std::string& index, const Interval& v, bool boot) {
        const bool has = !(boot && o.bootstrap == 0);
        res.rows.push_back(
            {grid, resp, factor, index, v.estimate, has ? v.lo : kNaN, has ? v.hi : kNaN, has});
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
                        fail(where(design, "design", run.row, 3) + ": block " + run.block +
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
                fail(dname + ": grid point '" + grid +
                     "': the replicas list different numbers of design points");
            for (std::size_t q = 0; q < pts.size(); ++q)
                for (std::size_t f = 0; f < k; ++f)
                    if (design.rows[rep[q].row][fcol[f]] != design.rows[pts[q].row][fcol[f]] ||
                        rep[q].block != pts[q].block)
                        fail(where(design, "design", pts[q].row, kNoColumn) + " and " +
                             where(design, "design", rep[q].row, kNoColumn) +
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
        const std::string at_grid = grid.empty() ? "" : " at " + grid;

        for (std::size_t rc = 0; rc < rcols.size(); ++rc) {
            const std::string& resp = res.responses[rc];
            // Rank indices on saltelli's A and B points (independent), else on all points; on
            // Morris designs the points of a trajectory are one cluster of the bootstrap.
            RankData rd;
            rd.x.assign(k, {});
            rd.nominal = nominal;
            for (const PointY& p : pts) {
                if (res.method == "saltelli" && p.block != "A" && p.block != "B") continue;
                if (!std::isfinite(p.y[rc])) continue;
                for (std::size_t f = 0; f < k; ++f)
                    rd.x[f].push_back(fnum[f][p.row]);
                rd.y.push_back(p.y[rc]);
                if (res.method == "morris") rd.cluster.push_back(p.group);
            }
            if (rd.y.size() >= 4) {
                const RankIndices ri = rank_indices(rd, eo);
                const bool clustered = !rd.cluster.empty();
                for (std::size_t f = 0; f < k; ++f) {
                    if (nominal[f]) {
                        emit(grid, resp, res.factors[f], "eta2", ri.eta2[f], true);
                        continue;
                    }
                    emit(grid, resp, res.factors[f], "spearman", ri.spearman[f], clustered);
                    emit(grid, resp, res.factors[f], "prcc", ri.prcc[f], clustered);
                }
            } else {
                res.notes.push_back("response '" + resp + "'" + at_grid +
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
                        fail(dname + ": grid point '" + grid + "': Saltelli group " +
                             std::to_string(g) + " lacks some of its blocks A, B, AB1..AB" +
                             std::to_string(k));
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
                    res.notes.push_back("response '" + resp + "'" + at_grid + ": " +
                                        std::to_string(dropped) +
                                        " Saltelli base rows left out (a run without response)");
                if (so.A.size() < 2) {
                    res.notes.push_back("response '" + resp + "'" + at_grid +
                                        ": fewer than 2 complete base rows, no Sobol indices");
                    continue;
                }
                const SaltelliIndices s = saltelli(so, eo);
                for (std::size_t i = 0; i < k; ++i) {
                    emit(grid, resp, res.factors[i], "S1", s.S1[i], true);
                    emit(grid, resp, res.factors[i], "ST", s.ST[i], true);
                }
                if (!s.S2.empty())
                    for (std::size_t i = 0; i < k; ++i)
                        for (std::size_t j = i + 1; j < k; ++j)
                            emit(grid, resp, res.factors[i], "S2:" + res.factors[j], s.S2[i][j],
                                 true);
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
                        fail(dname + ": grid point '" + grid + "': Morris trajectory " +
                             std::to_string(t) + " has " + std::to_string(steps.size()) +
                             " points, not k + 1 = " + std::to_string(k + 1));
                    MorrisTrajectory tr;
                    bool finite = true;
                    for (std::size_t s = 0; s <= k; ++s) {
                        if (steps[s]->step != static_cast<int>(s))
                            fail(dname + ": grid point '" + grid + "': Morris trajectory " +
                                 std::to_string(t) + " lacks step " + std::to_string(s));
                        tr.y.push_back(steps[s]->y[rc]);
                        finite = finite && std::isfinite(steps[s]->y[rc]);
                        if (s == 0) continue;
                        int changed = -1;
                        for (std::size_t f = 0; f < k; ++f)
                            if (design.rows[steps[s]->row][fcol[f]] !=
                                design.rows[steps[s - 1]->row][fcol[f]]) {
                                if (changed >= 0)
                                    fail(where(design, "design", steps[s]->row, kNoColumn) +
                                         ": a Morris step changes more than one factor");
                                changed = static_cast<int>(f);
                            }
                        if (changed < 0)
                            fail(where(design, "design", steps[s]->row, kNoColumn) +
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
                    res.notes.push_back("response '" + resp + "'" + at_grid + ": " +
                                        std::to_string(dropped) +
                                        " Morris trajectories left out (a run without response)");
                if (ts.size() < 2) {
                    res.notes.push_back("response '" + resp + "'" + at_grid +
                                        ": fewer than 2 complete trajectories, no Morris indices");
                    continue;
                }
                const double delta = o.levels / (2.0 * (o.levels - 1));
                const MorrisIndices m = morris(ts, static_cast<int>(k), delta, eo);
                for (std::size_t i = 0; i < k; ++i) {
                    // A nominal factor's step has no sign (its levels have no order): mu and
                    // sigma of signed effects would depend on the level codes, mu* does not.
                    if (!nominal[i]) emit(grid, resp, res.factors[i], "mu", m.mu[i], true);
                    emit(grid, resp, res.factors[i], "mu_star", m.mu_star[i], true);
                    if (!nominal[i]) emit(grid, resp, res.factors[i], "sigma", m.sigma[i], true);
                }
            }
        }
    }
    if (!res.nominal.empty()) {
        std::string names;
        for (const std::string& f : res.nominal)
            names += (names.empty() ? "'" : ", '") + f + "'";
        res.notes.push_back(
            "nominal factors (text levels) " + names +
            ": no Spearman or PRCC (a rank of a level would be an arbitrary code); eta2, the "
            "bias-adjusted share of the response ranks' variance between its levels (~0 without "
            "an effect), instead; they enter the "
            "other factors' PRCC as level indicators" +
            (res.method == "morris" ? "; Morris gives their mu* only (a level change has no sign)"
                                    : ""));
    }
    if (o.bootstrap == 0)
        res.notes.push_back("bootstrap 0: no bootstrap intervals (lo and hi left empty)");
    if (res.method == "morris")
        res.notes.push_back("Morris screening ranks factors (mu*) and flags non-linearity or "
                            "interactions (sigma); it does not apportion variance; rank "
                            "correlation intervals resample whole trajectories");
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
            << text::csv_field(x.index) << "," << format_g(x.estimate, 8) << ",";
        if (x.interval)
            csv << format_g(x.lo, 8) << "," << format_g(x.hi, 8);
        else
            csv << ",";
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
    const std::string boot = r.options.bootstrap == 0
                                 ? "none (bootstrap 0)"
                                 : "percentile bootstrap with " +
                                       std::to_string(r.options.bootstrap) + " resamples (seed " +
                                       std::to_string(r.options.seed) + ")";
    md << "\n- intervals: " << format_g(100 * r.options.confidence, 4) << " %; "
       << (r.method == "rank" ? "spearman and prcc by Fisher z"
           : r.method == "morris"
               ? "every index " + boot + ", for spearman, prcc and eta2 over whole trajectories"
               : "S1, ST, S2 " + boot + ", spearman and prcc by Fisher z")
       << (r.nominal.empty() || r.method == "morris" ? "" : "; eta2 " + boot)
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
            std::stable_sort(rank.begin(), rank.end(), [&](const IndexRow* a, const IndexRow* b) {
                const double va = key == "prcc" ? std::abs(a->estimate) : a->estimate;
                const double vb = key == "prcc" ? std::abs(b->estimate) : b->estimate;
                return (std::isnan(vb) && !std::isnan(va)) || va > vb;
            });
            // Nominal factors have no prcc: listed after the ranked ones, with their eta2.
            if (key == "prcc")
                for (const IndexRow& x : r.rows)
                    if (x.grid == gp && x.response == resp && x.index == "eta2") rank.push_back(&x);
            if (rank.empty()) continue;
            md << "## " << resp << (gp.empty() ? "" : " at " + gp) << "\n\n";
            std::vector<std::string> cols =
                r.method == "saltelli" ? std::vector<std::string>{"S1", "ST", "prcc"}
                : r.method == "morris" ? std::vector<std::string>{"mu_star", "mu", "sigma", "prcc"}
                                       : std::vector<std::string>{"prcc", "spearman"};
            if (!r.nominal.empty()) cols.push_back("eta2");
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
                    if (v && v->interval)
                        md << " " << format_g(v->estimate, 3) << " [" << format_g(v->lo, 3) << ", "
                           << format_g(v->hi, 3) << "] |";
                    else if (v)
                        md << " " << format_g(v->estimate, 3) << " [no interval] |";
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

Table parse_table(const std::string& text_in, const std::string& source) {
    std::string_view text(text_in);
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    text::CsvLines lines;
    std::vector<std::vector<std::string>> rows;
    try {
        rows = text::parse_csv(std::string(text), &lines);
    } catch (const std::runtime_error&) {
        throw InputError(source + ":" + std::to_string(lines.open_quote) +
                         ": a quoted field is not closed (a '\"' is missing)");
    }
    if (rows.empty()) throw InputError(source + ": the file is empty (no header)");
    Table t;
    t.source = source;
    t.header = std::move(rows.front());
    t.rows.assign(std::make_move_iterator(rows.begin() + 1), std::make_move_iterator(rows.end()));
    t.lines = std::move(lines.rows);
    return t;
}

void write_gsa(const TableResult& r, const std::string& dir, const std::string& command) {
    std::vector<std::string> files;
    std::filesystem::create_directories(dir);
    write_text(files, dir, "gsa.csv", gsa_csv(r));
    write_text(files, dir, "report.md", gsa_report(r, command));
}

} // namespace gs::analysis::gsa
