// Sweep files -> Sweep (sweep.hpp): the top-level keys, the `set` values and the `vary`/`zip` axes
// read and checked, with messages in the scene parser's form "<file>:<line>: key '<key>':
// expected ..., got ..." (text::SourceError). The expansion into runs is expand.cpp.
#include "study/sweep/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <system_error>

#include "engine/core/errors.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"
#include "study/sweep/refine.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace {

using text::describe;
using text::format_display;
using text::line_of;

constexpr const char* kTopKeys =
    "name, scene, seed, replicas, output, set, vary, zip, variants, sample, refine, analysis";
const std::string kTopKeyList[] = {"name", "scene", "seed",     "replicas", "output", "set",
                                   "vary", "zip",   "variants", "sample",   "refine", "analysis"};
constexpr const char* kRefineKeys = "axis, response, width, max_runs, replicas";
const std::string kRefineKeyList[] = {"axis", "response", "width", "max_runs", "replicas"};
constexpr const char* kSampleKeys = "method, count, levels, second_order, shift_seed, factors";
const std::string kSampleKeyList[] = {"method",       "count",      "levels",
                                      "second_order", "shift_seed", "factors"};
constexpr const char* kDistForms =
    "{uniform: [lo, hi]}, {loguniform: [lo, hi]}, {normal: {mean: m, sd: s, min: a, max: b}} "
    "(min and max optional), {integer: [lo, hi]} or {choice: [value, ...]}";
constexpr const char* kAxisForms =
    "values: [v, ...], linspace: [first, last, count] or logspace: [first, last, count]";

/// v rounded to 12 significant digits (so the last bits of pow() never reach a run's identity).
double round12(double v) {
    char buf[40];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 11);
    double out = v;
    std::from_chars(buf, res.ptr, out);
    return out;
}

class SweepReader {
  public:
    explicit SweepReader(std::string file)
        : file_(std::move(file)) {}

