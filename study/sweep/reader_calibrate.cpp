// Sweep files, the `calibrate` block (reader.hpp; docs/calibration.md, "The calibrate study
// kind"): the factors and their ranges, the targets (a response at a gamma_n, its value and
// errors), the replicas and the waves. Also the registry of the binary's calibration replayer
// (sweep.hpp register_calibration).
#include "study/sweep/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/yaml.hpp"

namespace gs::study {

namespace {

struct Registry {
    CalibrationReplayer replay;
    CalibrationResponseCheck check;
};

Registry& registry() {
    static Registry r;
    return r;
}

} // namespace

void register_calibration(CalibrationReplayer replay, CalibrationResponseCheck check) {
    registry() = {std::move(replay), std::move(check)};
}

CalibrationReplay replay_calibration(const Sweep& sweep, const std::string& root) {
    if (!registry().replay)
        throw InputError(sweep.file + ":" + std::to_string(sweep.calibrate->line) +
                         ": key 'calibrate': this program cannot run calibrations (the `study` "
                         "binary replays their waves with the analysis)");
    return registry().replay(sweep, root);
}

namespace reader {

namespace {

using text::describe;
using text::line_of;

constexpr const char* kKeys = "factors, targets, gamma_n, replicas, waves";
const std::string kKeyList[] = {"factors", "targets", "gamma_n", "replicas", "waves"};
constexpr const char* kTargetKeys = "response, gamma_n, value, sd, discrepancy_sd (a value), or "
                                    "response, crosses, at_gamma_n, ln_sd, discrepancy_sd (a "
                                    "transition)";
const std::string kTargetKeyList[] = {"response", "gamma_n",    "value", "sd",
                                      "crosses",  "at_gamma_n", "ln_sd", "discrepancy_sd"};
constexpr const char* kWaveKeys = "first, per_wave, candidates, max, cut";
const std::string kWaveKeyList[] = {"first", "per_wave", "candidates", "max", "cut"};
constexpr const char* kForms =
    "{uniform: [lo, hi]}, {loguniform: [lo, hi]}, {integer: [lo, hi]} or {choice: [v, ...]} "
    "(a coupled factor: a name with one numeric range and 'set: {key: {times: c, power: p}}')";

/// The entries of a map block: unknown and duplicate keys refused; key -> (node, line).
std::map<std::string, std::pair<YAML::Node, int>> entries(const Source& src, const YAML::Node& v,
                                                          int line, const std::string& where,
                                                          const char* list,
                                                          std::span<const std::string> known) {
    if (!v.IsMap() || v.size() == 0)
        src.fail(line, where + ": expected a map with the keys " + list + ", got " + describe(v),
                 where);
    std::map<std::string, std::pair<YAML::Node, int>> out;
    for (const auto& kv : v) {
        const int l = line_of(kv.first, line);
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
        if (std::find(known.begin(), known.end(), k) == known.end())
            src.fail(l,
                     where + ": unknown key '" + k + "'; accepted keys: " + list +
                         text::did_you_mean(k, known),
                     where + "." + k);
        if (out.contains(k))
            src.fail(l,
                     where + ": duplicate key '" + k + "' (first given on line " +
                         std::to_string(out[k].second) + ")",
                     where + "." + k);
        out[k] = {kv.second, line_of(kv.second, l)};
    }
    return out;
}

int count(const Source& src, const YAML::Node& n, int line, const std::string& key,
          std::uint64_t lo, std::uint64_t hi, const std::string& what) {
    const std::optional<std::uint64_t> c =
        text::is_plain_scalar(n) ? text::parse_count(n.Scalar()) : std::nullopt;
    if (!c || *c < lo || *c > hi)
        src.fail(line,
                 "key '" + key + "': expected an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "] (" + what + "), got " + describe(n),
                 key);
    return static_cast<int>(*c);
}

double finite(const Source& src, const YAML::Node& n, int line, const std::string& key,
              const std::string& what) {
    const double v = src.number(n, key, "key '" + key + "'", line);
    if (!std::isfinite(v))
        src.fail(line, "key '" + key + "': expected a finite number (" + what + ")", key);
    return v;
}

/// A factor that is not coupled: a choice (at most 20 levels, one emulator each) or a bounded
/// numeric range read by the sample block's reader (reader_sample.cpp); a coupled one (a name
/// with `set`) by the sample block's coupled reader. A normal distribution has no box.
CalibrateFactor read_factor(const Source& src, const std::string& key, const YAML::Node& spec,
                            int line, std::map<std::string, int>& seen, const ClaimKey& claim) {
    const std::string where = "calibrate factor '" + key + "'";
    CalibrateFactor f;
    f.key = key;
    f.line = line;
    const bool coupled = spec.IsMap() && spec["set"].IsDefined();
    if (!spec.IsMap() || spec.size() != (coupled ? 2u : 1u) || !spec.begin()->first.IsScalar())
        src.fail(line, where + ": expected " + std::string(kForms) + ", got " + describe(spec),
                 key);
    std::string form;
    YAML::Node a;
    for (const auto& kv : spec)
        if (kv.first.IsScalar() && kv.first.Scalar() != "set") {
            form = kv.first.Scalar();
            a = kv.second;
        }
    const int aline = line_of(a, line);
    if (form == "choice" && !coupled) {
        claim(key, line, "calibrate factor");
        if (!a.IsSequence() || a.size() < 2 || a.size() > 20)
            src.fail(aline,
                     where + " choice: expected 2 to 20 values (one emulator each), got " +
                         describe(a),
                     key);
        std::set<std::string> listed;
        for (const YAML::Node& c : a) {
            if (!c.IsScalar())
                src.fail(aline, where + " choice: expected scalars, got " + describe(c), key);
            if (!listed.insert(c.Scalar()).second)
                src.fail(aline, where + " choice: value '" + c.Scalar() + "' listed twice", key);
            f.choices.push_back({c.Scalar(), c.Tag() == "!"});
        }
        f.kind = CalibrateFactor::choice;
        return f;
    }
    if (form != "uniform" && form != "loguniform" && form != "integer" && form != "choice")
        src.fail(line_of(spec.begin()->first, line),
                 where + ": unknown range '" + form + "'; expected " + kForms +
                     (form == "normal" ? " (a calibration's factors need a bounded box)" : ""),
                 key);
    design::Distribution d;
    if (coupled) {
        const design::Factor df =
            read_coupled(src, key, spec, line, seen, claim, "calibrate factor");
        d = df.dist;
        f.set = df.set;
    } else {
        claim(key, line, "calibrate factor");
        d = read_distribution(src, key, spec, line, false, "calibrate factor");
    }
    if (const auto* u = std::get_if<design::Uniform>(&d)) {
        f.kind = CalibrateFactor::uniform;
        f.lo = u->lo;
        f.hi = u->hi;
    } else if (const auto* l = std::get_if<design::LogUniform>(&d)) {
        f.kind = CalibrateFactor::loguniform;
        f.lo = l->lo;
        f.hi = l->hi;
    } else if (const auto* n = std::get_if<design::Integer>(&d)) {
        f.kind = CalibrateFactor::integer;
        f.lo = static_cast<double>(n->lo);
        f.hi = static_cast<double>(n->hi);
    }
    if (!std::isfinite(f.lo) || !std::isfinite(f.hi))
        src.fail(aline, where + " " + form + ": expected finite bounds", key);
    return f;
}

} // namespace

void read_calibrate(Sweep& sw, const Source& src, const YAML::Node& v, int key_line,
                    const KeyLines& given) {
    Calibrate c;
    c.line = key_line;
    if (!sw.groups.empty() || !sw.variants.empty() || sw.sample || sw.refine)
        src.fail(key_line,
                 "key 'calibrate': a calibration designs its own runs; it takes no vary, zip, "
                 "variants, sample or refine block (fixed values go in 'set')",
                 "calibrate");
    if (sw.replicas != 1)
        src.fail(key_line,
                 "key 'calibrate': the seeds per point of a calibration are "
                 "'calibrate.replicas'; remove the sweep's top-level 'replicas' (" +
                     std::to_string(sw.replicas) + ")",
                 "replicas");
    const auto top = entries(src, v, key_line, "calibrate", kKeys, kKeyList);
    for (const char* k : {"factors", "targets", "waves"})
        if (!top.contains(k))
            src.fail(key_line,
                     std::string("calibrate: missing required key '") + k + "' (" + kKeys + ")",
                     std::string("calibrate.") + k);
    // factors: scene keys, not gamma_n (each target sets it), not given by `set`.
    {
        const auto& [fn, fline] = top.at("factors");
        if (!fn.IsMap() || fn.size() == 0)
            src.fail(fline,
                     "key 'calibrate.factors': expected a map of scene keys to " +
                         std::string(kForms) + ", got " + describe(fn),
                     "calibrate.factors");
        std::map<std::string, int> seen; // factor names and the scene keys they set
        const ClaimKey claim = [&](const std::string& key, int kl, const std::string& what) {
            src.check_key(key, kl, what);
            if (key == "material.gamma_n")
                src.fail(kl,
                         what + " 'material.gamma_n': gamma_n is the targets' axis (each target "
                                "names its gamma_n, the transitions the block's gamma_n grid), "
                                "not a factor",
                         key);
            if (given.contains(key))
                src.fail(kl,
                         what + " '" + key + "': also given by 'set' on line " +
                             std::to_string(given.at(key)),
                         key);
            if (const auto it = seen.find(key); it != seen.end())
                src.fail(kl,
                         what + " '" + key + "': given twice (first on line " +
                             std::to_string(it->second) + ")",
                         key);
            seen[key] = kl;
        };
        for (const auto& kv : fn) {
            const int l = line_of(kv.first, fline);
            if (!kv.first.IsScalar())
                src.fail(l,
                         "calibrate factor: expected a dotted scene key or a coupled factor's "
                         "name, got " +
                             describe(kv.first),
                         "calibrate.factors");
            c.factors.push_back(read_factor(src, kv.first.Scalar(), kv.second, l, seen, claim));
        }
        if (std::none_of(c.factors.begin(), c.factors.end(), [](const CalibrateFactor& f) {
                return f.kind != CalibrateFactor::choice;
            }))
            src.fail(fline,
                     "key 'calibrate.factors': expected at least one uniform, loguniform or "
                     "integer factor (the emulators are functions of the numeric factors)",
                     "calibrate.factors");
    }
    if (given.contains("material.gamma_n"))
        src.fail(given.at("material.gamma_n"),
                 "set 'material.gamma_n': a calibration sets gamma_n from its targets",
                 "material.gamma_n");
    // targets
    {
        const auto& [tn, tline] = top.at("targets");
        if (!tn.IsSequence() || tn.size() == 0)
            src.fail(tline,
                     "key 'calibrate.targets': expected a list of {" + std::string(kTargetKeys) +
                         "}, got " + describe(tn),
                     "calibrate.targets");
        std::set<std::pair<std::string, double>> seen;
        for (std::size_t i = 0; i < tn.size(); ++i) {
            const std::string where = "calibrate.targets[" + std::to_string(i + 1) + "]";
            const int l = line_of(tn[i], tline);
            const auto t = entries(src, tn[i], l, where, kTargetKeys, kTargetKeyList);
            CalibrateTarget g;
            g.line = l;
            g.crossing = t.contains("crosses");
            for (const char* k : {"gamma_n", "value", "sd", "at_gamma_n", "ln_sd"}) {
                const bool own =
                    g.crossing == (std::string(k) == "at_gamma_n" || std::string(k) == "ln_sd");
                if (!own && t.contains(k))
                    src.fail(t.at(k).second,
                             where + ": key '" + k + "' belongs to " +
                                 (g.crossing ? "a value target (this one, with 'crosses', is a "
                                               "transition: response, crosses, at_gamma_n, "
                                               "ln_sd, discrepancy_sd)"
                                             : "a transition target (with 'crosses')"),
                             where + "." + k);
            }
            for (const char* k : {"response", "gamma_n", "value", "sd"}) {
                const std::string key = !g.crossing                   ? k
                                        : std::string(k) == "gamma_n" ? "at_gamma_n"
                                        : std::string(k) == "value"   ? "crosses"
                                        : std::string(k) == "sd"      ? "ln_sd"
                                                                      : k;
                if (!t.contains(key))
                    src.fail(l,
                             where + ": missing required key '" + key + "' (" + kTargetKeys + ")",
                             where + "." + key);
            }
            const auto& [rn, rline] = t.at("response");
            if (!rn.IsScalar() || rn.Scalar().empty())
                src.fail(rline, "key '" + where + ".response': expected a response name",
                         where + ".response");
            g.response = rn.Scalar();
            if (registry().check)
                if (const std::string why = registry().check(g.response); !why.empty())
                    src.fail(rline, "key '" + where + ".response': " + why, where + ".response");
            const std::string gkey = g.crossing ? "at_gamma_n" : "gamma_n";
            const auto& [gn, gline] = t.at(gkey);
            g.gamma_n = finite(src, gn, gline, where + "." + gkey, "gamma_n > 0");
            if (!(g.gamma_n > 0))
                src.fail(gline, "key '" + where + "." + gkey + "': expected a number > 0",
                         where + "." + gkey);
            g.gamma_text = text::format_display(g.gamma_n);
            const std::string vkey = g.crossing ? "crosses" : "value";
            g.value = finite(src, t.at(vkey).first, t.at(vkey).second, where + "." + vkey,
                             g.crossing ? "the level the response crosses" : "the observed value");
            const std::string skey = g.crossing ? "ln_sd" : "sd";
            const auto& [sn, sline] = t.at(skey);
            const double e =
                finite(src, sn, sline, where + "." + skey, "the observation error, > 0");
            if (!(e > 0))
                src.fail(sline,
                         "key '" + where + "." + skey +
                             "': expected a number > 0 (the observation error" +
                             (g.crossing ? " of ln gamma_n)" : ")"),
                         where + "." + skey);
            (g.crossing ? g.ln_sd : g.sd) = e;
            if (t.contains("discrepancy_sd")) {
                const auto& [dn, dline] = t.at("discrepancy_sd");
                g.discrepancy_sd = finite(src, dn, dline, where + ".discrepancy_sd", ">= 0");
                if (!(g.discrepancy_sd >= 0))
                    src.fail(dline, "key '" + where + ".discrepancy_sd': expected a number >= 0",
                             where + ".discrepancy_sd");
            }
            if (!seen.insert({g.response + (g.crossing ? " crossing" : ""), g.gamma_n}).second)
                src.fail(l,
                         where + ": response '" + g.response + "' " +
                             (g.crossing ? "crossing at gamma_n " : "at gamma_n ") + g.gamma_text +
                             " is already a target",
                         where);
            c.targets.push_back(std::move(g));
        }
    }
    // gamma_n: the grid the transition targets are emulated on (and only they).
    {
        const bool crossing = std::any_of(c.targets.begin(), c.targets.end(),
                                          [](const CalibrateTarget& t) { return t.crossing; });
        if (crossing && !top.contains("gamma_n"))
            src.fail(key_line,
                     "calibrate: missing key 'gamma_n', the grid the transition targets are "
                     "emulated on (a list of at least 3 gamma_n, ascending, around each "
                     "transition's at_gamma_n)",
                     "calibrate.gamma_n");
        if (top.contains("gamma_n")) {
            const auto& [gn, gline] = top.at("gamma_n");
            c.gamma_line = gline;
            if (!crossing)
                src.fail(gline,
                         "key 'calibrate.gamma_n': a gamma_n grid is for transition targets "
                         "(with 'crosses'); value targets name their own gamma_n",
                         "calibrate.gamma_n");
            if (!gn.IsSequence() || gn.size() < 3 || gn.size() > 50)
                src.fail(gline,
                         "key 'calibrate.gamma_n': expected a list of 3 to 50 numbers > 0, "
                         "ascending, got " +
                             describe(gn),
                         "calibrate.gamma_n");
            for (const YAML::Node& e : gn) {
                const double g = finite(src, e, gline, "calibrate.gamma_n", "gamma_n > 0");
                if (!(g > 0) || (!c.gamma_grid.empty() && !(g > c.gamma_grid.back())))
                    src.fail(gline,
                             "key 'calibrate.gamma_n': expected numbers > 0 in ascending order, "
                             "got " +
                                 text::format_display(g) +
                                 (c.gamma_grid.empty()
                                      ? ""
                                      : " after " + text::format_display(c.gamma_grid.back())),
                             "calibrate.gamma_n");
                c.gamma_grid.push_back(g);
                c.gamma_grid_text.push_back(text::format_display(g));
            }
            for (const CalibrateTarget& t : c.targets)
                if (t.crossing &&
                    (t.gamma_n < c.gamma_grid.front() || t.gamma_n > c.gamma_grid.back()))
                    src.fail(t.line,
                             "key 'calibrate.targets': the transition of '" + t.response +
                                 "' at gamma_n " + t.gamma_text +
                                 " lies outside the gamma_n grid [" + c.gamma_grid_text.front() +
                                 ", " + c.gamma_grid_text.back() + "] (line " +
                                 std::to_string(gline) + "): the emulator would extrapolate",
                             "calibrate.targets");
        }
    }
    if (top.contains("replicas")) {
        const auto& [rn, rline] = top.at("replicas");
        c.replicas = count(src, rn, rline, "calibrate.replicas", 2, 1000,
                           "seeds per point and gamma_n; two at least, for the noise of the mean");
    }
    {
        const auto& [wn, wline] = top.at("waves");
        const auto w = entries(src, wn, wline, "calibrate.waves", kWaveKeys, kWaveKeyList);
        for (const char* k : {"first", "per_wave", "max"})
            if (!w.contains(k))
                src.fail(wline,
                         std::string("calibrate.waves: missing required key '") + k + "' (" +
                             kWaveKeys + ")",
                         std::string("calibrate.waves.") + k);
        std::size_t continuous = 0;
        for (const CalibrateFactor& f : c.factors)
            continuous += f.kind != CalibrateFactor::choice;
        c.first = count(src, w.at("first").first, w.at("first").second, "calibrate.waves.first",
                        continuous + 3, 100000,
                        "design points per level in wave 1; an emulator needs factors + 3");
        c.per_wave = count(src, w.at("per_wave").first, w.at("per_wave").second,
                           "calibrate.waves.per_wave", 1, 100000, "design points per level");
        c.max_waves = count(src, w.at("max").first, w.at("max").second, "calibrate.waves.max", 1,
                            100, "waves at most");
        // Wave 1's runs (every level, every distinct gamma_n, every replica) within the limit
        // on a sweep's runs, the product taken in floating point (no overflow).
        {
            long double levels = 1;
            for (const CalibrateFactor& f : c.factors)
                if (f.kind == CalibrateFactor::choice)
                    levels *= static_cast<long double>(f.choices.size());
            std::set<std::string> gammas; // as the replayer counts them: by the scene's text
            for (const CalibrateTarget& t : c.targets)
                if (!t.crossing) gammas.insert(t.gamma_text);
            gammas.insert(c.gamma_grid_text.begin(), c.gamma_grid_text.end());
            const long double runs =
                levels * c.first * static_cast<long double>(gammas.size()) * c.replicas;
            if (runs > static_cast<long double>(kMaxRuns))
                src.fail(w.at("first").second,
                         "key 'calibrate.waves.first': wave 1 would make " +
                             text::format_display(static_cast<double>(runs)) + " runs (" +
                             std::to_string(c.first) + " points x " +
                             text::format_display(static_cast<double>(levels)) + " levels x " +
                             std::to_string(gammas.size()) + " gamma_n x " +
                             std::to_string(c.replicas) + " replicas), more than the " +
                             std::to_string(kMaxRuns) + " a sweep may have",
                         "calibrate.waves.first");
        }
        if (w.contains("candidates"))
            c.candidates = count(src, w.at("candidates").first, w.at("candidates").second,
                                 "calibrate.waves.candidates", 100, 10000000,
                                 "quasi-random candidates per level and wave");
        if (w.contains("cut")) {
            const auto& [cn, cline] = w.at("cut");
            c.cut = finite(src, cn, cline, "calibrate.waves.cut", "the implausibility cut, > 0");
            if (!(c.cut > 0))
                src.fail(cline, "key 'calibrate.waves.cut': expected a number > 0",
                         "calibrate.waves.cut");
        }
    }
    sw.calibrate = std::move(c);
}

} // namespace reader

} // namespace gs::study
