// The convergence test (see convergence.hpp): the damping analysis at every setting, the steps
// between neighbouring settings, the verdicts, and their files.
#include "analysis/convergence/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>

#include "analysis/fields/runs.hpp"
#include "analysis/output/files.hpp"
#include "analysis/report/pipeline.hpp"
#include "analysis/transitions/table.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis {

namespace layout = engine::layout;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The 95 % two-sided normal quantile: a 68 % half-width times this is the 95 % half-width.
constexpr double kZ95 = 1.959963984540054;
// Each 68 % width comes from a step fit whose errors are scaled by the Birge ratio over
// 12 - 4 = 8 degrees of freedom (relative sd 1 / sqrt(2 x 8) = 0.25) and whose point errors are
// themselves estimated from few seeds: about 0.3 relative per width, so about 0.42 for a ratio of
// two. A ratio passes up to two of those sd above its expectation: expected x (1 + 2 x 0.42).
constexpr double kRatioSlack = 1.85;

/// The settings: the options' lists, or a quarter, a half and all of `full` (distinct, >= lo).
std::vector<int> settings(const std::vector<int>& given, int full, int lo) {
    std::vector<int> v = given;
    if (v.empty())
        for (int d : {4, 2, 1})
            if (full / d >= lo) v.push_back(full / d);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

bool located(const Transition& t) {
    return t.status == "located" && std::isfinite(t.estimate) && std::isfinite(t.q16) &&
           std::isfinite(t.q84);
}

double width_ln(const Transition& t) {
    return located(t) ? std::log(t.q84) - std::log(t.q16) : kNaN;
}

/// The transitions of the cells, in the order they first appear (the table's).
std::vector<std::string> keys_of(const ConvergenceStudy& c) {
    std::vector<std::string> keys;
    for (const ConvergenceCell& x : c.cells)
        if (std::find(keys.begin(), keys.end(), x.key) == keys.end()) keys.push_back(x.key);
    return keys;
}

/// A step-fit row of the transition table (the definitions under test); unknown keys are not.
bool is_definition(const std::string& key) {
    for (const TransitionSpec& s : transition_specs())
        if (key == s.key) return s.rule == DecisionRule::step_fit;
    return false;
}

} // namespace

