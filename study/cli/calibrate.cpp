// The calibrate study kind (calibrate.hpp): the replay of the waves from the results folder, the
// waves' files and the `study run` loop.
#include "study/cli/calibrate.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "analysis/cli/options.hpp"
#include "analysis/emulate/figures.hpp"
#include "analysis/emulate/history_match.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "analysis/run/observables.hpp"
#include "analysis/run/run_analysis.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/number.hpp"
#include "study/exec/launcher.hpp"
#include "study/exec/local.hpp"
#include "study/exec/mpi.hpp"
#include "study/exec/runner.hpp"
#include "study/exec/store.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace {

// --- the responses: one number per complete run file ----------------------------------------

/// "" if `name` is a numeric observable of the per-run analysis (analysis/run/observables.hpp),
/// else why not, with the names.
std::string check_response(const std::string& name) {
    const analysis::Observable* obs = analysis::find_observable(name);
    if (!obs)
        return "unknown response '" + name + "'; expected a numeric observable of the per-run " +
               "analysis: " + analysis::observable_names();
    if (obs->type != analysis::Observable::Type::number)
        return "'" + name + "' is a category; a calibration target needs a number of the " +
               "per-run analysis (analysis/run/observables.hpp)";
    return "";
}

analysis::RunRecord run_record(const std::string& file) {
    const analysis::Discovery d =
        analysis::discover_runs(fs::path(file).parent_path().string(), "", {});
    if (d.used.empty())
        throw InputError(file + ": not a complete run file the analysis can use" +
                         (d.left_out.empty() ? "" : " (" + d.left_out.front().reason + ")"));
    return d.used.front();
}

/// One run's value of a numeric observable (NaN if it has none), with the options of the
/// sweep's `analysis:` block, as `study analyze` and the refine responses read it. Kept per
/// process (the replay of every later wave reads the earlier waves' runs again).
double run_value(const std::string& name, const std::string& file, const Sweep& sweep) {
    static std::map<std::pair<std::string, std::string>, double> cache; // (file, name)
    const auto key = std::make_pair(file, name);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
    const analysis::RunRecord rec = run_record(file);
    analysis::AnalysisOptions o;
    analysis::apply_analysis_block(o, sweep.text, sweep.file);
    analysis::resolve_options(o, rec.scene);
    const double v = analysis::observable_number(analysis::analyse_run(rec, o), name);
    cache.emplace(key, v);
    return v;
}

// --- the replay -------------------------------------------------------------------------------

/// A response not measured at a point (fewer than two of its replicas ran).
constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

/// A wave has runs not finished: history_match is stopped at the next wave's first call.
struct WaveIncomplete {};

/// One call of the simulator: a wave's points of one level.
struct Call {
    int wave = 0, level = 0;
    std::vector<std::vector<double>> x;
    std::vector<std::vector<std::string>> text; // per point: each factor's value as run
    std::vector<analysis::SimulatorOutput> out;
    std::vector<std::vector<double>> col_mean, col_var; // per point: each output column's
    std::vector<std::size_t> runs, failed;              // per point
    std::vector<double> seconds; // per point: its finished runs' wall-clock seconds
    bool complete = true;
};

struct Layout {
    std::vector<std::size_t> continuous, choice; // factor indices
    std::vector<std::string> gammas;             // distinct gamma_n texts, target order
    /// The measured outputs (wave_K.csv's columns): a response at one gamma_n (index into
    /// gammas), each once; a point target's, and a transition target's response at every
    /// gamma_n of the grid.
    std::vector<std::pair<std::string, std::size_t>> cols;
    std::vector<std::size_t> col_of;                // per point target: its column
    std::vector<std::vector<std::size_t>> curve_of; // per transition target: a column per grid
    std::size_t col(const std::string& response, const std::string& gamma_text) {
        auto g = std::find(gammas.begin(), gammas.end(), gamma_text);
        if (g == gammas.end()) g = gammas.insert(gammas.end(), gamma_text);
        const std::pair<std::string, std::size_t> key(response,
                                                      static_cast<std::size_t>(g - gammas.begin()));
        auto k = std::find(cols.begin(), cols.end(), key);
        if (k == cols.end()) k = cols.insert(cols.end(), key);
        return static_cast<std::size_t>(k - cols.begin());
    }
    int levels = 1;
    /// The choice factors' values of a level (mixed radix, the first choice factor slowest).
    std::vector<std::size_t> level_values(const Calibrate& c, int level) const {
        std::vector<std::size_t> out(choice.size());
        for (std::size_t j = choice.size(); j-- > 0;) {
            const std::size_t n = c.factors[choice[j]].choices.size();
            out[j] = static_cast<std::size_t>(level) % n;
            level /= static_cast<int>(n);
        }
        return out;
    }
    std::string level_name(const Calibrate& c, int level) const {
        if (choice.empty()) return "all";
        std::string s;
        const auto v = level_values(c, level);
        for (std::size_t j = 0; j < choice.size(); ++j)
            s += (j ? "|" : "") + c.factors[choice[j]].choices[v[j]].text;
        return s;
    }
};

