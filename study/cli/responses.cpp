// The responses a sweep's `refine:` block may name (study/sweep/refine.hpp), evaluated with the
// analysis of one run (analysis/run/: analyse_run and its table of named observables; so they
// live in the `study` binary, which links the analysis; the study library does not).
// Each classifies a parameter point from its replicas' complete run files with the options of
// the sweep's `analysis:` block, as `study analyze` would:
// - W, S, D, D_raw, R, uy_wall: the sign of the seed mean ("+", "-", "0"), the quantity whose sign
//   change the analysis locates (W: the wall flow of the `wall_flow` transition);
// - regime, regime_pattern: the class most of the replicas have (ties joined with "|").
// The signed ones also say whether the sign is decided (the analysis's t-test of the seed mean),
// which `refine.replicas` asks of the bracket ends before topping them up.
// docs/studies.md, "Refining a boundary", lists them; a new one is a register_response call here.
#include "study/cli/responses.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include "analysis/cli/options.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/flow/indicators.hpp"
#include "analysis/run/observables.hpp"
#include "analysis/transitions/crossing.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/number.hpp"
#include "study/sweep/refine.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace {

/// The complete run file as the analysis reads it (its folder discovered on its own).
analysis::RunRecord run_record(const std::string& file) {
    const analysis::Discovery d =
        analysis::discover_runs(fs::path(file).parent_path().string(), "", {});
    if (d.used.empty())
        throw InputError(file + ": not a complete run file the analysis can use" +
                         (d.left_out.empty() ? "" : " (" + d.left_out.front().reason + ")"));
    return d.used.front();
}

analysis::AnalysisOptions options_for(const Sweep& sweep, const engine::Scene& scene) {
    analysis::AnalysisOptions o;
    analysis::apply_analysis_block(o, sweep.text, sweep.file);
    analysis::resolve_options(o, scene);
    return o;
}

/// One run's value of a response as text ("" if it has none).
std::string run_value(const std::string& name, const std::string& file, const Sweep& sweep) {
    const analysis::RunRecord rec = run_record(file);
    const analysis::AnalysisOptions o = options_for(sweep, rec.scene);
    const analysis::Observable* obs = analysis::find_observable(name);
    if (!obs) throw InputError("refine response '" + name + "': not a per-run observable");
    return analysis::observable_cell(*obs, analysis::analyse_run(rec, o));
}

/// The finite values of a signed response, one per run file that has one.
std::vector<double> run_values(const std::string& name, const std::vector<std::string>& files,
                               const Sweep& sweep) {
    std::vector<double> out;
    for (const std::string& f : files)
        if (const auto v = text::parse_number(run_value(name, f, sweep)); v && std::isfinite(*v))
            out.push_back(*v);
    return out;
}

std::string sign_of_mean(const std::string& name, const std::vector<std::string>& files,
                         const Sweep& sweep) {
    const std::vector<double> v = run_values(name, files, sweep);
    double sum = 0;
    for (double x : v)
        sum += x;
    return v.empty() ? "" : sign_class(sum / static_cast<double>(v.size()));
}

/// Whether the seed mean's sign is decided as `study analyze` decides a grid value of a
/// transition: the one-sided t-test of the seed mean (sd / sqrt(n), n - 1 dof) at the level of
/// the `analysis:` block's significance (Phi(-2) = 0.02275 by default) in either direction
/// (analysis/transitions/crossing.hpp point_test). Fewer than two values never decide.
bool sign_decided(const std::string& name, const std::vector<std::string>& files,
                  const Sweep& sweep) {
    const std::vector<double> v = run_values(name, files, sweep);
    if (v.size() < 2) return false;
    const analysis::AnalysisOptions o = options_for(sweep, run_record(files.front()).scene);
    const analysis::PointTest t = analysis::point_test(0, v, analysis::PresentWhen::positive,
                                                       analysis::one_sided_level(o.significance));
    return t.state != "undetermined";
}

std::string majority(const std::string& name, const std::vector<std::string>& files,
                     const Sweep& sweep) {
    std::map<std::string, int> count;
    for (const std::string& f : files)
        if (const std::string v = run_value(name, f, sweep); !v.empty()) ++count[v];
    int best = 0;
    std::string out;
    for (const auto& [cls, k] : count) {
        if (k > best) {
            best = k;
            out = cls;
        } else if (k == best) {
            out += "|" + cls;
        }
    }
    return out;
}

} // namespace

void register_analysis_responses() {
    struct Signed {
        const char* name;
        const char* what;
    };
    for (const Signed& s : {
             Signed{"W", "sign of the seed mean of the wall column's u_y over the bed (the "
                         "analysis's wall flow: + up, - down at the walls)"},
             Signed{"S", "sign of the seed mean of the surface-roll indicator S"},
             Signed{"D", "sign of the seed mean of the bulk-roll indicator D"},
             Signed{"D_raw", "sign of the seed mean of D without its noise floor"},
             Signed{"R", "sign of the seed mean of the indicator R"},
             Signed{"uy_wall", "sign of the seed mean of u_y at the wall column below the surface "
                               "band (the sensitivity studies' uy_wall)"},
         }) {
        const std::string name = s.name;
        register_response({name, s.what,
                           [name](const std::vector<std::string>& files, const Sweep& sweep) {
                               return sign_of_mean(name, files, sweep);
                           },
                           [name](const std::vector<std::string>& files, const Sweep& sweep) {
                               return sign_decided(name, files, sweep);
                           }});
    }
    for (const char* n : {"regime", "regime_pattern"}) {
        const std::string name = n;
        register_response({name,
                           "the class most replicas have (the column or the stream-function "
                           "regime of docs/analysis.md)",
                           [name](const std::vector<std::string>& files, const Sweep& sweep) {
                               return majority(name, files, sweep);
                           },
                           {}}); // no test of a majority: every bracket end is topped up
    }
}

} // namespace gs::study