ConvergenceStudy analyse_convergence(const std::string& dir, const AnalysisOptions& o,
                                     std::ostream* log) {
    ConvergenceStudy c;
    c.dir = dir;
    c.options = o;
    c.out_dir = o.out.empty() ? (fs::path(dir) / "convergence").string() : o.out;
    const Discovery d = discover_runs(dir, o.sweep);
    if (d.used.empty()) throw InputError(dir + ": no complete run to analyse");
    c.runs = static_cast<int>(d.used.size());
    // What the study holds: the fewest stored blocks of any run, the fewest replicas at any
    // gamma_n.
    c.stored_blocks = std::numeric_limits<int>::max();
    std::map<double, int> per_gamma;
    for (const RunRecord& run : d.used) {
        const engine::io::RunFileReader r(run.path);
        const std::string b = layout::kBlockMeans;
        if (!r.has(b + "/" + layout::kBlockFluxX))
            throw InputError(run.path + ": no block means (" + b +
                             "): the convergence test reads shorter averaging from them");
        c.stored_blocks =
            std::min(c.stored_blocks, static_cast<int>(r.attr_int(b, layout::kBlockCount)));
        ++per_gamma[run.gamma_n];
    }
    c.replicas = std::numeric_limits<int>::max();
    for (const auto& [g, n] : per_gamma)
        c.replicas = std::min(c.replicas, n);
    c.block_cycles = d.used.front().scene.output.block_cycles;
    c.blocks = settings(o.convergence_blocks, c.stored_blocks, 1);
    c.seeds = settings(o.convergence_seeds, c.replicas, 2);
    if (c.blocks.empty() || c.blocks.back() > c.stored_blocks)
        throw InputError("analysis option convergence.blocks: expected counts 1 .. " +
                         std::to_string(c.stored_blocks) + " (the fewest blocks a run of " + dir +
                         " stores)");
    if (c.seeds.empty() || c.seeds.back() > c.replicas)
        throw InputError("analysis option convergence.seeds: expected counts 2 .. " +
                         std::to_string(c.replicas) + " (the fewest replicas at a gamma_n of " +
                         dir + ")");
    if (log)
        *log << "convergence of " << dir << ": " << c.runs << " runs, " << c.blocks.size()
             << " block counts x " << c.seeds.size() << " seed counts\n";

    // Every setting: the damping analysis of the truncated study.
    std::map<std::pair<int, int>, std::vector<Transition>> at;
    for (int b : c.blocks)
        for (int s : c.seeds) {
            AnalysisOptions os = o;
            os.kind = "damping";
            os.blocks = b;
            os.seeds = s;
            os.figures = false;
            const AnalysisResults r = analyse_study(dir, os, nullptr);
            at[{b, s}] = r.transitions;
            for (const std::string& w : r.warnings)
                if (w.rfind("seeds ", 0) == 0 &&
                    std::find(c.warnings.begin(), c.warnings.end(), w) == c.warnings.end())
                    c.warnings.push_back(w);
            if (log)
                *log << "  " << b * c.block_cycles << " cycles x " << s
                     << " seeds: " << r.runs.size() << " runs analysed\n";
        }
    for (const TransitionSpec& spec : transition_specs())
        for (int b : c.blocks)
            for (int s : c.seeds) {
                ConvergenceCell cell;
                cell.key = spec.key;
                cell.blocks = b;
                cell.cycles = b * c.block_cycles;
                cell.seeds = s;
                for (const Transition& t : at[{b, s}])
                    if (t.key == spec.key) cell.t = t;
                c.cells.push_back(std::move(cell));
            }
    judge_convergence(c);
    return c;
}