    Sweep read(const std::string& content) {
        Sweep sw;
        sw.file = file_;
        sw.text = content;
        const YAML::Node root = text::load_yaml(content, file_);
        if (!root.IsMap() || root.size() == 0)
            fail(root.IsDefined() && !root.IsNull() ? line_of(root, 1) : 1,
                 "expected a map of sweep keys (" + std::string(kTopKeys) + "), got " +
                     describe(root));

        std::map<std::string, YAML::Node> top;
        std::map<std::string, int> key_line;
        for (const auto& kv : root) {
            const int line = line_of(kv.first, 1);
            if (!kv.first.IsScalar()) fail(line, "expected a key name, got " + describe(kv.first));
            const std::string k = kv.first.Scalar();
            if (std::find(std::begin(kTopKeyList), std::end(kTopKeyList), k) ==
                std::end(kTopKeyList))
                fail(line,
                     "unknown key '" + k + "'; accepted keys at the top level: " + kTopKeys +
                         text::did_you_mean(k, kTopKeyList),
                     k);
            if (key_line.contains(k))
                fail(line,
                     "duplicate key '" + k + "' (first given on line " +
                         std::to_string(key_line[k]) + ")",
                     k);
            key_line[k] = line;
            top[k] = kv.second;
        }
        auto require = [&](const char* k, const char* what) {
            if (!top.contains(k))
                fail(1, std::string("missing required key '") + k + "' (" + what + ")", k);
        };
        require("name", "the sweep's name; the default output folder is results/<name>");
        require("scene", "the base scene file, relative to the sweep file");
        require("seed", "the master seed, a non-negative integer");

        // name
        {
            const YAML::Node& n = top["name"];
            const int line = line_of(n, key_line["name"]);
            const bool ok = n.IsScalar() && !n.Scalar().empty() &&
                            std::all_of(n.Scalar().begin(), n.Scalar().end(),
                                        [](char c) {
                                            return std::isalnum(static_cast<unsigned char>(c)) ||
                                                   c == '.' || c == '_' || c == '-';
                                        }) &&
                            n.Scalar() != "." && n.Scalar() != "..";
            if (!ok)
                fail(line,
                     "key 'name': expected a name of letters, digits, '.', '_' and '-', got " +
                         describe(n),
                     "name");
            sw.name = n.Scalar();
        }
        // seed
        {
            const YAML::Node& n = top["seed"];
            const int line = line_of(n, key_line["seed"]);
            const std::optional<std::uint64_t> v =
                text::is_plain_scalar(n) ? text::parse_count(n.Scalar()) : std::nullopt;
            if (!v)
                fail(line, "key 'seed': expected a non-negative integer, got " + describe(n),
                     "seed");
            sw.seed = *v;
        }
        // replicas
        if (top.contains("replicas")) {
            const YAML::Node& n = top["replicas"];
            const int line = line_of(n, key_line["replicas"]);
            const std::optional<std::uint64_t> v =
                text::is_plain_scalar(n) ? text::parse_count(n.Scalar()) : std::nullopt;
            if (!v || *v < 1 || *v > 1000000)
                fail(line,
                     "key 'replicas': expected an integer in [1, 1000000], got " + describe(n),
                     "replicas");
            sw.replicas = static_cast<int>(*v);
        }
        // output
        if (top.contains("output")) {
            const YAML::Node& n = top["output"];
            if (!n.IsScalar() || n.Scalar().empty())
                fail(line_of(n, key_line["output"]),
                     "key 'output': expected a folder path (relative to the working directory), "
                     "got " +
                         describe(n),
                     "output");
            sw.output = n.Scalar();
            sw.output_line = line_of(n, key_line["output"]);
        } else {
            sw.output = (fs::path("results") / sw.name).string();
        }
        // scene
        {
            const YAML::Node& n = top["scene"];
            const int line = line_of(n, key_line["scene"]);
            sw.scene_line = line;
            if (!n.IsScalar() || n.Scalar().empty())
                fail(line, "key 'scene': expected the path of a scene file, got " + describe(n),
                     "scene");
            const fs::path p = fs::path(n.Scalar()).is_absolute()
                                   ? fs::path(n.Scalar())
                                   : fs::path(file_).parent_path() / n.Scalar();
            sw.scene_file = p.lexically_normal().string();
            std::error_code ec;
            if (fs::is_directory(p, ec))
                fail(line,
                     "key 'scene': cannot read scene file '" + sw.scene_file +
                         "': it is a directory",
                     "scene");
            std::ifstream in(p, std::ios::binary);
            if (!in)
                fail(line,
                     "key 'scene': cannot read scene file '" + sw.scene_file +
                         "': " + std::strerror(errno),
                     "scene");
            std::ostringstream s;
            s << in.rdbuf();
            sw.scene_text = s.str();
        }
        // fixed values
        std::map<std::string, int> axis_lines;
        if (top.contains("set")) {
            const YAML::Node& v = top["set"];
            const int line = line_of(v, key_line["set"]);
            if (!v.IsMap() || v.size() == 0)
                fail(line,
                     "key 'set': expected a map of dotted scene keys to values, got " + describe(v),
                     "set");
            for (const auto& kv : v) {
                Axis a;
                a.line = line_of(kv.first, line);
                if (!kv.first.IsScalar())
                    fail(a.line, "expected a dotted scene key, got " + describe(kv.first));
                a.key = kv.first.Scalar();
                check_key(a.key, a.line, "set");
                if (const auto it = axis_lines.find(a.key); it != axis_lines.end())
                    fail(a.line,
                         "set '" + a.key + "' given twice (first on line " +
                             std::to_string(it->second) + ")",
                         a.key);
                axis_lines[a.key] = a.line;
                if (!kv.second.IsScalar())
                    fail(line_of(kv.second, a.line),
                         "set '" + a.key + "': expected a scalar value, got " + describe(kv.second),
                         a.key);
                a.values.push_back({kv.second.Scalar(), kv.second.Tag() == "!"});
                sw.set.push_back(std::move(a));
            }
        }
        // axes
        if (top.contains("vary")) {
            const YAML::Node& v = top["vary"];
            const int line = line_of(v, key_line["vary"]);
            if (!v.IsMap() || v.size() == 0)
                fail(line,
                     "key 'vary': expected a map of dotted scene keys to axes (" +
                         std::string(kAxisForms) + "), got " + describe(v),
                     "vary");
            for (const auto& kv : v) {
                AxisGroup g;
                g.axes.push_back(read_axis(kv.first, kv.second, axis_lines));
                g.line = g.axes.back().line;
                sw.groups.push_back(std::move(g));
            }
        }
        if (top.contains("zip")) {
            const YAML::Node& z = top["zip"];
            const int line = line_of(z, key_line["zip"]);
            if (!z.IsSequence() || z.size() == 0)
                fail(line,
                     "key 'zip': expected a sequence of groups, each a map of dotted scene "
                     "keys to axes of equal length, got " +
                         describe(z),
                     "zip");
            for (std::size_t gi = 0; gi < z.size(); ++gi) {
                const YAML::Node& gn = z[gi];
                const int gline = line_of(gn, line);
                const std::string gname = "zip group " + std::to_string(gi + 1);
                if (!gn.IsMap() || gn.size() == 0)
                    fail(gline, gname + ": expected a map of dotted scene keys to axes, got " +
                                    describe(gn));
                AxisGroup g;
                g.zipped = true;
                g.line = gline;
                for (const auto& kv : gn)
                    g.axes.push_back(read_axis(kv.first, kv.second, axis_lines));
                for (const Axis& a : g.axes) {
                    if (a.values.size() != g.axes.front().values.size())
                        fail(gline, gname + ": expected axes of equal length, got '" +
                                        g.axes.front().key + "' with " +
                                        std::to_string(g.axes.front().values.size()) +
                                        " values and '" + a.key + "' with " +
                                        std::to_string(a.values.size()));
                }
                sw.groups.push_back(std::move(g));
            }
        }
        if (top.contains("variants"))
            read_variants(sw, top["variants"], key_line["variants"], axis_lines);
        if (top.contains("sample")) read_sample(sw, top["sample"], key_line["sample"], axis_lines);
        if (top.contains("refine")) read_refine(sw, top["refine"], key_line["refine"]);
        return sw;
    }

