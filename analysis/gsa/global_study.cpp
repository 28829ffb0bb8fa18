// The study analysis kind sensitivity-global (see global_study.hpp): responses.csv from the run
// files, gsa.csv from analysis/gsa/tables on design.csv and responses.csv as read back from
// disk (so `study gsa` on the two files gives the same bytes), classes.csv, figures, report.md.
#include "analysis/gsa/global_study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <tuple>

#include "analysis/accuracy/common.hpp"
#include "analysis/output/files.hpp"
#include "analysis/run/observables.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/csv.hpp"

namespace gs::analysis::gsa {

namespace layout = engine::layout;
namespace fs = std::filesystem;
using engine::io::RunFileReader;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The shortest of %.15g, %.16g, %.17g that reads back as v.
std::string shortest(double v) {
    char b[40];
    for (int p = 15; p <= 17; ++p) {
        std::snprintf(b, sizeof b, "%.*g", p, v);
        if (std::strtod(b, nullptr) == v) break;
    }
    return b;
}

std::string number_cell(double v) {
    return std::isfinite(v) ? shortest(v) : "";
}

bool parse_number(const std::string& s, double& v) {
    if (s.empty()) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(v);
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Table read_table(const fs::path& p, const std::string& what) {
    if (!fs::exists(p)) throw InputError(p.string() + ": no " + what + " file");
    std::vector<std::vector<std::string>> rows;
    try {
        rows = text::parse_csv(read_text(p));
    } catch (const std::exception& e) {
        throw InputError(p.string() + ": " + e.what());
    }
    if (rows.empty()) throw InputError(p.string() + ": the " + what + " file is empty");
    Table t;
    t.header = rows.front();
    t.rows.assign(rows.begin() + 1, rows.end());
    return t;
}

/// Splits a trailing "[i]" off s.
bool split_index(std::string& s, long& index, const std::string& name) {
    if (s.empty() || s.back() != ']') return false;
    const auto open = s.rfind('[');
    if (open == std::string::npos) throw InputError("response '" + name + "': unbalanced ']'");
    const std::string num = s.substr(open + 1, s.size() - open - 2);
    char* end = nullptr;
    index = std::strtol(num.c_str(), &end, 10);
    if (num.empty() || end != num.c_str() + num.size())
        throw InputError("response '" + name + "': expected an integer index in [...], got '" +
                         num + "'");
    s.erase(open);
    return true;
}

/// The value of element `index` (negative: from the end) of v, or NaN.
double element(const std::vector<double>& v, bool indexed, long index) {
    if (!indexed) return v.size() == 1 ? v.front() : kNaN;
    const long n = static_cast<long>(v.size());
    const long i = index < 0 ? n + index : index;
    return i >= 0 && i < n ? v[static_cast<std::size_t>(i)] : kNaN;
}

std::string grid_label(const Table& d, const std::vector<std::size_t>& gcol, std::size_t row) {
    std::string label;
    for (const std::size_t c : gcol)
        label += (label.empty() ? "" : ", ") + d.header[c] + "=" + d.rows[row][c];
    return label;
}

std::size_t column(const Table& t, const std::string& name) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    if (it == t.header.end()) throw InputError("gsa: no column '" + name + "'");
    return static_cast<std::size_t>(it - t.header.begin());
}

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

/// Numbers as written on the command line: the shortest text that reads back as v.
std::string arg(double v) {
    return shortest(v);
}

int sweep_levels(const std::string& dir) {
    const fs::path p = fs::path(dir) / layout::kSweepCopy;
    if (!fs::exists(p)) return 4;
    try {
        const YAML::Node n = YAML::Load(read_text(p));
        if (n.IsMap() && n["sample"] && n["sample"].IsMap() && n["sample"]["levels"])
            return n["sample"]["levels"].as<int>();
    } catch (const YAML::Exception&) {
    }
    return 4;
}

/// The sampled factors of the study's sweep copy (the keys of sample.factors, in file order),
/// so that a grid axis crossed with a rank design (random, lhs, quasi-random) stays a grid axis
/// instead of being taken for a factor; empty when the copy is missing or has no factors.
std::vector<std::string> sweep_factors(const std::string& dir) {
    std::vector<std::string> out;
    const fs::path p = fs::path(dir) / layout::kSweepCopy;
    if (!fs::exists(p)) return out;
    try {
        const YAML::Node n = YAML::Load(read_text(p));
        if (n.IsMap() && n["sample"] && n["sample"].IsMap() && n["sample"]["factors"] &&
            n["sample"]["factors"].IsMap())
            for (const auto& kv : n["sample"]["factors"])
                out.push_back(kv.first.as<std::string>());
    } catch (const YAML::Exception&) {
        out.clear();
    }
    return out;
}

} // namespace