std::string target_name(const CalibrateTarget& t) {
    if (t.crossing) return t.response + "=" + text::format_display(t.value) + "@" + t.gamma_text;
    return t.response + "@" + t.gamma_text;
}

std::string csv_cell(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s)
        q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

CalibrationReplay replay(const Sweep& sw, const std::string& root) {
    const Calibrate& c = *sw.calibrate;
    Layout lay;
    std::vector<analysis::CalibrationFactor> factors;
    for (std::size_t j = 0; j < c.factors.size(); ++j) {
        const CalibrateFactor& f = c.factors[j];
        if (f.kind == CalibrateFactor::choice) {
            lay.choice.push_back(j);
            lay.levels *= static_cast<int>(f.choices.size());
            continue;
        }
        lay.continuous.push_back(j);
        const bool log = f.kind == CalibrateFactor::loguniform;
        factors.push_back({f.key, log ? std::log(f.lo) : f.lo, log ? std::log(f.hi) : f.hi,
                           f.kind == CalibrateFactor::integer});
    }
    std::vector<analysis::CalibrationTarget> targets;
    for (const CalibrateTarget& t : c.targets) {
        analysis::CalibrationTarget a{target_name(t), t.value, t.sd * t.sd,
                                      t.discrepancy_sd * t.discrepancy_sd};
        lay.col_of.push_back(0);
        lay.curve_of.emplace_back();
        if (t.crossing) {
            a.crossing = true;
            a.ln_gamma = std::log(t.gamma_n);
            a.ln_sd = t.ln_sd;
            for (const std::string& g : c.gamma_grid_text)
                lay.curve_of.back().push_back(lay.col(t.response, g));
        } else {
            lay.col_of.back() = lay.col(t.response, t.gamma_text);
        }
        targets.push_back(a);
    }
    // Every point runs at every gamma_n of the grid, a transition's response or not.
    for (const std::string& g : c.gamma_grid_text)
        if (std::find(lay.gammas.begin(), lay.gammas.end(), g) == lay.gammas.end())
            lay.gammas.push_back(g);
    const std::optional<ResultsDir> dir =
        root.empty() ? std::nullopt : std::optional<ResultsDir>(ResultsDir(root));
    CalibrationReplay out;
    std::vector<Call> calls;
    std::size_t point_count = 0;
    int wave = 0, last_level = INT_MAX;
    bool incomplete = false, replaying = false;
    std::size_t replay_at = 0;
    // Each factor's value as run at a point of a level (emulator coordinates: a log-uniform
    // factor's log; the choices from the level).
    const auto factor_texts = [&](int level, const std::vector<double>& x) {
        const std::vector<std::size_t> lv = lay.level_values(c, level);
        std::vector<std::string> texts;
        std::size_t ci = 0, ki = 0;
        for (const CalibrateFactor& f : c.factors) {
            if (f.kind == CalibrateFactor::choice) {
                texts.push_back(f.choices[lv[ki++]].text);
                continue;
            }
            const double u = x[ci++];
            char b[40];
            if (f.kind == CalibrateFactor::integer)
                std::snprintf(b, sizeof b, "%.0f", u); // an integer of the candidates
            else
                std::snprintf(b, sizeof b, "%.8g",
                              f.kind == CalibrateFactor::loguniform ? std::exp(u) : u);
            texts.push_back(b);
        }
        return texts;
    };
    const analysis::Simulator sim = [&](int level, const std::vector<std::vector<double>>& pts) {
        if (level <= last_level) {
            if (incomplete) throw WaveIncomplete{};
            ++wave;
        }
        last_level = level;
        if (replaying) return calls.at(replay_at++).out;
        Call call;
        call.wave = wave;
        call.level = level;
        call.x = pts;
        // The runs: the sweep with one zipped group listing every (point, gamma_n) of the call.
        Sweep s2 = sw;
        s2.calibrate.reset();
        s2.replicas = c.replicas;
        AxisGroup g;
        g.zipped = true;
        g.line = c.line;
        const std::vector<std::size_t> lv = lay.level_values(c, level);
        // One axis per scene key: a factor's own, or each key a coupled factor sets.
        for (const CalibrateFactor& f : c.factors) {
            if (f.set.empty()) g.axes.push_back(Axis{f.key, {}, f.line});
            for (const design::Coupling& cp : f.set)
                g.axes.push_back(Axis{cp.key, {}, f.line});
        }
        g.axes.push_back(Axis{"material.gamma_n", {}, c.line});
        for (const auto& x : pts) {
            std::vector<std::string> texts = factor_texts(level, x);
            for (const std::string& gt : lay.gammas) {
                std::size_t a = 0, k2 = 0;
                for (std::size_t j = 0; j < c.factors.size(); ++j) {
                    const CalibrateFactor& f = c.factors[j];
                    const bool quoted =
                        f.kind == CalibrateFactor::choice && f.choices[lv[k2]].quoted;
                    k2 += f.kind == CalibrateFactor::choice;
                    if (f.set.empty()) g.axes[a++].values.push_back({texts[j], quoted});
                    // A coupled key: times x^power of the value as run (the sample block's
                    // coupled_value, rounded to 12 significant digits).
                    for (const design::Coupling& cp : f.set) {
                        const auto cv =
                            design::coupled_value(cp, text::parse_number(texts[j]).value_or(0.0));
                        if (!cv)
                            throw InputError(
                                sw.file + ":" + std::to_string(f.line) + ": calibrate factor '" +
                                f.key + "' value " + texts[j] + ": '" + cp.key +
                                "' = " + text::format_display(cp.times) + " * x^" +
                                text::format_display(cp.power) + " is not a finite number");
                        g.axes[a++].values.push_back({cv->text, false});
                    }
                }
                g.axes[a].values.push_back({gt, false});
            }
            call.text.push_back(std::move(texts));
        }
        s2.groups = {g};
        const Expansion e = pts.empty() ? Expansion{} : expand_design(s2);
        // e.rows: point-major, then gamma_n, replicas innermost (one run per row here).
        const std::size_t per_point = lay.gammas.size() * static_cast<std::size_t>(c.replicas);
        call.runs.assign(pts.size(), per_point);
        call.failed.assign(pts.size(), 0);
        call.seconds.assign(pts.size(), 0.0);
        std::vector<std::vector<std::vector<std::string>>> files(
            pts.size(), std::vector<std::vector<std::string>>(lay.gammas.size()));
        for (std::size_t r = 0; r < e.rows.size(); ++r) {
            RunSpec run = e.runs[e.rows[r].run];
            const std::size_t i = r / per_point, gi = (r % per_point) / c.replicas;
            // The index columns are the calibration's keys (Sweep::keys): a coupled factor's
            // value under its name, in place of the scene keys it set.
            std::vector<std::pair<std::string, std::string>> params;
            for (std::size_t j = 0; j < c.factors.size(); ++j) {
                const CalibrateFactor& f = c.factors[j];
                std::string v = call.text[i][j];
                if (f.set.empty())
                    for (const auto& [k, pv] : run.params)
                        if (k == f.key) v = pv;
                params.emplace_back(f.key, v);
            }
            for (const auto& [k, pv] : run.params)
                if (k == "material.gamma_n") params.emplace_back(k, pv);
            run.params = std::move(params);
            const RunRecord rec = dir ? dir->probe(run.id) : RunRecord{};
            const RunState st = dir ? rec.state : RunState::pending;
            if ((st == RunState::done || st == RunState::failed) && std::isfinite(rec.wall_seconds))
                call.seconds[i] += rec.wall_seconds;
            if (st == RunState::done) files[i][gi].push_back(dir->run_file(run.id));
            if (st == RunState::failed) ++call.failed[i];
            if (st != RunState::done && st != RunState::failed) call.complete = false;
            run.index = out.expansion.runs.size();
            out.expansion.rows.push_back({run.index, "", point_count + i});
            out.expansion.runs.push_back(std::move(run));
        }
        point_count += pts.size();
        call.out.assign(pts.size(), analysis::SimulatorOutput{{}, {}, false});
        call.col_mean.assign(pts.size(), {});
        call.col_var.assign(pts.size(), {});
        if (call.complete) {
            for (std::size_t i = 0; i < pts.size(); ++i) {
                // A response at a gamma_n is measured when at least two of its replicas ran (a
                // seed variance needs two); a point none of whose responses was measured is
                // recorded, not emulated. A guard stop removes its own gamma_n only.
                analysis::SimulatorOutput o;
                o.ok = false;
                std::vector<double> cm, cv;
                for (std::size_t k = 0; k < lay.cols.size(); ++k) {
                    std::vector<double> v;
                    for (const std::string& f : files[i][lay.cols[k].second])
                        v.push_back(run_value(lay.cols[k].first, f, sw));
                    if (v.size() < 2) {
                        cm.push_back(kNotMeasured);
                        cv.push_back(kNotMeasured);
                        continue;
                    }
                    double m = 0, s2v = 0;
                    for (double y : v)
                        m += y;
                    m /= static_cast<double>(v.size());
                    for (double y : v)
                        s2v += (y - m) * (y - m);
                    // The variance of the seed mean: the unbiased seed variance over n.
                    const double n = static_cast<double>(v.size());
                    const double var = s2v / (n - 1) / n;
                    const bool finite = std::isfinite(m) && std::isfinite(var);
                    o.ok = o.ok || finite;
                    cm.push_back(finite ? m : kNotMeasured);
                    cv.push_back(finite ? var : kNotMeasured);
                }
                if (o.ok) {
                    o.curve_mean.assign(c.targets.size(), {});
                    o.curve_var.assign(c.targets.size(), {});
                    for (std::size_t t = 0; t < c.targets.size(); ++t) {
                        o.mean.push_back(c.targets[t].crossing ? 0.0 : cm[lay.col_of[t]]);
                        o.var.push_back(c.targets[t].crossing ? 0.0 : cv[lay.col_of[t]]);
                        for (std::size_t k : lay.curve_of[t]) {
                            o.curve_mean[t].push_back(cm[k]);
                            o.curve_var[t].push_back(cv[k]);
                        }
                    }
                    call.col_mean[i] = std::move(cm);
                    call.col_var[i] = std::move(cv);
                }
                call.out[i] = o;
            }
        } else {
            incomplete = true;
        }
        calls.push_back(std::move(call));
        return calls.back().out;
    };
    analysis::HistoryMatchSpec spec;
    spec.levels = lay.levels;
    spec.first_wave_runs = c.first;
    spec.runs_per_wave = c.per_wave;
    spec.candidates = c.candidates;
    spec.cut = c.cut;
    spec.max_waves = c.max_waves;
    spec.seed = sw.seed;
    for (double g : c.gamma_grid)
        spec.ln_gamma_grid.push_back(std::log(g));
    std::optional<analysis::HistoryMatch> hm;
    try {
        hm = analysis::history_match(factors, targets, sim, spec);
    } catch (const WaveIncomplete&) {
    }
    const int planned = wave;
    const int done_waves = incomplete ? planned - 1 : planned;
    if (incomplete) {
        hm.reset();
        if (done_waves > 0) { // the finished waves again, from the outputs already read
            spec.max_waves = done_waves;
            wave = 0;
            last_level = INT_MAX;
            incomplete = false;
            replaying = true;
            hm = analysis::history_match(factors, targets, sim, spec);
        }
    }
    out.waves = planned;
    out.finished =
        !replaying && hm.has_value() && !calls.empty() &&
        std::all_of(calls.begin(), calls.end(), [](const Call& k) { return k.complete; });
    const std::string stop = hm && !hm->waves.empty() ? hm->waves.back().stop : "";
    out.state = out.finished
                    ? "finished after wave " + std::to_string(planned) + ": " + stop
                    : "running: wave " + std::to_string(planned) + " has runs not finished";
    // waves/wave_K.csv
    std::vector<std::string> keys;
    for (const CalibrateFactor& f : c.factors)
        keys.push_back(f.key);
    for (int w = 1; w <= planned; ++w) {
        std::ostringstream s;
        s << "# wave " << w << " of the calibration '" << sw.name
          << "' (docs/calibration.md, \"The calibrate study kind\"): one row per design point; "
             "mean and sd (of the seed mean) per response and gamma_n measured (a transition "
             "target's at every gamma_n of the grid), the implausibility by the validated "
             "emulators of waves 1.."
          << w << " (cut " << text::format_significant(c.cut, 6) << ")\n";
        s << "wave,level";
        for (const std::string& k : keys)
            s << "," << k;
        s << ",runs,failed,ok";
        for (const auto& [response, gi] : lay.cols)
            s << "," << response << "@" << lay.gammas[gi] << "_mean," << response << "@"
              << lay.gammas[gi] << "_sd";
        s << ",implausibility,nroy\n";
        for (const Call& k : calls) {
            if (k.wave != w) continue;
            const bool judged = hm && w <= static_cast<int>(hm->waves.size()) && k.complete;
            for (std::size_t i = 0; i < k.x.size(); ++i) {
                s << w << "," << csv_cell(lay.level_name(c, k.level));
                for (const std::string& t : k.text[i])
                    s << "," << csv_cell(t);
                s << "," << k.runs[i] << "," << k.failed[i] << ","
                  << (!k.complete    ? "pending"
                      : !k.out[i].ok ? "no"
                      : k.failed[i]  ? "partial"
                                     : "yes");
                for (std::size_t t = 0; t < lay.cols.size(); ++t) {
                    if (k.out[i].ok && std::isfinite(k.col_mean[i][t]))
                        s << "," << text::format_significant(k.col_mean[i][t], 6) << ","
                          << text::format_significant(std::sqrt(k.col_var[i][t]), 6);
                    else
                        s << ",,";
                }
                if (judged) {
                    const double I = hm->implausibility(k.level, k.x[i], w);
                    s << "," << text::format_significant(I, 6) << ","
                      << (I <= c.cut ? "yes" : "no");
                } else {
                    s << ",,";
                }
                s << "\n";
            }
        }
        out.files.emplace_back("waves/wave_" + std::to_string(w) + ".csv", s.str());
    }
    // waves/summary.csv
    std::ostringstream s;
    s << "# the waves of the calibration '" << sw.name
      << "': runs, failed runs, the share of each level's box not ruled out yet (NROY) and each "
         "emulator's leave-one-out verdict\n";
    s << "wave,runs,failed,run_seconds,nroy";
    for (int l = 0; l < lay.levels; ++l)
        s << "," << csv_cell("nroy_" + lay.level_name(c, l));
    for (int l = 0; l < lay.levels; ++l)
        for (const CalibrateTarget& t : c.targets)
            s << "," << csv_cell("loo_" + lay.level_name(c, l) + "_" + target_name(t));
    s << ",stop\n";
    if (hm)
        for (const analysis::WaveReport& r : hm->waves) {
            std::size_t runs = 0, failed = 0;
            double seconds = 0;
            for (const Call& k : calls)
                if (k.wave == r.wave)
                    for (std::size_t i = 0; i < k.x.size(); ++i) {
                        runs += k.runs[i];
                        failed += k.failed[i];
                        seconds += k.seconds[i];
                    }
            s << r.wave << "," << runs << "," << failed << ","
              << text::format_significant(seconds, 6) << ","
              << text::format_significant(r.fraction, 6);
            for (double f : r.level_fraction)
                s << "," << text::format_significant(f, 6);
            for (const auto& per_level : r.validation)
                for (const analysis::LooDiagnostics& d : per_level)
                    s << "," << csv_cell((d.passed ? "passed: " : "failed: ") + d.verdict);
            s << "," << csv_cell(replaying && r.wave == done_waves ? "" : r.stop) << "\n";
        }
    if (hm && !hm->waves.empty()) {
        const analysis::WaveReport& r = hm->waves.back();
        s << "# nroy: " << text::format_significant(r.fraction, 6) << " of the space after wave "
          << r.wave;
        for (int l = 0; l < lay.levels; ++l)
            s << "; " << lay.level_name(c, l) << " "
              << text::format_significant(r.level_fraction[l], 6);
        s << "\n";
    }
    s << "# state: " << out.state << "\n";
    out.files.emplace_back("waves/summary.csv", s.str());
    // waves/best.csv: per level still judged, the run design point and the emulated candidate
    // with the smallest implausibility after wave w (the confirmation runs' candidates).
    // A level is judged at wave w unless an earlier wave ruled out all of it.
    const auto level_judged = [&](int w, int l) {
        return w == 1 || hm->waves[static_cast<std::size_t>(w - 2)].level_fraction[l] > 0;
    };
    const auto best_csv = [&](int w, const std::vector<analysis::JudgedCandidates>& judged) {
        std::ostringstream b;
        b << "# the least implausible points of each level after wave " << w
          << " (docs/calibration.md, \"Files\"): kind run = a design point with measured "
             "responses, emulated = the wave's candidate of smallest implausibility; the "
             "largest implausibility over the targets, then each target's (empty: not judged), "
             "then "
             "each target's response as its latest validated emulator predicts it: mean E_ and sd "
             "sd_ (a transition's at its gamma_n)\n";
        b << "wave,level,kind";
        for (const CalibrateFactor& f : c.factors)
            b << "," << csv_cell(f.key);
        b << ",implausibility";
        for (const CalibrateTarget& t : c.targets)
            b << "," << csv_cell("I_" + target_name(t));
        for (const CalibrateTarget& t : c.targets)
            b << "," << csv_cell("E_" + target_name(t)) << "," << csv_cell("sd_" + target_name(t));
        b << "\n";
        for (const analysis::JudgedCandidates& j : judged) {
            const int l = j.level;
            const auto row = [&](const char* kind, const std::vector<double>& x) {
                b << w << "," << csv_cell(lay.level_name(c, l)) << "," << kind;
                for (const std::string& t : factor_texts(l, x))
                    b << "," << csv_cell(t);
                b << "," << text::format_significant(hm->implausibility(l, x, w), 6);
                for (const double I : hm->target_implausibility(l, x, w))
                    b << "," << (std::isnan(I) ? "" : text::format_significant(I, 6));
                for (std::size_t t = 0; t < c.targets.size(); ++t) {
                    const auto p = hm->target_prediction(l, x, t, w);
                    if (p)
                        b << "," << text::format_significant(p->mean, 6) << ","
                          << text::format_significant(std::sqrt(p->var), 6);
                    else
                        b << ",,";
                }
                b << "\n";
            };
            const std::vector<double>* best_run = nullptr;
            double best_I = std::numeric_limits<double>::infinity();
            for (const analysis::HistoryMatch::Run& r : hm->runs)
                if (r.level == l && r.out.ok)
                    if (const double I = hm->implausibility(l, r.x, w); I < best_I) {
                        best_I = I;
                        best_run = &r.x;
                    }
            if (best_run) row("run", *best_run);
            const auto best_cand =
                std::min_element(j.implausibility.begin(), j.implausibility.end());
            if (best_cand != j.implausibility.end())
                row("emulated",
                    j.points[static_cast<std::size_t>(best_cand - j.implausibility.begin())]);
        }
        return b.str();
    };
    // The figures' data (waves/*.csv) and scripts (waves/figures/*.gp, rendered by write_files):
    // docs/calibration.md, "Figures".
    if (hm && !hm->waves.empty()) {
        std::vector<std::string> level_names, target_names, labels;
        for (int l = 0; l < lay.levels; ++l)
            level_names.push_back(lay.level_name(c, l));
        for (const CalibrateTarget& t : c.targets)
            target_names.push_back(target_name(t));
        for (const std::size_t j : lay.continuous)
            labels.push_back((c.factors[j].kind == CalibrateFactor::loguniform ? "ln " : "") +
                             c.factors[j].key);
        out.files.emplace_back("waves/nroy.csv", analysis::nroy_csv(*hm, level_names));
        out.files.emplace_back("waves/figures/nroy.gp",
                               analysis::nroy_gnuplot(level_names,
                                                      static_cast<int>(hm->waves.size()),
                                                      "../nroy.csv", "nroy.png"));
        for (const analysis::WaveReport& r : hm->waves) {
            const std::string w = std::to_string(r.wave);
            // Each level's candidates judged once, for its map, the compatibilities and (after
            // the last wave) the best candidate; a level ruled out entirely by an earlier wave
            // is not judged again.
            std::vector<analysis::JudgedCandidates> judged;
            std::vector<analysis::TargetCompatibility> compat;
            for (int l = 0; l < lay.levels; ++l) {
                if (!level_judged(r.wave, l)) continue;
                judged.push_back(analysis::judge_candidates(*hm, factors, spec, r.wave, l));
                compat.push_back(analysis::target_compatibility(judged.back()));
                const analysis::ImplausibilityMap m =
                    analysis::implausibility_map(judged.back(), factors);
                const std::string base = "map_" + w + "_" + std::to_string(l + 1);
                out.files.emplace_back("waves/" + base + ".csv",
                                       analysis::map_csv(m, factors, labels));
                out.files.emplace_back(
                    "waves/figures/" + base + ".gp",
                    analysis::map_gnuplot(m, factors, labels, c.cut, "../" + base + ".csv",
                                          base + ".png",
                                          sw.name + ", wave " + w + ", level " +
                                              level_names[static_cast<std::size_t>(l)]));
            }
            if (r.wave == static_cast<int>(hm->waves.size()))
                out.files.emplace_back("waves/best.csv", best_csv(r.wave, judged));
            out.files.emplace_back("waves/targets_" + w + ".csv",
                                   analysis::compatibility_csv(compat, level_names, target_names));
            out.files.emplace_back("waves/loo_" + w + ".csv",
                                   analysis::loo_csv(*hm, r.wave, level_names, target_names));
            const std::string gp =
                analysis::loo_gnuplot(*hm, r.wave, level_names, target_names,
                                      "../loo_" + w + ".csv", "loo_" + w + ".png");
            if (!gp.empty()) out.files.emplace_back("waves/figures/loo_" + w + ".gp", gp);
        }
    }
    return out;
}