  private:
    void read_refine(Sweep& sw, const YAML::Node& v, int key_line) const {
        Refine r;
        r.line = key_line; // the `refine` key (a block map's own line is its first key's)
        if (!v.IsMap() || v.size() == 0)
            fail(r.line,
                 "key 'refine': expected a map with the keys " + std::string(kRefineKeys) +
                     ", got " + describe(v),
                 "refine");
        std::map<std::string, YAML::Node> keys;
        std::map<std::string, int> lines;
        for (const auto& kv : v) {
            const int l = line_of(kv.first, r.line);
            const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
            if (std::find(std::begin(kRefineKeyList), std::end(kRefineKeyList), k) ==
                std::end(kRefineKeyList))
                fail(l,
                     "refine: unknown key '" + k + "'; accepted keys: " + kRefineKeys +
                         text::did_you_mean(k, kRefineKeyList),
                     "refine." + k);
            if (lines.contains(k))
                fail(l,
                     "refine: duplicate key '" + k + "' (first given on line " +
                         std::to_string(lines[k]) + ")",
                     "refine." + k);
            keys[k] = kv.second;
            lines[k] = line_of(kv.second, l);
        }
        for (const char* k : {"axis", "response", "width", "max_runs"})
            if (!keys.contains(k))
                fail(r.line,
                     std::string("refine: missing required key '") + k + "' (" + kRefineKeys + ")",
                     std::string("refine.") + k);
        r.axis_line = lines["axis"];
        r.response_line = lines["response"];
        r.width_line = lines["width"];
        r.max_runs_line = lines["max_runs"];
        // axis: the sweep's one `vary` axis, evenly spaced.
        const YAML::Node& an = keys["axis"];
        if (!an.IsScalar() || an.Scalar().empty())
            fail(r.axis_line, "refine key 'axis': expected a dotted scene key, got " + describe(an),
                 "refine.axis");
        r.axis = an.Scalar();
        const Axis* axis = nullptr;
        for (const AxisGroup& g : sw.groups)
            for (const Axis& a : g.axes)
                if (a.key == r.axis) axis = &a;
        if (!axis)
            fail(r.axis_line,
                 "refine key 'axis': '" + r.axis +
                     "' is not an axis of 'vary' (refinement bisects a vary axis given as "
                     "linspace or logspace)",
                 "refine.axis");
        if (axis->form == AxisForm::values)
            fail(r.axis_line,
                 "refine key 'axis': axis '" + r.axis + "' (line " + std::to_string(axis->line) +
                     ") is a list of values; refinement needs linspace: [first, last, count] or "
                     "logspace: [first, last, count], whose finer grids its points belong to",
                 "refine.axis");
        if (axis->values.size() < 2)
            fail(r.axis_line,
                 "refine key 'axis': axis '" + r.axis + "' has one point; expected at least two",
                 "refine.axis");
        if (sw.groups.size() != 1 || sw.groups.front().zipped || !sw.variants.empty() || sw.sample)
            fail(r.line,
                 "key 'refine': refinement takes a sweep whose only varied key is its axis '" +
                     r.axis +
                     "' (no other vary axis, zip group, variants or sample block); "
                     "put other values in 'set', or one sweep per value",
                 "refine");
        // response: a registered name.
        const YAML::Node& rn = keys["response"];
        if (!rn.IsScalar() || rn.Scalar().empty())
            fail(r.response_line,
                 "refine key 'response': expected a response name, got " + describe(rn),
                 "refine.response");
        r.response = rn.Scalar();
        if (!find_response(r.response)) {
            const std::vector<std::string> names = response_names();
            std::string list;
            for (const std::string& n : names)
                list += (list.empty() ? "" : ", ") + n;
            fail(r.response_line,
                 "refine key 'response': unknown response '" + r.response +
                     "'; known: " + (list.empty() ? "(none registered)" : list) +
                     text::did_you_mean(r.response, names),
                 "refine.response");
        }
        // width: > 0, in ln units for logspace.
        const YAML::Node& wn = keys["width"];
        const std::optional<double> w =
            text::is_plain_scalar(wn) ? text::parse_number(wn.Scalar()) : std::nullopt;
        if (!w || !(*w > 0) || !std::isfinite(*w))
            fail(r.width_line,
                 std::string("refine key 'width': expected a number > 0 (the widest bracket "
                             "left, ") +
                     (axis->form == AxisForm::logspace ? "in ln of '" + r.axis + "'"
                                                       : "in units of '" + r.axis + "'") +
                     "), got " + describe(wn),
                 "refine.width");
        r.width = *w;
        // max_runs: at least the initial grid.
        const YAML::Node& mn = keys["max_runs"];
        const std::optional<std::uint64_t> m =
            text::is_plain_scalar(mn) ? text::parse_count(mn.Scalar()) : std::nullopt;
        const std::size_t grid = axis->values.size() * static_cast<std::size_t>(sw.replicas);
        if (!m || *m < grid || *m > 100000000)
            fail(r.max_runs_line,
                 "refine key 'max_runs': expected an integer >= the initial grid's " +
                     std::to_string(grid) + " runs (" + std::to_string(axis->values.size()) +
                     " points x " + std::to_string(sw.replicas) + " replicas), got " + describe(mn),
                 "refine.max_runs");
        r.max_runs = static_cast<std::size_t>(*m);
        // replicas (optional): more than the sweep's, at most the sweep key's own limit.
        if (keys.contains("replicas")) {
            r.replicas_line = lines["replicas"];
            const YAML::Node& pn = keys["replicas"];
            const std::optional<std::uint64_t> n =
                text::is_plain_scalar(pn) ? text::parse_count(pn.Scalar()) : std::nullopt;
            if (!n || *n <= static_cast<std::uint64_t>(sw.replicas) || *n > 1000000)
                fail(r.replicas_line,
                     "refine key 'replicas': expected an integer > the sweep's " +
                         std::to_string(sw.replicas) +
                         " replicas and <= 1000000 (the replicas the bracket ends are topped up "
                         "to), got " +
                         describe(pn),
                     "refine.replicas");
            r.replicas = static_cast<int>(*n);
            if (r.max_runs < grid + static_cast<std::size_t>(r.replicas - sw.replicas))
                fail(r.replicas_line,
                     "refine key 'replicas': topping up one point to " +
                         std::to_string(r.replicas) + " replicas needs max_runs >= " +
                         std::to_string(grid + static_cast<std::size_t>(r.replicas - sw.replicas)) +
                         " (line " + std::to_string(r.max_runs_line) + ": " +
                         std::to_string(r.max_runs) + ")",
                     "refine.replicas");
        }
        sw.refine = std::move(r);
    }

