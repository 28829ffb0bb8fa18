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
#include <sstream>
#include <system_error>

#include "engine/core/errors.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace {

using text::describe;
using text::format_display;
using text::line_of;

constexpr const char* kTopKeys = "name, scene, seed, replicas, output, set, vary, zip, analysis";
const std::string kTopKeyList[] = {"name", "scene", "seed", "replicas", "output",
                                   "set",  "vary",  "zip",  "analysis"};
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
        return sw;
    }

  private:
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
        for (std::size_t i = 0; i < count; ++i) {
            double v;
            if (i == 0) {
                v = first;
            } else if (i + 1 == count) {
                v = last; // the endpoints come out exactly as written
            } else {
                const double t = static_cast<double>(i) / static_cast<double>(count - 1);
                v = form == "linspace"
                        ? first + (last - first) * t
                        : std::pow(10.0,
                                   std::log10(first) + (std::log10(last) - std::log10(first)) * t);
                v = round12(v);
            }
            a.values.push_back({format_display(v), false});
        }
        return a;
    }

    std::string file_;
};

} // namespace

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