void judge_convergence(ConvergenceStudy& c) {
    c.steps.clear();
    c.verdicts.clear();
    if (c.blocks.empty() || c.seeds.empty()) return;
    // Steps between neighbouring settings along each axis; the cells are final from here on.
    const auto cell_of = [&](const std::string& key, int b, int s) -> const ConvergenceCell* {
        for (const ConvergenceCell& x : c.cells)
            if (x.key == key && x.blocks == b && x.seeds == s) return &x;
        return nullptr;
    };
    const auto step = [&](const std::string& key, const char* axis, const ConvergenceCell* from,
                          const ConvergenceCell* to, double data_ratio) {
        ConvergenceStep st;
        st.key = key;
        st.axis = axis;
        st.from = from;
        st.to = to;
        st.expected = 1.0 / std::sqrt(data_ratio);
        st.both_located = located(from->t) && located(to->t);
        st.shift = st.allowed = st.ratio = kNaN;
        if (st.both_located) {
            st.shift = std::log(to->t.estimate / from->t.estimate);
            const double half = st.shift >= 0 ? std::log(from->t.q84 / from->t.estimate)
                                              : std::log(from->t.estimate / from->t.q16);
            st.allowed = kZ95 * half;
            st.stays = std::abs(st.shift) <= st.allowed;
            st.ratio = width_ln(to->t) / width_ln(from->t);
        }
        c.steps.push_back(st);
    };
    for (const std::string& key : keys_of(c)) {
        for (int s : c.seeds)
            for (std::size_t i = 0; i + 1 < c.blocks.size(); ++i)
                step(key, "cycles", cell_of(key, c.blocks[i], s), cell_of(key, c.blocks[i + 1], s),
                     static_cast<double>(c.blocks[i + 1]) / c.blocks[i]);
        for (int b : c.blocks)
            for (std::size_t i = 0; i + 1 < c.seeds.size(); ++i)
                step(key, "seeds", cell_of(key, b, c.seeds[i]), cell_of(key, b, c.seeds[i + 1]),
                     static_cast<double>(c.seeds[i + 1]) / c.seeds[i]);
    }
    // Verdicts.
    const int bmax = c.blocks.back(), smax = c.seeds.back();
    for (const std::string& key : keys_of(c)) {
        ConvergenceVerdict v;
        v.key = key;
        const ConvergenceCell* any = cell_of(key, c.blocks.front(), c.seeds.front());
        v.name = any && !any->t.name.empty() ? any->t.name : key;
        v.definition = is_definition(key);
        const ConvergenceCell* full = cell_of(key, bmax, smax);
        const ConvergenceCell* half =
            c.blocks.size() >= 2 ? cell_of(key, c.blocks[c.blocks.size() - 2], smax) : full;
        if (!full || !half) continue;
        const ConvergenceCell* first = nullptr;
        double first_data = 0;
        int absent = 0;
        for (const ConvergenceCell& x : c.cells) {
            if (x.key != key) continue;
            ++v.cells;
            absent += x.t.status == "absent";
            if (!located(x.t)) continue;
            ++v.located;
            const double data = static_cast<double>(x.blocks) * x.seeds;
            if (!first || data < first_data) {
                first = &x;
                first_data = data;
            }
        }
        std::vector<std::string> why;
        for (const ConvergenceStep& st : c.steps) {
            if (st.key != key || !st.both_located) continue;
            ++v.steps_tested;
            if (st.stays) {
                ++v.steps_stayed;
            } else {
                std::ostringstream w;
                w << "moved " << format_g(st.shift, 6) << " in ln gamma_n from " << st.from->cycles
                  << " cycles x " << st.from->seeds << " seeds to " << st.to->cycles << " x "
                  << st.to->seeds << " (allowed " << format_g(st.allowed, 6) << ")";
                why.push_back(w.str());
            }
        }
        v.overall_ratio = v.overall_expected = kNaN;
        if (first && located(full->t) && first != full) {
            v.overall_ratio = width_ln(full->t) / width_ln(first->t);
            v.overall_expected =
                std::sqrt(first_data / (static_cast<double>(bmax) * static_cast<double>(smax)));
        }
        if (full->t.status == "absent" && half->t.status == "absent") {
            v.verdict = "consistently absent at the two longest averagings (" +
                        std::to_string(absent) + " of " + std::to_string(v.cells) +
                        " settings absent)";
            v.converged = true;
        } else if (!located(full->t) || !located(half->t)) {
            std::string r = located(full->t) ? "" : "not located with all the data";
            if (!located(half->t))
                r += std::string(r.empty() ? "" : "; ") +
                     "not located at the second-longest averaging";
            v.verdict = "not converged: " + r;
        } else if (!why.empty()) {
            v.verdict =
                "not converged: " + why.front() +
                (why.size() > 1 ? " (and " + std::to_string(why.size() - 1) + " more)" : "");
        } else if (std::isfinite(v.overall_ratio) &&
                   v.overall_ratio > kRatioSlack * v.overall_expected) {
            v.verdict = "not converged: the interval shrank by " + format_g(v.overall_ratio, 6) +
                        " where the data predict " + format_g(v.overall_expected, 6);
        } else {
            v.verdict = "converged";
            v.converged = true;
        }
        c.verdicts.push_back(v);
    }
}

