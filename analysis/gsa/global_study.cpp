// The study analysis kind sensitivity-global (see global_study.hpp): responses.csv from the run
// files (responses.cpp), gsa.csv from analysis/gsa/tables on design.csv and responses.csv as
// read back from disk (so `study gsa` on the two files gives the same bytes), the class
// fractions and maps of the categorical responses, the target sequence; global_writer.cpp
// writes them.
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
#include "engine/scene/scene_yaml.hpp"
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
                     " --confidence " + format_roundtrip(o.gsa_confidence) + " --seed " +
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

} // namespace gs::analysis::gsa
