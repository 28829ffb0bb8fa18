// Sweep file parsing, validation and expansion into runs (sweep.hpp). Messages follow the scene
// parser's form "<file>:<line>: key '<key>': expected ..., got ...".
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
#include "engine/core/version.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "study/sweep/hash.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace {

constexpr const char* kTopKeys = "name, scene, seed, replicas, output, set, vary, zip, analysis";
const std::string kTopKeyList[] = {"name", "scene", "seed", "replicas", "output",
                                   "set",  "vary",  "zip",  "analysis"};
constexpr const char* kAxisForms =
    "values: [v, ...], linspace: [first, last, count] or logspace: [first, last, count]";

int line_of(const YAML::Node& n, int fallback = 0) {
    const YAML::Mark m = n.Mark();
    return m.is_null() ? fallback : m.line + 1;
}

std::string describe(const YAML::Node& n) {
    switch (n.Type()) {
    case YAML::NodeType::Null:
        return "null";
    case YAML::NodeType::Scalar:
        return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
        return n.size() == 0 ? "an empty sequence" : "a sequence of " + std::to_string(n.size());
    case YAML::NodeType::Map:
        return n.size() == 0 ? "an empty map" : "a map";
    case YAML::NodeType::Undefined:
        break;
    }
    return "nothing";
}

/// A decimal number (no inf/nan, no hex), as the scene parser accepts.
std::optional<double> to_number(std::string s) {
    if (!s.empty() && s.front() == '+') s.erase(0, 1);
    if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '-' ||
                       s.front() == '.'))
        return std::nullopt;
    double v = 0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc{} || res.ptr != s.data() + s.size() || !std::isfinite(v))
        return std::nullopt;
    return v == 0 ? 0.0 : v;
}

/// A non-negative integer: digits, or a number with an integral value up to 2^53.
std::optional<std::uint64_t> to_count(const std::string& s) {
    if (!s.empty() &&
        std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        std::uint64_t m = 0;
        const auto res = std::from_chars(s.data(), s.data() + s.size(), m);
        if (res.ec != std::errc{}) return std::nullopt;
        return m;
    }
    const std::optional<double> v = to_number(s);
    if (!v || *v < 0 || *v != std::floor(*v) || *v > 9007199254740992.0) return std::nullopt;
    return static_cast<std::uint64_t>(*v);
}

/// Shortest text that reads back as v, in fixed notation for exponents -4 ... 15 (0.0004, 100,
/// 60.1846146447) and scientific otherwise (1e-05, 1e+20).
std::string shortest(double v) {
    char buf[64];
    const auto sci = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    const std::string s(buf, sci.ptr);
    const std::size_t e = s.find('e');
    const int exponent = std::stoi(s.substr(e + 1));
    if (v == 0) return "0";
    if (exponent < -4 || exponent > 15) return s;
    const auto digits = std::count_if(s.begin(), s.begin() + static_cast<long>(e),
                                      [](char c) { return c >= '0' && c <= '9'; });
    const int decimals = std::max(0, static_cast<int>(digits) - 1 - exponent);
    const auto fix = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    return std::string(buf, fix.ptr);
}

/// v rounded to 12 significant digits (so the last bits of pow() never reach a run's identity).
double round12(double v) {
    char buf[40];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 11);
    double out = v;
    std::from_chars(buf, res.ptr, out);
    return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
            diag = up;
        }
    }
    return row[b.size()];
}

