// The `analysis:` block of a sweep file (see options.hpp), read with the scene parser's lexer and
// messages (engine/text/).
#include "analysis/cli/options.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string_view>

#include "analysis/gsa/global_study.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"

namespace gs::analysis {

namespace {

std::string where(const std::string& source, const YAML::Node& n) {
    return text::location(source, text::line_of(n));
}

[[noreturn]] void refuse(const YAML::Node& n, const std::string& key, const std::string& src,
                         const std::string& expected) {
    throw text::SourceError(src, text::line_of(n), key,
                            text::expected_got(key, expected, text::describe(n)));
}

double as_number(const YAML::Node& n, const std::string& key, const std::string& src) {
    const std::optional<double> v =
        text::is_plain_scalar(n) ? text::parse_number(n.Scalar()) : std::nullopt;
    if (!v) refuse(n, key, src, "a number");
    return *v;
}

long as_integer(const YAML::Node& n, const std::string& key, const std::string& src) {
    as_number(n, key, src);
    const std::optional<text::Integer> v = text::parse_integer(n.Scalar());
    constexpr std::uint64_t max = std::uint64_t{1} << 53;
    if (!v || v->magnitude > max) refuse(n, key, src, "an integer");
    const long m = static_cast<long>(v->magnitude);
    return v->negative ? -m : m;
}

bool as_bool(const YAML::Node& n, const std::string& key, const std::string& src) {
    if (text::is_plain_scalar(n) && (n.Scalar() == "true" || n.Scalar() == "false"))
        return n.Scalar() == "true";
    refuse(n, key, src, "true or false");
}

std::string as_string(const YAML::Node& n, const std::string& key, const std::string& src) {
    if (n.IsScalar()) return n.Scalar();
    refuse(n, key, src, "a string");
}

/// A sequence of scalars or one comma-separated scalar.
std::vector<std::string> as_list(const YAML::Node& n, const std::string& key,
                                 const std::string& src) {
    std::vector<std::string> out;
    if (n.IsSequence()) {
        for (const YAML::Node& e : n) {
            if (!e.IsScalar()) refuse(e, key, src, "a list of names");
            out.push_back(e.Scalar());
        }
    } else if (n.IsScalar()) {
        out = split_names(n.Scalar());
    } else {
        refuse(n, key, src, "a list of names");
    }
    if (out.empty()) refuse(n, key, src, "a non-empty list of names");
    return out;
}

/// A list of positive integers (a sequence, or one comma-separated scalar), e.g. [10, 20, 40].
std::vector<int> as_counts(const YAML::Node& n, const std::string& key, const std::string& src) {
    const std::optional<std::vector<int>> v = parse_counts(as_list(n, key, src));
    if (!v) refuse(n, key, src, "a list of whole numbers 1 .. 1e6");
    return *v;
}

using Setter = std::function<void(AnalysisOptions&, const YAML::Node&, const std::string& key,
                                  const std::string& src)>;

/// Dotted key (below `analysis.`) -> setter. The option name recorded in `source` is the key.
const std::map<std::string, Setter>& setters() {
    static const std::map<std::string, Setter> t = {{"cell",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.cell = as_number(n, k, s);
                                                     }},
                                                    {"columns.bulk_x",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.bulk_x = as_number(n, k, s);
                                                     }},
                                                    {"columns.surface_x",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.surface_x = as_number(n, k, s);
                                                     }},
                                                    {"columns.width",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.column_width = as_number(n, k, s);
                                                     }},
                                                    {"bottom",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.bottom = as_number(n, k, s);
                                                     }},
                                                    {"surface.band",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.surface_band = as_number(n, k, s);
                                                     }},
                                                    {"surface.fraction",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.surface_fraction = as_number(n, k, s);
                                                     }},
                                                    {"significance",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.significance = as_number(n, k, s);
                                                     }},
                                                    {"bootstrap.count",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.bootstrap =
                                                             static_cast<int>(as_integer(n, k, s));
                                                     }},
                                                    {"bootstrap.seed",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         const long v = as_integer(n, k, s);
                                                         if (v < 0)
                                                             refuse(n, k, s, "an integer >= 0");
                                                         o.bootstrap_seed =
                                                             static_cast<std::uint64_t>(v);
                                                     }},
                                                    {"kernel.type",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         try {
                                                             o.kernel.type = parse_kernel_type(
                                                                 as_string(n, k, s));
                                                         } catch (const InputError& e) {
                                                             throw text::SourceError(
                                                                 s, text::line_of(n), k,
                                                                 "key '" + k + "': " + e.what());
                                                         }
                                                     }},
                                                    {"kernel.width",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.kernel.width = as_number(n, k, s);
                                                     }},
                                                    {"kernel.cutoff",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.kernel.cutoff = as_number(n, k, s);
                                                     }},
                                                    {"pattern.threshold",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.psi_threshold = as_number(n, k, s);
                                                     }},
                                                    {"pattern.min_cells",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.psi_min_cells =
                                                             static_cast<int>(as_integer(n, k, s));
                                                     }},
                                                    {"pattern.significance",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.psi_significance = as_number(n, k, s);
                                                     }},
                                                    {"figures",
                                                     [](
                                                         auto& o, auto& n, auto& k,
                                                         auto& s) { o.figures = as_bool(n, k, s); }},
                                                    {"particles.colour",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.particles_colour = as_string(n, k, s);
                                                     }},
                                                    {"particles.run",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.particles_run = as_string(n, k, s);
                                                     }},
                                                    {"fig1.base",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.fig1_base = as_number(n, k, s);
                                                     }},
                                                    {"kind",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.kind = as_string(n, k, s);
                                                         if (!known_kind(o.kind))
                                                             refuse(n, k, s,
                                                                    "'damping', 'accuracy', "
                                                                    "'sensitivity', 'stability', "
                                                                    "'sensitivity-global', "
                                                                    "'phase-map' or "
                                                                    "'convergence'");
                                                     }},
                                                    {"axes",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.axes = as_list(n, k, s);
                                                         if (o.axes.size() != 2)
                                                             refuse(n, k, s,
                                                                    "a list of two scene keys");
                                                     }},
                                                    {"level",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.phase_level = as_number(n, k, s);
                                                         if (!(o.phase_level > 0.5 &&
                                                               o.phase_level < 1))
                                                             refuse(n, k, s,
                                                                    "a number in (0.5, 1)");
                                                     }},
                                                    {"responses",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.responses = as_list(n, k, s);
                                                         for (const std::string& r : o.responses)
                                                             try {
                                                                 gsa::parse_response(r);
                                                             } catch (const InputError& e) {
                                                                 throw text::SourceError(
                                                                     s, text::line_of(n), k,
                                                                     "key '" + k +
                                                                         "': " + e.what());
                                                             }
                                                     }},
                                                    {"gsa.method",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.gsa_method = as_string(n, k, s);
                                                         if (o.gsa_method != "morris" &&
                                                             o.gsa_method != "saltelli" &&
                                                             o.gsa_method != "rank")
                                                             refuse(n, k, s,
                                                                    "'morris', 'saltelli' or "
                                                                    "'rank'");
                                                     }},
                                                    {"gsa.confidence",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.gsa_confidence = as_number(n, k, s);
                                                     }},
                                                    {"gsa.levels",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.gsa_levels =
                                                             static_cast<int>(as_integer(n, k, s));
                                                     }},
                                                    {"classes.bins",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.class_bins =
                                                             static_cast<int>(as_integer(n, k, s));
                                                     }},
                                                    {"classes.rank_by",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.rank_by = as_string(n, k, s);
                                                     }},
                                                    {"sequence.axis",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.sequence_axis = as_string(n, k, s);
                                                     }},
                                                    {"sequence.response",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.sequence_response = as_string(n, k, s);
                                                     }},
                                                    {"sequence.values",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.sequence_values.clear();
                                                         for (const std::string& v :
                                                              as_list(n, k, s)) {
                                                             char* end = nullptr;
                                                             const double x =
                                                                 std::strtod(v.c_str(), &end);
                                                             if (v.empty() || *end != '\0' ||
                                                                 !std::isfinite(x))
                                                                 refuse(n, k, s,
                                                                        "a list of numbers");
                                                             o.sequence_values.push_back(x);
                                                         }
                                                     }},
                                                    {"sequence.classes",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.sequence_classes = as_list(n, k, s);
                                                     }},
                                                    {"collisions",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.collisions = as_string(n, k, s);
                                                     }},
                                                    {"fig1.min_phi",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.fig1_min_phi = as_number(n, k, s);
                                                     }},
                                                    {"units",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.units = as_string(n, k, s);
                                                         if (o.units != "interval" &&
                                                             o.units != "cm/s")
                                                             refuse(n, k, s,
                                                                    "'interval' or 'cm/s'");
                                                     }},
                                                    {"blocks",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.blocks =
                                                             static_cast<int>(as_integer(n, k, s));
                                                     }},
                                                    {"seeds",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.seeds =
                                                             static_cast<int>(as_integer(n, k, s));
                                                     }},
                                                    {"convergence.blocks",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.convergence_blocks = as_counts(n, k, s);
                                                     }},
                                                    {"convergence.seeds",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.convergence_seeds = as_counts(n, k, s);
                                                     }},
                                                    {"fig1.count",
                                                     [](auto& o, auto& n, auto& k, auto& s) {
                                                         o.fig1_count =
                                                             static_cast<int>(as_integer(n, k, s));
                                                     }}};
    return t;
}

