// Sweep files -> Sweep (sweep.hpp): the top-level keys and the base scene read and checked here,
// each block by its own part (reader.hpp: reader_axes.cpp, reader_sample.cpp, reader_refine.cpp),
// with messages in the scene parser's form "<file>:<line>: key '<key>': expected ..., got ..."
// (text::SourceError). The expansion into runs is expand.cpp.
#include "study/sweep/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace reader {

using text::describe;

void Source::fail(int line, const std::string& what, const std::string& key) const {
    throw text::SourceError(file_, line, key, what);
}

void Source::check_key(const std::string& key, int line, const std::string& noun) const {
    if (key == "seed")
        fail(line,
             noun + " 'seed': the seed is not set or varied directly; use 'replicas' (each "
                    "run's seed derives from the master seed, its scene and its replica)",
             key);
    if (engine::is_scene_key(key)) return;
    const auto& keys = scene_keys();
    const bool is_map = std::any_of(keys.begin(), keys.end(),
                                    [&](const std::string& k) { return text::is_below(k, key); });
    if (is_map)
        fail(line,
             noun + " '" + key + "': expected a scene key naming one value, got the map '" + key +
                 "' (vary one of its keys, e.g. '" +
                 *std::find_if(keys.begin(), keys.end(),
                               [&](const std::string& k) { return text::is_below(k, key); }) +
                 "')",
             key);
    fail(line,
         noun + " '" + key + "': not a scene key" + text::did_you_mean(key, scene_keys()) +
             "; scene keys are listed in docs/scene-file.md (`study scene-keys`)",
         key);
}

double Source::number(const YAML::Node& n, const std::string& key, const std::string& what,
                      int line) const {
    const std::optional<double> v =
        text::is_plain_scalar(n) ? text::parse_number(n.Scalar()) : std::nullopt;
    if (!v) fail(line, what + ": expected a number, got " + describe(n), key);
    return *v;
}

} // namespace reader

namespace {

using reader::Source;

/// A YAML map with a top-level `scene` key (is_sweep_file). Unparsable text: with `guess`, a
/// sweep if a line starts with "scene:" (so that its syntax error is reported as the sweep's).
bool is_sweep_text(const std::string& text, bool guess) {
    try {
        const YAML::Node root = YAML::Load(text);
        return root.IsMap() && root["scene"].IsDefined();
    } catch (const YAML::Exception&) {
        if (!guess) return false;
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);)
            if (line.starts_with("scene:")) return true;
        return false;
    }
}
using text::describe;
using text::line_of;

constexpr const char* kTopKeys =
    "name, scene, seed, replicas, output, set, vary, zip, variants, sample, refine, calibrate, "
    "analysis";
const std::string kTopKeyList[] = {"name",   "scene",     "seed",    "replicas", "output",
                                   "set",    "vary",      "zip",     "variants", "sample",
                                   "refine", "calibrate", "analysis"};

/// The design's rows (variants x grid points x sample points x replicas) within kMaxRuns, the
/// product taken without overflow; else an error at the key of the largest factor.
void check_size(const Sweep& sw, const Source& src, std::map<std::string, int>& key_line) {
    struct Factor {
        std::string what, key;
        int line;
        std::size_t n;
    };
    std::vector<Factor> fs;
    if (!sw.variants.empty())
        fs.push_back({"variants", "variants", sw.variants_line, sw.variants.size()});
    for (const AxisGroup& g : sw.groups)
        fs.push_back({g.zipped ? "zip group" : "axis '" + g.axes.front().key + "'",
                      g.zipped ? "zip" : g.axes.front().key, g.line, g.size()});
    if (sw.sample)
        fs.push_back({"sample points", "sample.count", sw.sample->line, sw.sample_points()});
    fs.push_back({"replicas", "replicas", key_line.contains("replicas") ? key_line["replicas"] : 1,
                  static_cast<std::size_t>(sw.replicas)});
    long double rows = 1;
    for (const Factor& f : fs)
        rows *= static_cast<long double>(f.n);
    if (rows <= static_cast<long double>(reader::kMaxRuns)) return;
    const Factor* big = &fs.front(); // the largest; of equals the later (replicas last)
    for (const Factor& f : fs)
        if (f.n >= big->n) big = &f;
    std::string product;
    for (const Factor& f : fs)
        product += (product.empty() ? "" : " x ") + std::to_string(f.n) + " " + f.what;
    char total[32];
    std::snprintf(total, sizeof total, "%.4Lg", rows);
    src.fail(big->line,
             "the sweep has " + std::string(total) + " design rows (" + product +
                 "), more than the limit of " + std::to_string(reader::kMaxRuns) +
                 " rows of one sweep; lower '" + big->key + "' or split the sweep",
             big->key);
}