/// " (did you mean 'x'?)" for the closest scene key, if one is close; of several keys with the
/// same leaf name the shortest path (material.gamma_n before container.material.gamma_n).
std::string suggestion(const std::string& key) {
    std::string best;
    std::size_t best_d = 4;
    for (const std::string& k : scene_keys()) {
        const std::size_t tail = k.rfind('.');
        const bool same_leaf = tail != std::string::npos && k.substr(tail + 1) == key;
        const std::size_t d = same_leaf ? 0 : edit_distance(key, k);
        if (d < best_d || (d == 0 && best_d == 0 && k.size() < best.size())) {
            best_d = d;
            best = k;
        }
    }
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

class SweepReader {
  public:
    explicit SweepReader(std::string file)
        : file_(std::move(file)) {}

    Sweep read(const std::string& text) {
        Sweep sw;
        sw.file = file_;
        sw.text = text;
        YAML::Node root;
        try {
            root = YAML::Load(text);
        } catch (const YAML::ParserException& e) {
            const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
            fail(line,
                 "YAML syntax error: " + e.msg +
                     (e.mark.is_null() ? ""
                                       : " (column " + std::to_string(e.mark.column + 1) + ")"));
        }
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
                fail(line, "unknown key '" + k + "'; accepted keys at the top level: " + kTopKeys);
            if (key_line.contains(k))
                fail(line, "duplicate key '" + k + "' (first given on line " +
                               std::to_string(key_line[k]) + ")");
            key_line[k] = line;
            top[k] = kv.second;
        }
        auto require = [&](const char* k, const char* what) {
            if (!top.contains(k))
                fail(1, std::string("missing required key '") + k + "' (" + what + ")");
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
                         describe(n));
            sw.name = n.Scalar();
        }
        // seed
        {
            const YAML::Node& n = top["seed"];
            const int line = line_of(n, key_line["seed"]);
            const std::optional<std::uint64_t> v =
                n.IsScalar() && n.Tag() != "!" ? to_count(n.Scalar()) : std::nullopt;
            if (!v) fail(line, "key 'seed': expected a non-negative integer, got " + describe(n));
            sw.seed = *v;
        }
        // replicas
        if (top.contains("replicas")) {
            const YAML::Node& n = top["replicas"];
            const int line = line_of(n, key_line["replicas"]);
            const std::optional<std::uint64_t> v =
                n.IsScalar() && n.Tag() != "!" ? to_count(n.Scalar()) : std::nullopt;
            if (!v || *v < 1 || *v > 1000000)
                fail(line,
                     "key 'replicas': expected an integer in [1, 1000000], got " + describe(n));
            sw.replicas = static_cast<int>(*v);
        }
        // output
        if (top.contains("output")) {
            const YAML::Node& n = top["output"];
            if (!n.IsScalar() || n.Scalar().empty())
                fail(line_of(n, key_line["output"]),
                     "key 'output': expected a folder path (relative to the working directory), "
                     "got " +
                         describe(n));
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
                fail(line, "key 'scene': expected the path of a scene file, got " + describe(n));
            const fs::path p = fs::path(n.Scalar()).is_absolute()
                                   ? fs::path(n.Scalar())
                                   : fs::path(file_).parent_path() / n.Scalar();
            sw.scene_file = p.lexically_normal().string();
            std::error_code ec;
            if (fs::is_directory(p, ec))
                fail(line, "key 'scene': cannot read scene file '" + sw.scene_file +
                               "': it is a directory");
            std::ifstream in(p, std::ios::binary);
            if (!in)
                fail(line, "key 'scene': cannot read scene file '" + sw.scene_file +
                               "': " + std::strerror(errno));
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
                fail(line, "key 'set': expected a map of dotted scene keys to values, got " +
                               describe(v));
            for (const auto& kv : v) {
                Axis a;
                a.line = line_of(kv.first, line);
                if (!kv.first.IsScalar())
                    fail(a.line, "expected a dotted scene key, got " + describe(kv.first));
                a.key = kv.first.Scalar();
                check_key(a.key, a.line, "set");
                if (const auto it = axis_lines.find(a.key); it != axis_lines.end())
                    fail(a.line, "set '" + a.key + "' given twice (first on line " +
                                     std::to_string(it->second) + ")");
                axis_lines[a.key] = a.line;
                if (!kv.second.IsScalar())
                    fail(line_of(kv.second, a.line), "set '" + a.key +
                                                         "': expected a scalar value, got " +
                                                         describe(kv.second));
                a.values.push_back({kv.second.Scalar(), kv.second.Tag() == "!"});
                sw.set.push_back(std::move(a));
            }
        }
        // axes
        if (top.contains("vary")) {
            const YAML::Node& v = top["vary"];
            const int line = line_of(v, key_line["vary"]);
            if (!v.IsMap() || v.size() == 0)
                fail(line, "key 'vary': expected a map of dotted scene keys to axes (" +
                               std::string(kAxisForms) + "), got " + describe(v));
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
                fail(line, "key 'zip': expected a sequence of groups, each a map of dotted scene "
                           "keys to axes of equal length, got " +
                               describe(z));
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
    [[noreturn]] void fail(int line, const std::string& what) const {
        std::string where = file_;
        if (line > 0) where += ":" + std::to_string(line);
        throw InputError(where + ": " + what);
    }

    void check_key(const std::string& key, int line, const std::string& noun = "axis") const {
        if (key == "seed")
            fail(line, noun + " 'seed': the seed is not set or varied directly; use 'replicas' "
                              "(each run's seed derives from the master seed, its scene and its "
                              "replica)");
        if (engine::is_scene_key(key)) return;
        const auto& keys = scene_keys();
        const bool is_map = std::any_of(keys.begin(), keys.end(), [&](const std::string& k) {
            return k.starts_with(key + ".");
        });
        if (is_map)
            fail(line,
                 noun + " '" + key + "': expected a scene key naming one value, got the map '" +
                     key + "' (vary one of its keys, e.g. '" +
                     *std::find_if(keys.begin(), keys.end(),
                                   [&](const std::string& k) { return k.starts_with(key + "."); }) +
                     "')");
        fail(line, noun + " '" + key + "': not a scene key" + suggestion(key) +
                       "; scene keys are listed in README, 'Scene file'");
    }

    double endpoint(const YAML::Node& n, const std::string& what, int line) const {
        const std::optional<double> v =
            n.IsScalar() && n.Tag() != "!" ? to_number(n.Scalar()) : std::nullopt;
        if (!v) fail(line, what + ": expected a number, got " + describe(n));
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
            fail(a.line, "axis '" + a.key + "' given twice (first on line " +
                             std::to_string(it->second) + ")");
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
                     where + ": unknown form '" + form + "'; expected " + kAxisForms);
        } else {
            fail(line_of(spec, a.line), where + ": expected " + std::string(kAxisForms) +
                                            " (or a plain sequence of values), got " +
                                            describe(spec));
        }
        const int line = line_of(list, a.line);
        if (form == "values") {
            if (!list.IsSequence() || list.size() == 0)
                fail(line,
                     where + ": expected a non-empty sequence of values, got " + describe(list));
            for (std::size_t i = 0; i < list.size(); ++i) {
                const YAML::Node& v = list[i];
                if (!v.IsScalar())
                    fail(line_of(v, line), where + " value " + std::to_string(i + 1) +
                                               ": expected a scalar, got " + describe(v));
                a.values.push_back({v.Scalar(), v.Tag() == "!"});
            }
            return a;
        }
        const std::string what = where + " " + form;
        if (!list.IsSequence() || list.size() != 3)
            fail(line, what + ": expected [first, last, count], got " + describe(list));
        const double first = endpoint(list[0], what + " first", line);
        const double last = endpoint(list[1], what + " last", line);
        const std::optional<std::uint64_t> n =
            list[2].IsScalar() && list[2].Tag() != "!" ? to_count(list[2].Scalar()) : std::nullopt;
        if (!n || *n < 1 || *n > 1000000)
            fail(line,
                 what + " count: expected an integer in [1, 1000000], got " + describe(list[2]));
        if (*n == 1 && first != last)
            fail(line, what + ": a count of 1 needs first == last, got " + shortest(first) +
                           " and " + shortest(last));
        if (form == "logspace" && !(first > 0 && last > 0))
            fail(line, what + ": expected endpoints > 0, got " + shortest(first) + " and " +
                           shortest(last));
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
            a.values.push_back({shortest(v), false});
        }
        return a;
    }

    std::string file_;
};