/// The dotted keys of the block and the maps above them, "analysis."-prefixed: the did-you-mean
/// candidates for an unknown key.
const std::vector<std::string>& known_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> out;
        for (const auto& [k, f] : setters()) {
            for (std::string_view p = text::parent_key(k); !p.empty(); p = text::parent_key(p))
                out.push_back(text::join_key("analysis", p));
            out.push_back(text::join_key("analysis", k));
        }
        return out;
    }();
    return keys;
}

[[noreturn]] void unknown(const YAML::Node& key_node, const std::string& key,
                          const std::string& src) {
    const std::string dotted = text::join_key("analysis", key);
    throw text::SourceError(src, text::line_of(key_node), dotted,
                            "key '" + dotted + "': unknown key" +
                                text::did_you_mean(dotted, known_keys()));
}

void walk(AnalysisOptions& o, const YAML::Node& node, const std::string& prefix,
          const std::string& src) {
    for (const auto& kv : node) {
        if (!kv.first.IsScalar()) {
            // A complex key ("? {a: 1}: x"): yaml-cpp would throw a conversion error.
            const std::string dotted = text::join_key("analysis", prefix);
            throw text::SourceError(src, text::line_of(kv.first), dotted,
                                    "key '" + dotted + "': expected a key name, got " +
                                        text::describe(kv.first));
        }
        const std::string key = text::join_key(prefix, kv.first.Scalar());
        const YAML::Node& v = kv.second;
        if (v.IsMap()) {
            const bool known_prefix =
                std::any_of(setters().begin(), setters().end(),
                            [&](const auto& entry) { return text::is_below(entry.first, key); });
            if (!known_prefix) unknown(kv.first, key, src);
            walk(o, v, key, src);
            continue;
        }
        const auto it = setters().find(key);
        if (it == setters().end()) unknown(kv.first, key, src);
        it->second(o, v, "analysis." + key, src);
        o.source[key] = where(src, v);
    }
}

} // namespace

void apply_analysis_block(AnalysisOptions& o, const std::string& content, const std::string& src) {
    const YAML::Node root = text::load_yaml(content, src);
    if (!root.IsMap() || !root["analysis"]) return;
    const YAML::Node a = root["analysis"];
    if (a.IsNull()) return;
    if (!a.IsMap()) refuse(a, "analysis", src, "a map");
    walk(o, a, "", src);
}

} // namespace gs::analysis