ResponseSpec parse_response(const std::string& name) {
    ResponseSpec r;
    r.name = name;
    if (name.empty() || name.front() != '/') {
        if (const Observable* obs = find_observable(name)) {
            r.kind = obs->source == Observable::Source::ledger ? ResponseSpec::ledger
                                                               : ResponseSpec::indicator;
            return r;
        }
        throw InputError("response '" + name + "': expected one of " + observable_names() +
                         ", or a run-file path: /group@attribute, /path/dataset or "
                         "/path/dataset[i]");
    }
    std::string s = name;
    r.indexed = split_index(s, r.index, name);
    const auto at = s.find('@');
    if (at != std::string::npos) {
        r.kind = ResponseSpec::attr;
        r.object = s.substr(0, at);
        r.attribute = s.substr(at + 1);
        if (r.object.empty()) r.object = "/";
        if (r.attribute.empty() || r.attribute.find_first_of("@/") != std::string::npos)
            throw InputError("response '" + name +
                             "': expected /group@attribute with an attribute name after '@'");
    } else {
        r.kind = ResponseSpec::dataset;
        r.path = s;
        if (s.size() < 2 || s.back() == '/')
            throw InputError("response '" + name +
                             "': expected a dataset path such as "
                             "/observables/energy/residual[-1]");
    }
    return r;
}

const std::vector<std::string>& default_responses() {
    static const std::vector<std::string> d = {"S", "D", "uy_wall", "surface", "regime"};
    return d;
}

std::vector<std::string> run_responses(const RunRecord& rec, const std::vector<ResponseSpec>& rs,
                                       const AnalysisOptions& o) {
    std::vector<std::string> out(rs.size());
    // The named observables from the one analysis of the run (analysis/run/).
    auto any = [&](ResponseSpec::Kind k) {
        return std::any_of(rs.begin(), rs.end(),
                           [k](const ResponseSpec& r) { return r.kind == k; });
    };
    std::optional<RunAnalysis> a;
    if (any(ResponseSpec::indicator))
        a = analyse_run(rec, o);
    else if (any(ResponseSpec::ledger))
        a = analyse_run(rec, o, FieldChoice::none);
    const RunFileReader r(rec.path);
    for (std::size_t k = 0; k < rs.size(); ++k) {
        const ResponseSpec& s = rs[k];
        switch (s.kind) {
        case ResponseSpec::indicator:
        case ResponseSpec::ledger:
            out[k] = observable_cell(*find_observable(s.name), *a);
            break;
        case ResponseSpec::attr:
            if (!r.has_attr(s.object, s.attribute)) break;
            try {
                out[k] =
                    number_cell(element(r.attr_doubles(s.object, s.attribute), s.indexed, s.index));
            } catch (const std::exception&) {
                out[k] = s.indexed ? "" : r.attr_string(s.object, s.attribute);
            }
            break;
        case ResponseSpec::dataset: {
            if (!r.has(s.path) || r.is_group(s.path)) break;
            std::vector<double> v;
            try {
                v = r.read_doubles(s.path);
            } catch (const std::exception&) {
                if (!s.indexed) out[k] = r.read_string(s.path);
                break;
            }
            if (!s.indexed && v.size() != 1)
                throw InputError("response '" + s.name + "': " + rec.path + ":" + s.path + " has " +
                                 std::to_string(v.size()) + " values; name one element, e.g. " +
                                 s.path + "[-1]");
            out[k] = number_cell(element(v, s.indexed, s.index));
            break;
        }
        }
    }
    return out;
}

