// Sweep files, the `sample` block (reader.hpp): the method and its options, and each factor's
// distribution (uniform, loguniform, normal, integer, choice) or coupling; the design itself is
// checked by design::check (study/design).
#include "study/sweep/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <regex>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/yaml.hpp"

namespace gs::study {

namespace {

using reader::KeyLines;
using reader::Source;
using text::describe;
using text::format_display;
using text::line_of;

constexpr const char* kSampleKeys = "method, count, levels, second_order, shift_seed, factors";
const std::string kSampleKeyList[] = {"method",       "count",      "levels",
                                      "second_order", "shift_seed", "factors"};
constexpr const char* kDistForms =
    "{uniform: [lo, hi]}, {loguniform: [lo, hi]}, {normal: {mean: m, sd: s, min: a, max: b}} "
    "(min and max optional), {integer: [lo, hi]} or {choice: [value, ...]}";

double dist_number(const Source& src, const YAML::Node& n, const std::string& what,
                   const std::string& key, int line) {
    return src.number(n, key, what, line_of(n, line));
}

} // namespace

namespace reader {

design::Distribution read_distribution(const Source& src, const std::string& key,
                                       const YAML::Node& spec, int line, bool coupled,
                                       const std::string& noun) {
    const std::string where = noun + " '" + key + "'";
    // Copies: the iterator's pairs are temporaries.
    std::vector<std::pair<YAML::Node, YAML::Node>> forms;
    if (spec.IsMap())
        for (const auto& kv : spec)
            if (!(coupled && kv.first.IsScalar() && kv.first.Scalar() == "set"))
                forms.emplace_back(kv.first, kv.second);
    if (!spec.IsMap() || forms.size() != 1 || !forms.front().first.IsScalar())
        src.fail(line_of(spec, line),
                 where + ": expected " + std::string(kDistForms) + (coupled ? " (and 'set')" : "") +
                     ", got " + describe(spec),
                 key);
    const YAML::Node form_node = forms.front().first;
    const std::string form = form_node.Scalar();
    const YAML::Node a = forms.front().second;
    const int aline = line_of(a, line);
    auto pair = [&](const char* what) {
        if (!a.IsSequence() || a.size() != 2)
            src.fail(aline, where + " " + form + ": expected [" + what + "], got " + describe(a),
                     key);
    };
    if (form == "uniform" || form == "loguniform") {
        pair("lo, hi");
        const double lo = dist_number(src, a[0], where + " " + form + " lo", key, aline);
        const double hi = dist_number(src, a[1], where + " " + form + " hi", key, aline);
        if (!(lo < hi))
            src.fail(aline,
                     where + " " + form + ": expected lo < hi, got [" + format_display(lo) + ", " +
                         format_display(hi) + "]",
                     key);
        if (form == "loguniform" && !(lo > 0))
            src.fail(aline, where + " loguniform: expected lo > 0, got " + format_display(lo), key);
        if (form == "uniform") return design::Uniform{lo, hi};
        return design::LogUniform{lo, hi};
    }
    if (form == "integer") {
        pair("lo, hi");
        std::optional<long> b[2];
        for (int k = 0; k < 2; ++k) {
            const auto v =
                text::is_plain_scalar(a[k]) ? text::parse_integer(a[k].Scalar()) : std::nullopt;
            if (!v || v->magnitude > (1ULL << 53))
                src.fail(aline,
                         where + " integer " + (k ? "hi" : "lo") +
                             ": expected an integer of magnitude up to 2^53, got " + describe(a[k]),
                         key);
            const long m = static_cast<long>(v->magnitude);
            b[k] = v->negative ? -m : m;
        }
        if (!(*b[0] < *b[1]))
            src.fail(aline,
                     where + " integer: expected lo < hi, got [" + std::to_string(*b[0]) + ", " +
                         std::to_string(*b[1]) + "]",
                     key);
        return design::Integer{*b[0], *b[1]};
    }
    if (form == "normal") {
        if (!a.IsMap())
            src.fail(aline,
                     where + " normal: expected {mean: m, sd: s} with optional min and max, got " +
                         describe(a),
                     key);
        design::Normal d;
        bool mean = false, sd = false;
        for (const auto& kv : a) {
            const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
            const double v = dist_number(src, kv.second, where + " normal " + k, key, aline);
            if (k == "mean") {
                d.mean = v;
                mean = true;
            } else if (k == "sd") {
                d.sd = v;
                sd = true;
            } else if (k == "min") {
                d.min = v;
            } else if (k == "max") {
                d.max = v;
            } else {
                src.fail(line_of(kv.first, aline),
                         where + " normal: unknown key '" + k + "'; accepted: mean, sd, min, max",
                         key);
            }
        }
        if (!mean || !sd) src.fail(aline, where + " normal: expected both mean and sd", key);
        if (!(d.sd > 0))
            src.fail(aline, where + " normal: expected sd > 0, got " + format_display(d.sd), key);
        if (d.min && d.max && !(*d.min < *d.max))
            src.fail(aline,
                     where + " normal: expected min < max, got " + format_display(*d.min) +
                         " and " + format_display(*d.max),
                     key);
        return d;
    }
    if (form == "choice") {
        if (!a.IsSequence() || a.size() < 2)
            src.fail(aline,
                     where + " choice: expected a sequence of at least two values, got " +
                         describe(a),
                     key);
        // Each value is checked against the base scene (parse_sweep), about 1.5 ms a value on a
        // small scene: 10^6 values took half an hour before saying anything.
        if (a.size() > reader::kMaxChoices)
            src.fail(aline,
                     where + " choice: expected at most " + std::to_string(reader::kMaxChoices) +
                         " values (each is checked against the scene; for a range of integers "
                         "use {integer: [lo, hi]}), got " +
                         describe(a),
                     key);
        design::Choice c;
        std::unordered_set<std::string> listed;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (!a[i].IsScalar())
                src.fail(line_of(a[i], aline),
                         where + " choice value " + std::to_string(i + 1) +
                             ": expected a scalar, got " + describe(a[i]),
                         key);
            if (!listed.insert(a[i].Scalar()).second)
                src.fail(aline, where + " choice: value '" + a[i].Scalar() + "' listed twice", key);
            c.values.push_back(a[i].Scalar());
        }
        return c;
    }
    src.fail(line_of(form_node, line),
             where + ": unknown distribution '" + form + "'; expected " + kDistForms, key);
}

design::Factor read_coupled(const Source& src, const std::string& name, const YAML::Node& spec,
                            int line, std::map<std::string, int>& seen, const ClaimKey& claim,
                            const std::string& noun) {
    const std::string where = noun + " '" + name + "'";
    static const std::regex name_re("[A-Za-z][A-Za-z0-9_]*");
    if (!std::regex_match(name, name_re))
        src.fail(line,
                 where + ": a coupled factor (one with 'set') is named by a word of letters, "
                         "digits and '_' (it sets the scene keys under 'set')",
                 name);
    const std::vector<std::string>& all = scene_keys();
    if (std::find(all.begin(), all.end(), name) != all.end() || name == "variant")
        src.fail(line, where + ": a coupled factor's name must not be a scene key", name);
    if (const auto it = seen.find(name); it != seen.end())
        src.fail(line, where + " given twice (first on line " + std::to_string(it->second) + ")",
                 name);
    seen[name] = line;
    design::Factor out;
    out.key = name;
    out.dist = read_distribution(src, name, spec, line, true, noun);
    if (std::holds_alternative<design::Choice>(out.dist))
        src.fail(line,
                 where + ": a coupled factor needs a numeric distribution (uniform, loguniform, "
                         "normal, integer), not choice",
                 name);
    const YAML::Node set = spec["set"];
    const int sl = line_of(set, line);
    if (!set.IsMap() || set.size() == 0)
        src.fail(sl,
                 where +
                     " set: expected a map of dotted scene keys to {times: c, power: p} "
                     "(the key's value is c x^p), got " +
                     describe(set),
                 name);
    for (const auto& kv : set) {
        const int kl = line_of(kv.first, sl);
        if (!kv.first.IsScalar())
            src.fail(kl, where + " set: expected a dotted scene key, got " + describe(kv.first),
                     name);
        design::Coupling c;
        c.key = kv.first.Scalar();
        claim(c.key, kl, where + " sets");
        const YAML::Node m = kv.second;
        const int ml = line_of(m, kl);
        if (!m.IsMap())
            src.fail(ml,
                     where + " set '" + c.key + "': expected {times: c, power: p}, got " +
                         describe(m),
                     c.key);
        for (const auto& e : m) {
            const std::string k = e.first.IsScalar() ? e.first.Scalar() : "";
            if (k != "times" && k != "power")
                src.fail(line_of(e.first, ml),
                         where + " set '" + c.key + "': unknown key '" + k +
                             "'; accepted: times, power",
                         c.key);
            const double v = src.number(e.second, c.key, where + " set '" + c.key + "' " + k,
                                        line_of(e.second, ml));
            (k == "times" ? c.times : c.power) = v;
        }
        out.set.push_back(std::move(c));
    }
    return out;
}

void read_sample(Sweep& sw, const Source& src, const YAML::Node& v, int key_line,
                 const KeyLines& given) {
    const int line = line_of(v, key_line);
    if (!v.IsMap() || v.size() == 0)
        src.fail(line,
                 "key 'sample': expected a map with the keys " + std::string(kSampleKeys) +
                     ", got " + describe(v),
                 "sample");
    Sample smp;
    smp.line = line;
    std::map<std::string, YAML::Node> keys;
    std::map<std::string, int> lines;
    for (const auto& kv : v) {
        const int kl = line_of(kv.first, line);
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
        if (std::find(std::begin(kSampleKeyList), std::end(kSampleKeyList), k) ==
            std::end(kSampleKeyList))
            src.fail(kl,
                     "sample: unknown key '" + k + "'; accepted keys: " + kSampleKeys +
                         text::did_you_mean(k, kSampleKeyList),
                     "sample." + k);
        if (const auto it = lines.find(k); it != lines.end())
            src.fail(kl,
                     "sample: duplicate key '" + k + "' (first given on line " +
                         std::to_string(it->second) + ")",
                     "sample." + k);
        keys[k] = kv.second;
        lines[k] = kl;
    }
    for (const char* k : {"method", "count", "factors"})
        if (!keys.contains(k))
            src.fail(line, std::string("sample: missing required key '") + k + "'",
                     std::string("sample.") + k);
    design::Design& d = smp.design;
    {
        const YAML::Node& n = keys["method"];
        const auto m = n.IsScalar() ? design::method_of(n.Scalar()) : std::nullopt;
        if (!m) {
            std::string names;
            for (std::size_t i = 0; i < std::size(design::kMethods); ++i)
                names += std::string(i == 0                                 ? ""
                                     : i + 1 == std::size(design::kMethods) ? " or "
                                                                            : ", ") +
                         design::method_name(design::kMethods[i]);
            src.fail(lines["method"],
                     "sample key 'method': expected " + names + ", got " + describe(n),
                     "sample.method");
        }
        d.method = *m;
    }
    // The range stated is the range accepted (design::check's own minimum included).
    auto count_of = [&](const char* k, std::uint64_t min, std::uint64_t max) {
        const YAML::Node& n = keys[k];
        const auto c = text::is_plain_scalar(n) ? text::parse_count(n.Scalar()) : std::nullopt;
        if (!c || *c < min || *c > max)
            src.fail(lines[k],
                     std::string("sample key '") + k + "': expected an integer in [" +
                         std::to_string(min) + ", " + std::to_string(max) + "]" +
                         (d.method == design::Method::morris && k == std::string("count")
                              ? " (morris: the number of trajectories)"
                          : d.method == design::Method::saltelli && k == std::string("count")
                              ? " (saltelli: the number of base rows)"
                              : "") +
                         ", got " + describe(n),
                     std::string("sample.") + k);
        return static_cast<int>(*c);
    };
    d.count = count_of("count", static_cast<std::uint64_t>(design::min_count(d.method)), kMaxCount);
    if (keys.contains("levels")) {
        if (d.method != design::Method::morris)
            src.fail(lines["levels"], "sample key 'levels': only morris takes levels",
                     "sample.levels");
        d.levels = count_of("levels", 2, 1000);
    }
    if (keys.contains("second_order")) {
        const YAML::Node& n = keys["second_order"];
        if (d.method != design::Method::saltelli)
            src.fail(lines["second_order"], "sample key 'second_order': only saltelli takes it",
                     "sample.second_order");
        if (!text::is_plain_scalar(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
            src.fail(lines["second_order"],
                     "sample key 'second_order': expected true or false, got " + describe(n),
                     "sample.second_order");
        d.second_order = n.Scalar() == "true";
    }
    if (keys.contains("shift_seed")) {
        const YAML::Node& n = keys["shift_seed"];
        const auto c = text::is_plain_scalar(n) ? text::parse_count(n.Scalar()) : std::nullopt;
        if (!c)
            src.fail(lines["shift_seed"],
                     "sample key 'shift_seed': expected a non-negative integer, got " + describe(n),
                     "sample.shift_seed");
        d.shift_seed = *c;
    }
    const YAML::Node& f = keys["factors"];
    if (!f.IsMap() || f.size() == 0)
        src.fail(lines["factors"],
                 "sample key 'factors': expected a map of dotted scene keys to distributions (" +
                     std::string(kDistForms) + "), got " + describe(f),
                 "sample.factors");
    std::map<std::string, int> seen; // factor names and the scene keys the factors set
    // A scene key that a factor (or one of its couplings) sets: not also given elsewhere.
    auto claim = [&](const std::string& key, int kl, const std::string& what) {
        src.check_key(key, kl, what);
        if (const auto it = given.find(key); it != given.end())
            src.fail(kl,
                     what + " '" + key + "' is also an axis or a 'set' value (line " +
                         std::to_string(it->second) + ")",
                     key);
        for (const Variant& var : sw.variants)
            for (const Axis& a : var.set)
                if (a.key == key)
                    src.fail(kl,
                             what + " '" + key + "' is also set by variant '" + var.name +
                                 "' (line " + std::to_string(a.line) + ")",
                             key);
        if (const auto it = seen.find(key); it != seen.end())
            src.fail(kl,
                     what + " '" + key + "' given twice (first on line " +
                         std::to_string(it->second) + ")",
                     key);
        seen[key] = kl;
    };
    for (const auto& kv : f) {
        const int fl = line_of(kv.first, lines["factors"]);
        if (!kv.first.IsScalar())
            src.fail(fl, "expected a dotted scene key, got " + describe(kv.first));
        const std::string key = kv.first.Scalar();
        const bool coupled = kv.second.IsMap() && kv.second["set"].IsDefined();
        design::Factor factor;
        factor.key = key;
        if (!coupled) {
            claim(key, fl, "sample factor");
            factor.dist = read_distribution(src, key, kv.second, fl, false, "sample factor");
        } else {
            factor = read_coupled(src, key, kv.second, fl, seen, claim, "sample factor");
        }
        d.factors.push_back(std::move(factor));
        smp.factor_lines.push_back(fl);
    }
    if (const auto e = design::check(d)) {
        int el = line;
        if (e->key == "count" || e->key == "levels" || e->key == "shift_seed")
            el = lines[e->key];
        else if (e->key.starts_with("factors."))
            for (std::size_t i = 0; i < d.factors.size(); ++i)
                if ("factors." + d.factors[i].key == e->key) el = smp.factor_lines[i];
        src.fail(el, "sample: " + e->key + ": " + e->message, "sample." + e->key);
    }
    sw.sample = std::move(smp);
}

} // namespace reader
} // namespace gs::study