Sweep read_top(const Source& src, const std::string& content) {
    Sweep sw;
    sw.file = src.file();
    sw.text = content;
    const YAML::Node root = text::load_yaml(content, src.file());
    if (!root.IsMap() || root.size() == 0)
        src.fail(root.IsDefined() && !root.IsNull() ? line_of(root, 1) : 1,
                 "expected a map of sweep keys (" + std::string(kTopKeys) + "), got " +
                     describe(root));

    std::map<std::string, YAML::Node> top;
    std::map<std::string, int> key_line;
    for (const auto& kv : root) {
        const int line = line_of(kv.first, 1);
        if (!kv.first.IsScalar()) src.fail(line, "expected a key name, got " + describe(kv.first));
        const std::string k = kv.first.Scalar();
        if (std::find(std::begin(kTopKeyList), std::end(kTopKeyList), k) == std::end(kTopKeyList))
            src.fail(line,
                     "unknown key '" + k + "'; accepted keys at the top level: " + kTopKeys +
                         text::did_you_mean(k, kTopKeyList),
                     k);
        if (key_line.contains(k))
            src.fail(line,
                     "duplicate key '" + k + "' (first given on line " +
                         std::to_string(key_line[k]) + ")",
                     k);
        key_line[k] = line;
        top[k] = kv.second;
    }
    auto require = [&](const char* k, const char* what) {
        if (!top.contains(k))
            src.fail(1, std::string("missing required key '") + k + "' (" + what + ")", k);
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
            src.fail(line,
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
            src.fail(line, "key 'seed': expected a non-negative integer, got " + describe(n),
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
            src.fail(line,
                     "key 'replicas': expected an integer in [1, 1000000], got " + describe(n),
                     "replicas");
        sw.replicas = static_cast<int>(*v);
    }
    // output
    if (top.contains("output")) {
        const YAML::Node& n = top["output"];
        if (!n.IsScalar() || n.Scalar().empty())
            src.fail(line_of(n, key_line["output"]),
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
            src.fail(line, "key 'scene': expected the path of a scene file, got " + describe(n),
                     "scene");
        const fs::path p = fs::path(n.Scalar()).is_absolute()
                               ? fs::path(n.Scalar())
                               : fs::path(src.file()).parent_path() / n.Scalar();
        sw.scene_file = p.lexically_normal().string();
        std::error_code ec;
        if (fs::is_directory(p, ec))
            src.fail(line,
                     "key 'scene': cannot read scene file '" + sw.scene_file +
                         "': it is a directory",
                     "scene");
        std::ifstream in(p, std::ios::binary);
        if (!in)
            src.fail(line,
                     "key 'scene': cannot read scene file '" + sw.scene_file +
                         "': " + std::strerror(errno),
                     "scene");
        std::ostringstream s;
        s << in.rdbuf();
        sw.scene_text = s.str();
        // A sweep given as the base scene: the scene reader would only see an unknown key.
        if (is_sweep_text(sw.scene_text, false))
            src.fail(line,
                     "key 'scene': '" + sw.scene_file +
                         "' is a sweep file (it has a top-level 'scene' key of its own), not a "
                         "scene; name the scene file a sweep varies (e.g. ../scenes/small.yaml)",
                     "scene");
    }
    reader::KeyLines given; // the scene keys of `set` and the axes, with their lines
    if (top.contains("set")) reader::read_set(sw, src, top["set"], key_line["set"], given);
    if (top.contains("vary")) reader::read_vary(sw, src, top["vary"], key_line["vary"], given);
    if (top.contains("zip")) reader::read_zip(sw, src, top["zip"], key_line["zip"], given);
    if (top.contains("variants"))
        reader::read_variants(sw, src, top["variants"], key_line["variants"], given);
    if (top.contains("sample"))
        reader::read_sample(sw, src, top["sample"], key_line["sample"], given);
    check_size(sw, src, key_line);
    if (top.contains("refine")) reader::read_refine(sw, src, top["refine"], key_line["refine"]);
    if (top.contains("calibrate"))
        reader::read_calibrate(sw, src, top["calibrate"], key_line["calibrate"], given);
    return sw;
}

} // namespace

const std::vector<std::string>& scene_keys() {
    static const std::vector<std::string> keys = engine::scene_key_list();
    return keys;
}

bool is_sweep_file(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    return is_sweep_text(s.str(), true);
}

Sweep parse_sweep(const std::string& content, const std::string& path) {
    Sweep sw = read_top(reader::Source(path), content);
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