    void read_variants(Sweep& sw, const YAML::Node& v, int key_line,
                       const std::map<std::string, int>& axis_lines) const {
        const int line = line_of(v, key_line);
        sw.variants_line = line;
        if (!v.IsSequence() || v.size() == 0)
            fail(line,
                 "key 'variants': expected a sequence of {name: <name>, set: {<scene key>: "
                 "<value>, ...}}, got " +
                     describe(v),
                 "variants");
        std::map<std::string, int> names;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const YAML::Node& n = v[i];
            const int vline = line_of(n, line);
            const std::string where = "variant " + std::to_string(i + 1);
            if (!n.IsMap())
                fail(vline,
                     where + ": expected a map {name: <name>, set: {...}}, got " + describe(n),
                     "variants");
            Variant var;
            var.line = vline;
            for (const auto& kv : n) {
                const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
                if (k != "name" && k != "set")
                    fail(line_of(kv.first, vline),
                         where + ": unknown key '" + k + "'; accepted keys: name, set", "variants");
            }
            const YAML::Node name = n["name"];
            if (!name.IsDefined() || !name.IsScalar() || name.Scalar().empty() ||
                name.Scalar().find_first_of(",\"\n") != std::string::npos)
                fail(vline,
                     where +
                         ": key 'name': expected a name (text without commas or quotes), "
                         "got " +
                         (name.IsDefined() ? describe(name) : std::string("nothing")),
                     "variants");
            var.name = name.Scalar();
            if (const auto it = names.find(var.name); it != names.end())
                fail(vline,
                     where + ": name '" + var.name + "' given twice (first on line " +
                         std::to_string(it->second) + ")",
                     "variants");
            names[var.name] = vline;
            const YAML::Node set = n["set"];
            if (set.IsDefined() && !set.IsNull()) {
                if (!set.IsMap())
                    fail(line_of(set, vline),
                         where + " '" + var.name +
                             "': key 'set': expected a map of dotted scene keys to values, got " +
                             describe(set),
                         "variants");
                for (const auto& kv : set) {
                    Axis a;
                    a.line = line_of(kv.first, vline);
                    if (!kv.first.IsScalar())
                        fail(a.line, "expected a dotted scene key, got " + describe(kv.first));
                    a.key = kv.first.Scalar();
                    check_key(a.key, a.line, "variant '" + var.name + "' set");
                    if (const auto it = axis_lines.find(a.key); it != axis_lines.end())
                        fail(a.line,
                             "variant '" + var.name + "' sets '" + a.key +
                                 "', which an axis or the sweep's 'set' also gives (line " +
                                 std::to_string(it->second) + ")",
                             a.key);
                    if (!kv.second.IsScalar())
                        fail(line_of(kv.second, a.line),
                             "variant '" + var.name + "' set '" + a.key +
                                 "': expected a scalar value, got " + describe(kv.second),
                             a.key);
                    a.values.push_back({kv.second.Scalar(), kv.second.Tag() == "!"});
                    var.set.push_back(std::move(a));
                }
            }
            sw.variants.push_back(std::move(var));
        }
    }

    double dist_number(const YAML::Node& n, const std::string& what, const std::string& key,
                       int line) const {
        return endpoint(n, key, what, line_of(n, line));
    }

    /// The distribution of a factor: the one entry of `spec` (besides `set`, where coupled).
    design::Distribution read_distribution(const std::string& key, const YAML::Node& spec, int line,
                                           bool coupled = false) const {
        const std::string where = "sample factor '" + key + "'";
        // Copies: the iterator's pairs are temporaries.
        std::vector<std::pair<YAML::Node, YAML::Node>> forms;
        if (spec.IsMap())
            for (const auto& kv : spec)
                if (!(coupled && kv.first.IsScalar() && kv.first.Scalar() == "set"))
                    forms.emplace_back(kv.first, kv.second);
        if (!spec.IsMap() || forms.size() != 1 || !forms.front().first.IsScalar())
            fail(line_of(spec, line),
                 where + ": expected " + std::string(kDistForms) + (coupled ? " (and 'set')" : "") +
                     ", got " + describe(spec),
                 key);
        const YAML::Node form_node = forms.front().first;
        const std::string form = form_node.Scalar();
        const YAML::Node a = forms.front().second;
        const int aline = line_of(a, line);
        auto pair = [&](const char* what) {
            if (!a.IsSequence() || a.size() != 2)
                fail(aline, where + " " + form + ": expected [" + what + "], got " + describe(a),
                     key);
        };
        if (form == "uniform" || form == "loguniform") {
            pair("lo, hi");
            const double lo = dist_number(a[0], where + " " + form + " lo", key, aline);
            const double hi = dist_number(a[1], where + " " + form + " hi", key, aline);
            if (!(lo < hi))
                fail(aline,
                     where + " " + form + ": expected lo < hi, got [" + format_display(lo) + ", " +
                         format_display(hi) + "]",
                     key);
            if (form == "loguniform" && !(lo > 0))
                fail(aline, where + " loguniform: expected lo > 0, got " + format_display(lo), key);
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
                    fail(aline,
                         where + " integer " + (k ? "hi" : "lo") +
                             ": expected an integer of magnitude up to 2^53, got " + describe(a[k]),
                         key);
                const long m = static_cast<long>(v->magnitude);
                b[k] = v->negative ? -m : m;
            }
            if (!(*b[0] < *b[1]))
                fail(aline,
                     where + " integer: expected lo < hi, got [" + std::to_string(*b[0]) + ", " +
                         std::to_string(*b[1]) + "]",
                     key);
            return design::Integer{*b[0], *b[1]};
        }
        if (form == "normal") {
            if (!a.IsMap())
                fail(aline,
                     where + " normal: expected {mean: m, sd: s} with optional min and max, got " +
                         describe(a),
                     key);
            design::Normal d;
            bool mean = false, sd = false;
            for (const auto& kv : a) {
                const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
                const double v = dist_number(kv.second, where + " normal " + k, key, aline);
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
                    fail(line_of(kv.first, aline),
                         where + " normal: unknown key '" + k + "'; accepted: mean, sd, min, max",
                         key);
                }
            }
            if (!mean || !sd) fail(aline, where + " normal: expected both mean and sd", key);
            if (!(d.sd > 0))
                fail(aline, where + " normal: expected sd > 0, got " + format_display(d.sd), key);
            if (d.min && d.max && !(*d.min < *d.max))
                fail(aline,
                     where + " normal: expected min < max, got " + format_display(*d.min) +
                         " and " + format_display(*d.max),
                     key);
            return d;
        }
        if (form == "choice") {
            if (!a.IsSequence() || a.size() < 2)
                fail(aline,
                     where + " choice: expected a sequence of at least two values, got " +
                         describe(a),
                     key);
            design::Choice c;
            for (std::size_t i = 0; i < a.size(); ++i) {
                if (!a[i].IsScalar())
                    fail(line_of(a[i], aline),
                         where + " choice value " + std::to_string(i + 1) +
                             ": expected a scalar, got " + describe(a[i]),
                         key);
                if (std::find(c.values.begin(), c.values.end(), a[i].Scalar()) != c.values.end())
                    fail(aline, where + " choice: value '" + a[i].Scalar() + "' listed twice", key);
                c.values.push_back(a[i].Scalar());
            }
            return c;
        }
        fail(line_of(form_node, line),
             where + ": unknown distribution '" + form + "'; expected " + kDistForms, key);
    }

    void read_sample(Sweep& sw, const YAML::Node& v, int key_line,
                     const std::map<std::string, int>& axis_lines) const {
        const int line = line_of(v, key_line);
        if (!v.IsMap() || v.size() == 0)
            fail(line,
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
                fail(kl,
                     "sample: unknown key '" + k + "'; accepted keys: " + kSampleKeys +
                         text::did_you_mean(k, kSampleKeyList),
                     "sample." + k);
            keys[k] = kv.second;
            lines[k] = kl;
        }
        for (const char* k : {"method", "count", "factors"})
            if (!keys.contains(k))
                fail(line, std::string("sample: missing required key '") + k + "'",
                     std::string("sample.") + k);
        design::Design& d = smp.design;
        {
            const YAML::Node& n = keys["method"];
            const auto m = n.IsScalar() ? design::method_of(n.Scalar()) : std::nullopt;
            if (!m)
                fail(lines["method"],
                     "sample key 'method': expected random, lhs, sobol, halton, niederreiter, "
                     "morris or saltelli, got " +
                         describe(n),
                     "sample.method");
            d.method = *m;
        }
        auto count_of = [&](const char* k, std::uint64_t max) {
            const YAML::Node& n = keys[k];
            const auto c = text::is_plain_scalar(n) ? text::parse_count(n.Scalar()) : std::nullopt;
            if (!c || *c > max)
                fail(lines[k],
                     std::string("sample key '") + k + "': expected an integer in [0, " +
                         std::to_string(max) + "], got " + describe(n),
                     std::string("sample.") + k);
            return static_cast<int>(*c);
        };
        d.count = count_of("count", 1000000);
        if (keys.contains("levels")) {
            if (d.method != design::Method::morris)
                fail(lines["levels"], "sample key 'levels': only morris takes levels",
                     "sample.levels");
            d.levels = count_of("levels", 1000);
        }
        if (keys.contains("second_order")) {
            const YAML::Node& n = keys["second_order"];
            if (d.method != design::Method::saltelli)
                fail(lines["second_order"], "sample key 'second_order': only saltelli takes it",
                     "sample.second_order");
            if (!text::is_plain_scalar(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
                fail(lines["second_order"],
                     "sample key 'second_order': expected true or false, got " + describe(n),
                     "sample.second_order");
            d.second_order = n.Scalar() == "true";
        }
        if (keys.contains("shift_seed")) {
            const YAML::Node& n = keys["shift_seed"];
            const auto c = text::is_plain_scalar(n) ? text::parse_count(n.Scalar()) : std::nullopt;
            if (!c)
                fail(lines["shift_seed"],
                     "sample key 'shift_seed': expected a non-negative integer, got " + describe(n),
                     "sample.shift_seed");
            d.shift_seed = *c;
        }
        const YAML::Node& f = keys["factors"];
        if (!f.IsMap() || f.size() == 0)
            fail(lines["factors"],
                 "sample key 'factors': expected a map of dotted scene keys to distributions (" +
                     std::string(kDistForms) + "), got " + describe(f),
                 "sample.factors");
        std::map<std::string, int> seen; // factor names and the scene keys the factors set
        // A scene key that a factor (or one of its couplings) sets: not also given elsewhere.
        auto claim = [&](const std::string& key, int kl, const std::string& what) {
            check_key(key, kl, what);
            if (const auto it = axis_lines.find(key); it != axis_lines.end())
                fail(kl,
                     what + " '" + key + "' is also an axis or a 'set' value (line " +
                         std::to_string(it->second) + ")",
                     key);
            for (const Variant& var : sw.variants)
                for (const Axis& a : var.set)
                    if (a.key == key)
                        fail(kl,
                             what + " '" + key + "' is also set by variant '" + var.name +
                                 "' (line " + std::to_string(a.line) + ")",
                             key);
            if (const auto it = seen.find(key); it != seen.end())
                fail(kl,
                     what + " '" + key + "' given twice (first on line " +
                         std::to_string(it->second) + ")",
                     key);
            seen[key] = kl;
        };
        for (const auto& kv : f) {
            const int fl = line_of(kv.first, lines["factors"]);
            if (!kv.first.IsScalar())
                fail(fl, "expected a dotted scene key, got " + describe(kv.first));
            const std::string key = kv.first.Scalar();
            const bool coupled = kv.second.IsMap() && kv.second["set"].IsDefined();
            design::Factor factor;
            factor.key = key;
            if (!coupled) {
                claim(key, fl, "sample factor");
                factor.dist = read_distribution(key, kv.second, fl);
            } else {
                factor = read_coupled(key, kv.second, fl, seen, claim);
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
            fail(el, "sample: " + e->key + ": " + e->message, "sample." + e->key);
        }
        sw.sample = std::move(smp);
    }

    /// A coupled factor (docs/studies.md, "Coupled factors"): a name that is not a scene key, a
    /// numeric distribution and `set: {scene.key: {times: c, power: p}, ...}`.
    template <class Claim>
    design::Factor read_coupled(const std::string& name, const YAML::Node& spec, int line,
                                std::map<std::string, int>& seen, Claim& claim) const {
        const std::string where = "sample factor '" + name + "'";
        static const std::regex name_re("[A-Za-z][A-Za-z0-9_]*");
        if (!std::regex_match(name, name_re))
            fail(line,
                 where + ": a coupled factor (one with 'set') is named by a word of letters, "
                         "digits and '_' (it sets the scene keys under 'set')",
                 name);
        const std::vector<std::string>& all = scene_keys();
        if (std::find(all.begin(), all.end(), name) != all.end() || name == "variant")
            fail(line, where + ": a coupled factor's name must not be a scene key", name);
        if (const auto it = seen.find(name); it != seen.end())
            fail(line, where + " given twice (first on line " + std::to_string(it->second) + ")",
                 name);
        seen[name] = line;
        design::Factor out;
        out.key = name;
        out.dist = read_distribution(name, spec, line, true);
        if (std::holds_alternative<design::Choice>(out.dist))
            fail(line,
                 where + ": a coupled factor needs a numeric distribution (uniform, loguniform, "
                         "normal, integer), not choice",
                 name);
        const YAML::Node set = spec["set"];
        const int sl = line_of(set, line);
        if (!set.IsMap() || set.size() == 0)
            fail(sl,
                 where +
                     " set: expected a map of dotted scene keys to {times: c, power: p} "
                     "(the key's value is c x^p), got " +
                     describe(set),
                 name);
        for (const auto& kv : set) {
            const int kl = line_of(kv.first, sl);
            if (!kv.first.IsScalar())
                fail(kl, where + " set: expected a dotted scene key, got " + describe(kv.first),
                     name);
            design::Coupling c;
            c.key = kv.first.Scalar();
            claim(c.key, kl, where + " sets");
            const YAML::Node m = kv.second;
            const int ml = line_of(m, kl);
            if (!m.IsMap())
                fail(ml,
                     where + " set '" + c.key + "': expected {times: c, power: p}, got " +
                         describe(m),
                     c.key);
            for (const auto& e : m) {
                const std::string k = e.first.IsScalar() ? e.first.Scalar() : "";
                if (k != "times" && k != "power")
                    fail(line_of(e.first, ml),
                         where + " set '" + c.key + "': unknown key '" + k +
                             "'; accepted: times, power",
                         c.key);
                const double v = endpoint(e.second, c.key, where + " set '" + c.key + "' " + k,
                                          line_of(e.second, ml));
                (k == "times" ? c.times : c.power) = v;
            }
            out.set.push_back(std::move(c));
        }
        return out;
    }

    /// `key`: the sweep key or the dotted scene key the error is about ("" for none).
    [[noreturn]] void fail(int line, const std::string& what, const std::string& key = "") const {
        throw text::SourceError(file_, line, key, what);
    }

    void check_key(const std::string& key, int line, const std::string& noun = "axis") const {
        if (key == "seed")
            fail(line,
                 noun + " 'seed': the seed is not set or varied directly; use 'replicas' (each "
                        "run's seed derives from the master seed, its scene and its replica)",
                 key);
        if (engine::is_scene_key(key)) return;
        const auto& keys = scene_keys();
        const bool is_map = std::any_of(
            keys.begin(), keys.end(), [&](const std::string& k) { return text::is_below(k, key); });
        if (is_map)
            fail(line,
                 noun + " '" + key + "': expected a scene key naming one value, got the map '" +
                     key + "' (vary one of its keys, e.g. '" +
                     *std::find_if(keys.begin(), keys.end(),
                                   [&](const std::string& k) { return text::is_below(k, key); }) +
                     "')",
                 key);
        fail(line,
             noun + " '" + key + "': not a scene key" + text::did_you_mean(key, scene_keys()) +
                 "; scene keys are listed in docs/scene-file.md (`study scene-keys`)",
             key);
    }

    double endpoint(const YAML::Node& n, const std::string& key, const std::string& what,
                    int line) const {
        const std::optional<double> v =
            text::is_plain_scalar(n) ? text::parse_number(n.Scalar()) : std::nullopt;
        if (!v) fail(line, what + ": expected a number, got " + describe(n), key);
        return *v;
    }

    Axis read_axis(const YAML::Node& key, const YAML::Node& spec,
                   std::map<std::string, int>& seen) const {
        Axis a;
        a.line = line_of(key, 0);
        if (!key.IsScalar()) fail(a.line, "expected a dotted scene key, got " + describe(key));
        a.key = key.Scalar();
        check_key(a.key, a.line);
        if (const auto it = seen.find(a.key); it != seen.end())
            fail(a.line,
                 "axis '" + a.key + "' given twice (first on line " + std::to_string(it->second) +
                     ")",
                 a.key);
        seen[a.key] = a.line;
        const std::string where = "axis '" + a.key + "'";

        YAML::Node list;
        std::string form = "values";
        if (spec.IsSequence()) {
            list = spec;
        } else if (spec.IsMap() && spec.size() == 1 && spec.begin()->first.IsScalar()) {
            form = spec.begin()->first.Scalar();
            list = spec.begin()->second;
            if (form != "values" && form != "linspace" && form != "logspace")
                fail(line_of(spec.begin()->first, a.line),
                     where + ": unknown form '" + form + "'; expected " + kAxisForms, a.key);
        } else {
            fail(line_of(spec, a.line),
                 where + ": expected " + std::string(kAxisForms) +
                     " (or a plain sequence of values), got " + describe(spec),
                 a.key);
        }
        const int line = line_of(list, a.line);
        if (form == "values") {
            if (!list.IsSequence() || list.size() == 0)
                fail(line,
                     where + ": expected a non-empty sequence of values, got " + describe(list),
                     a.key);
            for (std::size_t i = 0; i < list.size(); ++i) {
                const YAML::Node& v = list[i];
                if (!v.IsScalar())
                    fail(line_of(v, line),
                         where + " value " + std::to_string(i + 1) + ": expected a scalar, got " +
                             describe(v),
                         a.key);
                a.values.push_back({v.Scalar(), v.Tag() == "!"});
            }
            return a;
        }
        const std::string what = where + " " + form;
        if (!list.IsSequence() || list.size() != 3)
            fail(line, what + ": expected [first, last, count], got " + describe(list), a.key);
        const double first = endpoint(list[0], a.key, what + " first", line);
        const double last = endpoint(list[1], a.key, what + " last", line);
        const std::optional<std::uint64_t> n =
            text::is_plain_scalar(list[2]) ? text::parse_count(list[2].Scalar()) : std::nullopt;
        if (!n || *n < 1 || *n > 1000000)
            fail(line,
                 what + " count: expected an integer in [1, 1000000], got " + describe(list[2]),
                 a.key);
        if (*n == 1 && first != last)
            fail(line,
                 what + ": a count of 1 needs first == last, got " + format_display(first) +
                     " and " + format_display(last),
                 a.key);
        if (form == "logspace" && !(first > 0 && last > 0))
            fail(line,
                 what + ": expected endpoints > 0, got " + format_display(first) + " and " +
                     format_display(last),
                 a.key);
        const std::size_t count = *n;
        a.form = form == "linspace" ? AxisForm::linspace : AxisForm::logspace;
        a.first = first;
        a.last = last;
        for (std::size_t i = 0; i < count; ++i)
            a.values.push_back({format_display(grid_value(a.form, first, last, count, i)), false});
        return a;
    }

    std::string file_;
};

} // namespace

double grid_value(AxisForm form, double first, double last, std::size_t count, std::size_t i) {
    if (i == 0) return first;
    if (i + 1 == count) return last; // the endpoints come out exactly as written
    const double t = static_cast<double>(i) / static_cast<double>(count - 1);
    const double v =
        form == AxisForm::linspace
            ? first + (last - first) * t
            : std::pow(10.0, std::log10(first) + (std::log10(last) - std::log10(first)) * t);
    return round12(v);
}

const std::vector<std::string>& scene_keys() {
    static const std::vector<std::string> keys = engine::scene_key_list();
    return keys;
}

bool is_sweep_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    try {
        const YAML::Node root = YAML::Load(s.str());
        return root.IsMap() && root["scene"].IsDefined();
    } catch (const YAML::Exception&) {
        // Unparsable: a sweep if a line starts with "scene:", so its syntax error is reported
        // as the sweep's.
        std::istringstream lines(s.str());
        for (std::string line; std::getline(lines, line);)
            if (line.starts_with("scene:")) return true;
        return false;
    }
}