void write_files(const Prepared& p) {
    if (!p.calibrate) return;
    std::error_code ec;
    const fs::path figures = fs::path(p.dir.root()) / "waves" / "figures";
    fs::create_directories(figures, ec);
    for (const auto& [name, text] : p.calibrate->files)
        write_file_atomic((fs::path(p.dir.root()) / name).string(), text);
    // The figures: each script rendered where gnuplot can (else the data and scripts stay).
    const analysis::GnuplotCheck g = analysis::gnuplot_check();
    if (!g.ok) return;
    for (const auto& [name, text] : p.calibrate->files)
        if (name.starts_with("waves/figures/") && name.ends_with(".gp"))
            if (const std::string err =
                    analysis::run_gnuplot(figures.string(), fs::path(name).filename().string());
                !err.empty())
                std::fprintf(stderr, "calibration figure %s: %s\n", name.c_str(), err.c_str());
}

} // namespace

void register_calibration_kind() {
    register_calibration(replay, check_response);
}

int run_calibration(const RunRequest& req) {
    if (launcher_size() > 1) {
        // One wave's runs per mpirun (as a refinement's round); rank 0 then writes the waves.
        const int status = run_mpi(req);
        if (launcher_rank() == 0) write_files(prepare(req));
        return status;
    }
    const int jobs = req.jobs > 0 ? req.jobs : available_cores();
    int status = 0;
    std::size_t last_runs = 0;
    for (bool first = true;; first = false) {
        Prepared p = prepare(req);
        if (!first && (p.calibrate->finished || p.runs.size() == last_runs)) {
            write_files(p);
            if (!req.quiet)
                std::printf("calibration %s%s\n", p.calibrate->state.c_str(),
                            p.calibrate->finished
                                ? ""
                                : " (runs of other shards or runners); the next `study run` "
                                  "continues it");
            return status;
        }
        last_runs = p.runs.size();
        Session session(p, req, "local", jobs);
        const std::vector<std::size_t> todo = session.begin();
        write_files(p);
        const bool complete = run_local(session, todo, jobs);
        status = session.end(!complete);
        if (!complete) return status;
        if (p.calibrate->finished) {
            if (!req.quiet) std::printf("calibration %s\n", p.calibrate->state.c_str());
            return status;
        }
    }
}

int dry_run_calibration(const RunRequest& req) {
    if (launcher_size() > 1 && launcher_rank() != 0) return 0;
    const Prepared p = prepare(req);
    std::printf("calibration: %d wave%s planned so far (%s); the runs below are every wave's so "
                "far, the last wave's still to run\n",
                p.calibrate->waves, p.calibrate->waves == 1 ? "" : "s", p.calibrate->state.c_str());
    return dry_run(req);
}

} // namespace gs::study
