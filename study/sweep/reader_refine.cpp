// Sweep files, the `refine` block (reader.hpp): the axis to bisect, the response that classes its
// points, the target width and the run budget, the optional top-up replicas (docs/studies.md,
// "Refining a boundary").
#include "study/sweep/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/yaml.hpp"
#include "study/sweep/refine.hpp"

namespace gs::study::reader {

namespace {

using text::describe;
using text::line_of;

constexpr const char* kRefineKeys = "axis, response, width, max_runs, replicas";
const std::string kRefineKeyList[] = {"axis", "response", "width", "max_runs", "replicas"};

} // namespace

void read_refine(Sweep& sw, const Source& src, const YAML::Node& v, int key_line) {
    Refine r;
    r.line = key_line; // the `refine` key (a block map's own line is its first key's)
    if (!v.IsMap() || v.size() == 0)
        src.fail(r.line,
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
            src.fail(l,
                     "refine: unknown key '" + k + "'; accepted keys: " + kRefineKeys +
                         text::did_you_mean(k, kRefineKeyList),
                     "refine." + k);
        if (lines.contains(k))
            src.fail(l,
                     "refine: duplicate key '" + k + "' (first given on line " +
                         std::to_string(lines[k]) + ")",
                     "refine." + k);
        keys[k] = kv.second;
        lines[k] = line_of(kv.second, l);
    }
    for (const char* k : {"axis", "response", "width", "max_runs"})
        if (!keys.contains(k))
            src.fail(r.line,
                     std::string("refine: missing required key '") + k + "' (" + kRefineKeys + ")",
                     std::string("refine.") + k);
    r.axis_line = lines["axis"];
    r.response_line = lines["response"];
    r.width_line = lines["width"];
    r.max_runs_line = lines["max_runs"];
    // axis: the sweep's one `vary` axis, evenly spaced.
    const YAML::Node& an = keys["axis"];
    if (!an.IsScalar() || an.Scalar().empty())
        src.fail(r.axis_line, "refine key 'axis': expected a dotted scene key, got " + describe(an),
                 "refine.axis");
    r.axis = an.Scalar();
    const Axis* axis = nullptr;
    for (const AxisGroup& g : sw.groups)
        for (const Axis& a : g.axes)
            if (a.key == r.axis) axis = &a;
    if (!axis)
        src.fail(r.axis_line,
                 "refine key 'axis': '" + r.axis +
                     "' is not an axis of 'vary' (refinement bisects a vary axis given as "
                     "linspace or logspace)",
                 "refine.axis");
    if (axis->form == AxisForm::values)
        src.fail(r.axis_line,
                 "refine key 'axis': axis '" + r.axis + "' (line " + std::to_string(axis->line) +
                     ") is a list of values; refinement needs linspace: [first, last, count] or "
                     "logspace: [first, last, count], whose finer grids its points belong to",
                 "refine.axis");
    if (axis->values.size() < 2)
        src.fail(r.axis_line,
                 "refine key 'axis': axis '" + r.axis + "' has one point; expected at least two",
                 "refine.axis");
    if (sw.groups.size() != 1 || sw.groups.front().zipped || !sw.variants.empty() || sw.sample)
        src.fail(r.line,
                 "key 'refine': refinement takes a sweep whose only varied key is its axis '" +
                     r.axis +
                     "' (no other vary axis, zip group, variants or sample block); "
                     "put other values in 'set', or one sweep per value",
                 "refine");
    // response: a registered name.
    const YAML::Node& rn = keys["response"];
    if (!rn.IsScalar() || rn.Scalar().empty())
        src.fail(r.response_line,
                 "refine key 'response': expected a response name, got " + describe(rn),
                 "refine.response");
    r.response = rn.Scalar();
    if (!find_response(r.response)) {
        const std::vector<std::string> names = response_names();
        std::string list;
        for (const std::string& n : names)
            list += (list.empty() ? "" : ", ") + n;
        src.fail(r.response_line,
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
        src.fail(r.width_line,
                 std::string("refine key 'width': expected a number > 0 (the widest bracket "
                             "left, ") +
                     (axis->form == AxisForm::logspace ? "in ln of '" + r.axis + "'"
                                                       : "in units of '" + r.axis + "'") +
                     "), got " + describe(wn),
                 "refine.width");
    // ... and no narrower than the refinement can resolve: a bracket is bisected down to 2^-40
    // of a grid interval (kMaxRefineDepth), and its midpoint must differ from both ends in the
    // 12 significant digits the axis's values keep (grid_value): four steps of the 12th digit
    // of the largest value (linspace), 4e-11 in ln (logspace; a step is at most 1e-11 of the
    // value). A narrower width would report
    // brackets as converged that are wider than it.
    {
        const double count = static_cast<double>(axis->values.size());
        const bool log = axis->form == AxisForm::logspace;
        const double span =
            log ? std::abs(std::log(axis->last / axis->first)) : std::abs(axis->last - axis->first);
        const double depth_floor = span / (count - 1) * std::ldexp(1.0, -kMaxRefineDepth);
        const double big = std::max(std::abs(axis->first), std::abs(axis->last));
        const double digit_floor =
            log ? 4e-11 : 4 * std::pow(10.0, std::floor(std::log10(big)) - 11);
        const double floor = std::max(depth_floor, digit_floor);
        if (*w < floor)
            src.fail(
                r.width_line,
                "refine key 'width': expected a number >= " + text::format_display(floor) +
                    (log ? " (in ln of '" + r.axis + "')" : " (in units of '" + r.axis + "')") +
                    ", the narrowest bracket this axis resolves (" +
                    (depth_floor >= digit_floor
                         ? "a grid interval of " + text::format_display(span / (count - 1)) +
                               " halved at most " + std::to_string(kMaxRefineDepth) + " times"
                         : std::string("four steps of the 12th significant digit its values "
                                       "keep")) +
                    "), got " + describe(wn),
                "refine.width");
    }
    r.width = *w;
    // max_runs: at least the initial grid, at most the limit on a sweep's runs.
    const YAML::Node& mn = keys["max_runs"];
    const std::optional<std::uint64_t> m =
        text::is_plain_scalar(mn) ? text::parse_count(mn.Scalar()) : std::nullopt;
    const std::size_t grid = axis->values.size() * static_cast<std::size_t>(sw.replicas);
    if (!m || *m < grid || *m > kMaxRuns)
        src.fail(r.max_runs_line,
                 "refine key 'max_runs': expected an integer >= the initial grid's " +
                     std::to_string(grid) + " runs (" + std::to_string(axis->values.size()) +
                     " points x " + std::to_string(sw.replicas) +
                     " replicas) and <= " + std::to_string(kMaxRuns) +
                     " (the limit on a sweep's runs), got " + describe(mn),
                 "refine.max_runs");
    r.max_runs = static_cast<std::size_t>(*m);
    // replicas (optional): more than the sweep's, at most the sweep key's own limit.
    if (keys.contains("replicas")) {
        r.replicas_line = lines["replicas"];
        const YAML::Node& pn = keys["replicas"];
        const std::optional<std::uint64_t> n =
            text::is_plain_scalar(pn) ? text::parse_count(pn.Scalar()) : std::nullopt;
        if (!n || *n <= static_cast<std::uint64_t>(sw.replicas) || *n > 1000000)
            src.fail(r.replicas_line,
                     "refine key 'replicas': expected an integer > the sweep's " +
                         std::to_string(sw.replicas) +
                         " replicas and <= 1000000 (the replicas the bracket ends are topped up "
                         "to), got " +
                         describe(pn),
                     "refine.replicas");
        r.replicas = static_cast<int>(*n);
        if (r.max_runs < grid + static_cast<std::size_t>(r.replicas - sw.replicas))
            src.fail(r.replicas_line,
                     "refine key 'replicas': topping up one point to " +
                         std::to_string(r.replicas) + " replicas needs max_runs >= " +
                         std::to_string(grid + static_cast<std::size_t>(r.replicas - sw.replicas)) +
                         " (line " + std::to_string(r.max_runs_line) + ": " +
                         std::to_string(r.max_runs) + ")",
                     "refine.replicas");
    }
    sw.refine = std::move(r);
}

} // namespace gs::study::reader