Sweep parse_sweep(const std::string& content, const std::string& path) {
    Sweep sw = SweepReader(path).read(content);
    // The base scene on its own: its errors name its own file and line. The seed is the sweep's.
    YAML::Node root = text::load_yaml(sw.scene_text, sw.scene_file);
    if (root.IsMap()) root["seed"] = "0";
    engine::scene_from_node(root, sw.scene_file);
    // Each sample factor's bounds (numbers) or values (choice) must be values its key accepts.
    if (sw.sample) {
        const design::Design& d = sw.sample->design;
        for (std::size_t i = 0; i < d.factors.size(); ++i) {
            const design::Factor& f = d.factors[i];
            std::vector<std::string> probes;
            if (const auto* c = std::get_if<design::Choice>(&f.dist))
                probes = c->values;
            else if (const auto* n = std::get_if<design::Normal>(&f.dist))
                // An unbounded tail is probed at 4 sd (beyond it: about 3e-5 of the points).
                probes = {text::format_display(n->min ? *n->min : n->mean - 4 * n->sd),
                          text::format_display(n->max ? *n->max : n->mean + 4 * n->sd)};
            else
                probes = {design::map_unit(f.dist, 0.0).text, design::map_unit(f.dist, 1.0).text};
            for (const std::string& v : probes) {
                YAML::Node r = text::load_yaml(sw.scene_text, sw.scene_file);
                r["seed"] = "0";
                // The scene keys the factor sets at this value, with their values.
                std::vector<std::pair<std::string, std::string>> sets;
                if (f.set.empty()) {
                    sets.emplace_back(f.key, v);
                } else {
                    const double x = text::parse_number(v).value_or(0.0);
                    for (const design::Coupling& c : f.set) {
                        const auto cv = design::coupled_value(c, x);
                        if (!cv)
                            throw text::SourceError(
                                sw.file, sw.sample->factor_lines[i], f.key,
                                "sample factor '" + f.key + "' value " + v + ": '" + c.key +
                                    "' = " + text::format_display(c.times) + " * " + v + "^" +
                                    text::format_display(c.power) + " is not a finite number");
                        sets.emplace_back(c.key, cv->text);
                    }
                }
                for (const auto& [k, kv] : sets)
                    text::set_at_path(r, k, kv, false);
                try {
                    engine::scene_from_node(r, sw.scene_file);
                } catch (const text::SourceError& e) {
                    for (const auto& [k, kv] : sets)
                        if (e.key() == k)
                            throw text::SourceError(
                                sw.file, sw.sample->factor_lines[i], f.key,
                                "sample factor '" + f.key + "' value '" + v + "'" +
                                    (k == f.key ? "" : " (" + k + " = " + kv + ")") + ": " +
                                    e.what());
                    // another key's condition: left to expand()
                }
            }
        }
    }
    return sw;
}

Sweep load_sweep(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw InputError(path + ": cannot read sweep file: it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read sweep file: " + std::strerror(errno));
    std::ostringstream s;
    s << in.rdbuf();
    return parse_sweep(s.str(), path);
}

} // namespace gs::study