void write_convergence(ConvergenceStudy& c) {
    fs::create_directories(c.out_dir);
    std::ostringstream csv;
    csv << "# " << analysis_stamp() << "\n# options: " << option_line(c.options) << "\n";
    csv << "key,definition,blocks,cycles,seeds,status,estimate,lo68,hi68,width_ln\n";
    const auto definition = [](const std::string& key) {
        return is_definition(key) ? "step fit" : "diagnostic";
    };
    const auto g = [](double v) { return format_g(v, 8); };
    for (const ConvergenceCell& x : c.cells)
        csv << x.key << "," << definition(x.key) << "," << x.blocks << "," << g(x.cycles) << ","
            << x.seeds << "," << x.t.status << "," << g(x.t.estimate) << "," << g(x.t.q16) << ","
            << g(x.t.q84) << "," << g(width_ln(x.t)) << "\n";
    write_text(c.files, c.out_dir, "convergence.csv", csv.str());

    std::ostringstream st;
    st << "# " << analysis_stamp() << "\n";
    st << "key,axis,from_cycles,from_seeds,to_cycles,to_seeds,both_located,shift_ln,allowed_ln,"
          "stays,width_ratio,expected_ratio\n";
    for (const ConvergenceStep& s : c.steps)
        st << s.key << "," << s.axis << "," << g(s.from->cycles) << "," << s.from->seeds << ","
           << g(s.to->cycles) << "," << s.to->seeds << "," << (s.both_located ? 1 : 0) << ","
           << g(s.shift) << "," << g(s.allowed) << ","
           << (s.both_located ? (s.stays ? "1" : "0") : "") << "," << g(s.ratio) << ","
           << g(s.expected) << "\n";
    write_text(c.files, c.out_dir, "steps.csv", st.str());

    std::ostringstream md;
    md << "# Convergence of the transitions: " << c.dir << "\n\n"
       << "Written by `study analyze " << c.dir << " --kind convergence` (" << analysis_stamp()
       << "). " << c.runs << " runs; every run stores at least " << c.stored_blocks
       << " averaging blocks of " << format_g(c.block_cycles, 6) << " cycles; at least "
       << c.replicas
       << " replicas at every gamma_n. Each setting below is the damping analysis of the study "
          "read with the first K blocks of every run and replicas 0 .. N-1 (docs/analysis.md, "
          "\"Convergence\").\n\n"
       << "A step between neighbouring settings **stays** when the larger setting's estimate "
          "lies inside the smaller one's 95 % interval (1.96 x its 68 % half-width on the side "
          "of the shift, in ln gamma_n). A transition **converged** when it is located with all "
          "the data and with half the averaging, every step between located settings stays, "
          "and its 68 % interval shrank from the first located setting to the full study by no "
          "more than "
       << format_g(kRatioSlack, 6)
       << " x the ratio the data predict (sqrt of the data ratio). Step-fit rows are the "
          "definitions under test; the others are detection diagnostics.\n\n";
    for (const std::string& w : c.warnings)
        md << "- warning: " << w << "\n";
    if (!c.warnings.empty()) md << "\n";
    md << "| transition | definition | verdict | located | steps stayed | width ratio (expected) "
          "|\n|---|---|---|---|---|---|\n";
    for (const ConvergenceVerdict& v : c.verdicts)
        md << "| " << v.key << " | " << (v.definition ? "step fit" : "diagnostic") << " | "
           << v.verdict << " | " << v.located << " / " << v.cells << " | " << v.steps_stayed
           << " / " << v.steps_tested << " | " << format_g(v.overall_ratio, 6) << " ("
           << format_g(v.overall_expected, 6) << ") |\n";
    for (const ConvergenceVerdict& v : c.verdicts) {
        md << "\n## " << v.key << ": " << v.name << "\n\nestimate [68 % interval] by averaged "
           << "cycles (columns) and seeds (rows):\n\n| seeds |";
        for (int b : c.blocks)
            md << " " << format_g(b * c.block_cycles, 6) << " cycles |";
        md << "\n|---|";
        for (std::size_t i = 0; i < c.blocks.size(); ++i)
            md << "---|";
        md << "\n";
        for (int s : c.seeds) {
            md << "| " << s << " |";
            for (int b : c.blocks)
                for (const ConvergenceCell& x : c.cells)
                    if (x.key == v.key && x.blocks == b && x.seeds == s) {
                        if (located(x.t))
                            md << " " << format_g(x.t.estimate, 6) << " [" << format_g(x.t.q16, 6)
                               << ", " << format_g(x.t.q84, 6) << "] |";
                        else
                            md << " " << x.t.status << " |";
                    }
            md << "\n";
        }
    }
    write_text(c.files, c.out_dir, "report.md", md.str());
}

} // namespace gs::analysis