std::vector<int> quantile_bins(const std::vector<double>& v, int bins) {
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> distinct = sorted;
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::vector<int> out(v.size());
    if (static_cast<int>(distinct.size()) <= bins) {
        for (std::size_t i = 0; i < v.size(); ++i)
            out[i] = static_cast<int>(std::lower_bound(distinct.begin(), distinct.end(), v[i]) -
                                      distinct.begin());
        return out;
    }
    std::vector<double> edges;
    const double n = static_cast<double>(sorted.size() - 1);
    for (int j = 1; j < bins; ++j) {
        const double q = n * j / bins;
        const auto lo = static_cast<std::size_t>(std::floor(q));
        const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
        edges.push_back(sorted[lo] + (q - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]));
    }
    for (std::size_t i = 0; i < v.size(); ++i)
        out[i] =
            static_cast<int>(std::lower_bound(edges.begin(), edges.end(), v[i]) - edges.begin());
    return out;
}

GlobalStudy analyse_global(const std::string& dir, AnalysisOptions o, std::ostream* log) {
    GlobalStudy st;
    st.dir = dir;
    st.out_dir = o.out.empty() ? (fs::path(dir) / layout::kAnalysisDir).string() : o.out;
    const fs::path design_path = fs::path(dir) / layout::kDesignCsv;
    if (!fs::exists(design_path))
        throw InputError(dir + ": no " + std::string(layout::kDesignCsv) +
                         " (kind sensitivity-global needs a study of a sweep with a sample "
                         "block; `study run` writes it)");
    st.design = read_table(design_path, "design");
    if (st.design.header.empty() || st.design.header[0] != "id")
        throw InputError(design_path.string() + ": expected the column id first");
    for (const std::string& n : o.responses.empty() ? default_responses() : o.responses) {
        for (const ResponseSpec& r : st.responses)
            if (r.name == n) throw InputError("response '" + n + "' is named twice");
        st.responses.push_back(parse_response(n));
    }

    const Discovery d = discover_runs(dir, o.sweep, engine::scene_key_list());
    st.left_out = d.left_out;
    if (d.used.empty()) throw InputError(dir + ": no complete run to analyse");
    resolve_options(o, d.used.front().scene);
    if (o.gsa_levels <= 0) {
        o.gsa_levels = sweep_levels(dir);
        o.source["gsa.levels"] = "sweep.yaml sample.levels (or 4)";
    }
    st.options = o;

    std::map<std::string, const RunRecord*> by_id;
    for (const RunRecord& rec : d.used)
        by_id[rec.id] = &rec;
    std::map<std::string, std::string> failed;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / layout::kRunsDir)) {
        const fs::path fp = e.path() / layout::kFailedRunFile;
        if (!fs::exists(fp) || fs::exists(e.path() / layout::kRunFile)) continue;
        std::string msg = "failed";
        try {
            const RunFileReader r(fp.string());
            if (r.has_attr(layout::kProvenance, layout::kError))
                msg = r.attr_string(layout::kProvenance, layout::kError);
        } catch (const std::exception&) {
        }
        failed[e.path().filename().string()] = msg;
    }

    // responses.csv: each design id once, in design order.
    std::string csv;
    {
        std::vector<std::string> head = {"id"};
        for (const ResponseSpec& r : st.responses)
            head.push_back(r.name);
        csv += text::csv_row(head);
    }
    std::set<std::string> seen;
    std::map<std::string, int> absent; // response -> runs without a value
    for (const auto& row : st.design.rows) {
        if (row.empty() || !seen.insert(row[0]).second) continue;
        std::vector<std::string> cells = {row[0]};
        const auto it = by_id.find(row[0]);
        if (it != by_id.end()) {
            ++st.runs;
            const std::vector<std::string> v = run_responses(*it->second, st.responses, o);
            for (std::size_t k = 0; k < v.size(); ++k)
                if (v[k].empty()) ++absent[st.responses[k].name];
            cells.insert(cells.end(), v.begin(), v.end());
        } else {
            const auto f = failed.find(row[0]);
            if (f != failed.end()) {
                ++st.failed;
                st.failures.push_back(row[0] + ": " + f->second);
            } else {
                ++st.missing;
                st.failures.push_back(row[0] + ": missing (no run file in " +
                                      (fs::path(dir) / layout::kRunsDir / row[0]).string() + ")");
            }
            cells.resize(st.responses.size() + 1);
        }
        csv += text::csv_row(cells);
    }
    if (st.runs == 0) throw InputError(dir + ": no complete run of " + design_path.string());
    for (const auto& [name, n] : absent)
        st.notes.push_back("response '" + name + "': no value in " + std::to_string(n) + " of " +
                           std::to_string(st.runs) +
                           " complete runs (not in the run file, or not "
                           "finite)");
    fs::create_directories(st.out_dir);
    write_text(st.files, st.out_dir, "responses.csv", csv);
    const fs::path resp_path = fs::path(st.out_dir) / "responses.csv";
    st.table = read_table(resp_path, "responses");

    st.gsa.method = o.gsa_method;
    st.gsa.bootstrap = o.bootstrap;
    st.gsa.confidence = o.gsa_confidence;
    st.gsa.seed = o.bootstrap_seed;
    st.gsa.levels = o.gsa_levels;
    // The sweep's own factors, where every one is a design column (a design of an older sweep
    // copy may name others: then the factors are deduced from the blocks as by `study gsa`).
    {
        std::vector<std::string> f = sweep_factors(dir);
        const bool all = !f.empty() && std::all_of(f.begin(), f.end(), [&](const std::string& x) {
            return std::find(st.design.header.begin(), st.design.header.end(), x) !=
                   st.design.header.end();
        });
        if (all) st.gsa.factors = std::move(f);
    }
    try {
        st.result = gsa_tables(st.design, st.table, st.gsa);
    } catch (const InputError& e) {
        throw InputError(design_path.string() + ", " + resp_path.string() + ": " + e.what());
    }
    std::string factor_arg;
    for (const std::string& f : st.gsa.factors)
        factor_arg.append(factor_arg.empty() ? "" : ",").append(f);
    st.gsa_command = "study gsa --design " + design_path.string() + " --responses " +
                     resp_path.string() +
                     (factor_arg.empty() ? std::string() : " --factors " + factor_arg) +
                     (o.gsa_method.empty() ? "" : " --method " + o.gsa_method) + " --levels " +
                     std::to_string(o.gsa_levels) + " --bootstrap " + std::to_string(o.bootstrap) +
                     " --confidence " + arg(o.gsa_confidence) + " --seed " +
                     std::to_string(o.bootstrap_seed) + " -o DIR";

    // Class fractions of the categorical (text) response columns.
    const TableResult& res = st.result;
    std::vector<std::size_t> gcol, fcol;
    for (const std::string& g : res.grid_keys)
        gcol.push_back(column(st.design, g));
    for (const std::string& f : res.factors)
        fcol.push_back(column(st.design, f));
    std::map<std::string, std::size_t> rrow;
    for (std::size_t r = 0; r < st.table.rows.size(); ++r)
        rrow[st.table.rows[r][0]] = r;
    const std::string key = res.method == "saltelli" ? "ST"
                            : res.method == "morris" ? "mu_star"
                                                     : "prcc";
    const std::string rank_by =
        !o.rank_by.empty() ? o.rank_by
        : std::find(res.responses.begin(), res.responses.end(), "uy_wall") != res.responses.end()
            ? "uy_wall"
            : (res.responses.empty() ? "" : res.responses.front());
    for (std::size_t c = 1; c < st.table.header.size(); ++c) {
        bool text = false;
        for (const auto& row : st.table.rows) {
            double v = 0;
            if (!row[c].empty() && row[c] != "nan" && !parse_number(row[c], v)) text = true;
        }
        if (!text) continue;
        const std::string& resp = st.table.header[c];
        for (const std::string& gp : res.grid_points) {
            // The distinct runs of this grid point with a class.
            std::vector<std::size_t> rows; // design rows, one per id
            std::set<std::string> ids;
            for (std::size_t r = 0; r < st.design.rows.size(); ++r) {
                const auto& row = st.design.rows[r];
                if (grid_label(st.design, gcol, r) != gp || ids.count(row[0])) continue;
                const auto it = rrow.find(row[0]);
                if (it == rrow.end() || st.table.rows[it->second][c].empty()) continue;
                ids.insert(row[0]);
                rows.push_back(r);
            }
            if (rows.empty()) continue;
            auto cls = [&](std::size_t r) {
                return st.table.rows[rrow.at(st.design.rows[r][0])][c];
            };
            // Bins of each factor over these runs: labels and the bin of each run.
            std::vector<std::vector<int>> bin(fcol.size());
            std::vector<std::vector<std::string>> labels(fcol.size());
            std::vector<std::vector<std::pair<double, double>>> range(fcol.size());
            for (std::size_t f = 0; f < fcol.size(); ++f) {
                std::vector<double> v;
                bool numeric = true;
                for (const std::size_t r : rows) {
                    double x = kNaN;
                    numeric = numeric && parse_number(st.design.rows[r][fcol[f]], x);
                    v.push_back(x);
                }
                if (numeric) {
                    bin[f] = quantile_bins(v, o.class_bins);
                    const int nb = *std::max_element(bin[f].begin(), bin[f].end()) + 1;
                    range[f].assign(static_cast<std::size_t>(nb), {HUGE_VAL, -HUGE_VAL});
                    for (std::size_t i = 0; i < rows.size(); ++i) {
                        auto& [lo, hi] = range[f][static_cast<std::size_t>(bin[f][i])];
                        lo = std::min(lo, v[i]);
                        hi = std::max(hi, v[i]);
                    }
                    for (const auto& [lo, hi] : range[f])
                        labels[f].push_back(lo > hi    ? "(empty)"
                                            : lo == hi ? format_g(lo, 6)
                                                       : "[" + format_g(lo, 6) + ", " +
                                                             format_g(hi, 6) + "]");
                } else {
                    std::set<std::string> vals;
                    for (const std::size_t r : rows)
                        vals.insert(st.design.rows[r][fcol[f]]);
                    labels[f].assign(vals.begin(), vals.end());
                    range[f].assign(labels[f].size(), {kNaN, kNaN});
                    for (const std::size_t r : rows)
                        bin[f].push_back(
                            static_cast<int>(std::find(labels[f].begin(), labels[f].end(),
                                                       st.design.rows[r][fcol[f]]) -
                                             labels[f].begin()));
                }
            }
            std::set<std::string> classes;
            for (const std::size_t r : rows)
                classes.insert(cls(r));
            for (std::size_t f = 0; f < fcol.size(); ++f)
                for (std::size_t b = 0; b < labels[f].size(); ++b) {
                    std::map<std::string, int> count;
                    int n = 0;
                    for (std::size_t i = 0; i < rows.size(); ++i)
                        if (bin[f][i] == static_cast<int>(b)) {
                            ++count[cls(rows[i])];
                            ++n;
                        }
                    if (n == 0) continue;
                    for (const std::string& k : classes)
                        st.classes.push_back({gp, resp, res.factors[f], labels[f][b],
                                              range[f][b].first, range[f][b].second, n, k, count[k],
                                              static_cast<double>(count[k]) / n});
                }
            // The class map over the two factors ranked first for rank_by.
            if (fcol.size() < 2) continue;
            std::vector<std::pair<double, std::size_t>> score;
            for (std::size_t f = 0; f < fcol.size(); ++f) {
                double s = kNaN;
                for (const IndexRow& x : res.rows)
                    if (x.grid == gp && x.response == rank_by && x.factor == res.factors[f] &&
                        x.index == key)
                        s = key == "prcc" ? std::abs(x.estimate) : x.estimate;
                score.push_back({std::isfinite(s) ? s : -HUGE_VAL, f});
            }
            std::stable_sort(score.begin(), score.end(),
                             [](const auto& a, const auto& b) { return a.first > b.first; });
            const std::size_t f1 = score[0].second, f2 = score[1].second;
            ClassMap m;
            m.grid = gp;
            m.response = resp;
            m.ranked_by = (key == "prcc" ? "|prcc|" : key) + " of " + rank_by +
                          (std::isfinite(score[0].first) && score[0].first > -HUGE_VAL
                               ? ""
                               : " (not available: design order)");
            m.row_factor = res.factors[f1];
            m.col_factor = res.factors[f2];
            m.row_bins = labels[f1];
            m.col_bins = labels[f2];
            for (std::size_t a = 0; a < labels[f1].size(); ++a) {
                std::vector<std::string> line;
                for (std::size_t b = 0; b < labels[f2].size(); ++b) {
                    std::map<std::string, int> count;
                    int n = 0;
                    for (std::size_t i = 0; i < rows.size(); ++i)
                        if (bin[f1][i] == static_cast<int>(a) &&
                            bin[f2][i] == static_cast<int>(b)) {
                            ++count[cls(rows[i])];
                            ++n;
                        }
                    std::string cell;
                    if (n > 0) {
                        const auto best = std::max_element(
                            count.begin(), count.end(),
                            [](const auto& x, const auto& y) { return x.second < y.second; });
                        cell = best->first + " " + std::to_string(best->second) + "/" +
                               std::to_string(n);
                    }
                    line.push_back(cell);
                }
                m.cells.push_back(line);
            }
            for (const std::size_t r : rows) {
                for (const auto& [fi, out, ticks] :
                     {std::tuple{f1, &m.x, &m.row_ticks}, std::tuple{f2, &m.y, &m.col_ticks}}) {
                    const std::string& v = st.design.rows[r][fcol[fi]];
                    double x = 0;
                    if (parse_number(v, x)) {
                        out->push_back(x);
                    } else {
                        *ticks = labels[fi];
                        out->push_back(
                            static_cast<double>(std::find(labels[fi].begin(), labels[fi].end(), v) -
                                                labels[fi].begin()));
                    }
                }
                m.cls.push_back(cls(r));
            }
            st.maps.push_back(std::move(m));
        }
    }
    // The target sequence (docs/analysis.md, "Target sequence").
    if (!o.sequence_values.empty()) {
        SequenceSpec sp;
        sp.axis = o.sequence_axis;
        if (sp.axis.empty()) {
            if (res.grid_keys.empty())
                throw InputError("analysis option sequence.axis: the design has no grid axis to "
                                 "follow a sequence along");
            sp.axis = res.grid_keys.front();
        }
        sp.response = o.sequence_response;
        sp.values = o.sequence_values;
        sp.classes = o.sequence_classes;
        if (std::none_of(st.responses.begin(), st.responses.end(),
                         [&](const ResponseSpec& r) { return r.name == sp.response; }))
            throw InputError("analysis option sequence.response: '" + sp.response +
                             "' is not one of the analysed responses (responses)");
        st.sequence = score_sequences(st.design, st.table, sp);
        st.has_sequence = true;
    }
    if (log)
        *log << "sensitivity-global: " << st.runs << " runs used, " << st.failed << " failed, "
             << st.missing << " missing; " << res.method << ", " << res.factors.size()
             << " factors, " << res.responses.size() << " numeric responses, "
             << res.grid_points.size() << " grid points\n";
    return st;
}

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
      << " resamples, seed " << st.gsa.seed << ", confidence " << arg(st.gsa.confidence)
      << ".\n\n## Files\n\n";
    st.files.push_back("report.md");
    for (const std::string& f : st.files)
        m << "- `" << f << "`\n";
    st.files.pop_back();
    put("report.md", m.str());
}

} // namespace gs::analysis::gsa