/// Set a dotted key in a scene tree, creating missing maps.
void set_key(YAML::Node& root, const std::string& key, const AxisValue& value) {
    YAML::Node cur = root;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
        if (dot == std::string::npos) {
            YAML::Node v(value.text);
            if (value.quoted) v.SetTag("!");
            cur[part] = v;
            return;
        }
        if (!cur[part].IsMap()) cur[part] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[part];
        cur.reset(next);
        start = dot + 1;
    }
}

} // namespace

std::vector<std::string> Sweep::keys() const {
    std::vector<std::string> out;
    for (const AxisGroup& g : groups)
        for (const Axis& a : g.axes)
            out.push_back(a.key);
    return out;
}

std::size_t Sweep::points() const {
    std::size_t n = 1;
    for (const AxisGroup& g : groups)
        n *= g.size();
    return n;
}

std::string RunSpec::display(const std::string& canonical_value) {
    const std::optional<double> v = to_number(canonical_value);
    return v ? shortest(*v) : canonical_value;
}

std::string RunSpec::label() const {
    std::string out;
    for (const auto& [k, v] : params)
        out += k + "=" + display(v) + " ";
    return out + "replica=" + std::to_string(replica);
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

Sweep parse_sweep(const std::string& text, const std::string& path) {
    Sweep sw = SweepReader(path).read(text);
    // The base scene on its own: its errors name its own file and line. The seed is the sweep's.
    try {
        YAML::Node root = YAML::Load(sw.scene_text);
        if (root.IsMap()) root["seed"] = "0";
        engine::scene_from_node(root, sw.scene_file);
    } catch (const YAML::ParserException&) {
        engine::parse_scene(sw.scene_text, sw.scene_file); // reports the syntax error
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

std::uint64_t derive_seed(std::uint64_t master, int replica, const std::string& canonical_seed0) {
    return stable_hash("grainshake seed v1\nmaster: " + std::to_string(master) +
                       "\nreplica: " + std::to_string(replica) + "\n" + canonical_seed0) >>
           1;
}

std::string run_id(const std::string& canonical_scene, int model_version) {
    return hex16(stable_hash("grainshake run v1\nmodel_version: " + std::to_string(model_version) +
                             "\n" + canonical_scene));
}

std::vector<RunSpec> expand(const Sweep& sw) {
    std::vector<RunSpec> runs;
    const std::vector<std::string> keys = sw.keys();
    const std::size_t points = sw.points();
    runs.reserve(points * static_cast<std::size_t>(sw.replicas));
    std::map<std::string, std::size_t> ids;
    std::vector<std::vector<const AxisValue*>> raw;   // per point: the values as written
    std::vector<std::size_t> at(sw.groups.size(), 0); // odometer, last group fastest
    for (std::size_t p = 0; p < points; ++p) {
        std::size_t rest = p;
        for (std::size_t g = sw.groups.size(); g-- > 0;) {
            at[g] = rest % sw.groups[g].size();
            rest /= sw.groups[g].size();
        }
        // The scene of this point: the base text loaded afresh (so errors keep their lines), with
        // each axis's value set.
        YAML::Node root = YAML::Load(sw.scene_text);
        root["seed"] = "0";
        std::vector<std::pair<const Axis*, const AxisValue*>> fixed, set;
        for (const Axis& a : sw.set) {
            set_key(root, a.key, a.values.front());
            fixed.emplace_back(&a, &a.values.front());
        }
        for (std::size_t g = 0; g < sw.groups.size(); ++g)
            for (const Axis& a : sw.groups[g].axes) {
                set_key(root, a.key, a.values[at[g]]);
                set.emplace_back(&a, &a.values[at[g]]);
            }
        raw.emplace_back();
        for (const auto& [axis, value] : set)
            raw.back().push_back(value);
        engine::Scene scene;
        try {
            scene = engine::scene_from_node(root, sw.scene_file);
        } catch (const InputError& e) {
            const std::string msg = e.what();
            for (const auto& [axis, value] : fixed)
                if (msg.find("key '" + axis->key + "'") != std::string::npos)
                    throw InputError(sw.file + ":" + std::to_string(axis->line) + ": set '" +
                                     axis->key + "' value '" + value->text + "': " + msg);
            for (const auto& [axis, value] : set)
                if (msg.find("key '" + axis->key + "'") != std::string::npos)
                    throw InputError(sw.file + ":" + std::to_string(axis->line) + ": axis '" +
                                     axis->key + "' value '" + value->text + "': " + msg);
            if (set.empty() && fixed.empty()) throw;
            if (set.empty())
                throw InputError(sw.file + ":" + std::to_string(fixed.front().first->line) +
                                 ": the values in 'set': " + msg);
            std::string point;
            for (const auto& [axis, value] : set)
                point += (point.empty() ? "" : ", ") + axis->key + "=" + value->text;
            throw InputError(sw.file + ":" + std::to_string(set.front().first->line) +
                             ": the run " + point + ": " + msg);
        }
        scene.seed = 0;
        const std::string canonical0 = engine::to_canonical_yaml(scene);
        std::vector<std::pair<std::string, std::string>> params;
        for (const std::string& k : keys)
            params.emplace_back(k, engine::canonical_value_of(scene, k));
        for (int r = 0; r < sw.replicas; ++r) {
            RunSpec run;
            run.index = runs.size();
            run.replica = r;
            run.params = params;
            run.seed = derive_seed(sw.seed, r, canonical0);
            run.scene = scene;
            run.scene.seed = run.seed;
            run.canonical = engine::to_canonical_yaml(run.scene);
            run.id = run_id(run.canonical, engine::build::model_version);
            if (const auto [it, fresh] = ids.emplace(run.id, run.index); !fresh) {
                // Same resolved scene twice: name the axis whose written values differ.
                if (set.empty())
                    throw InputError(sw.file + ": two runs have the same id " + run.id);
                const std::size_t q = it->second / static_cast<std::size_t>(sw.replicas);
                std::size_t k = 0;
                while (k + 1 < set.size() && raw[q][k]->text == raw[p][k]->text)
                    ++k;
                throw InputError(sw.file + ":" + std::to_string(set[k].first->line) + ": axis '" +
                                 set[k].first->key + "': the values '" + raw[q][k]->text +
                                 "' and '" + raw[p][k]->text +
                                 "' give the same run (equal resolved scenes, id " + run.id +
                                 "); remove one of them");
            }
            runs.push_back(std::move(run));
        }
    }
    return runs;
}

} // namespace gs::study
