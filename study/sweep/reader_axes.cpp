// Sweep files, the grid blocks (reader.hpp): `set` (fixed values), `vary` and `zip` (the axes:
// values, linspace, logspace) and `variants` (named sets of overrides, the outermost axis); and
// grid_value, the points of an evenly spaced axis.
#include "study/sweep/reader.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <string>

#include "engine/text/number.hpp"
#include "engine/text/yaml.hpp"

namespace gs::study {

namespace {

using reader::KeyLines;
using reader::Source;
using text::describe;
using text::format_display;
using text::line_of;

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

Axis read_axis(const Source& src, const YAML::Node& key, const YAML::Node& spec, KeyLines& seen) {
    Axis a;
    a.line = line_of(key, 0);
    if (!key.IsScalar()) src.fail(a.line, "expected a dotted scene key, got " + describe(key));
    a.key = key.Scalar();
    src.check_key(a.key, a.line);
    if (const auto it = seen.find(a.key); it != seen.end())
        src.fail(a.line,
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
            src.fail(line_of(spec.begin()->first, a.line),
                     where + ": unknown form '" + form + "'; expected " + kAxisForms, a.key);
    } else {
        src.fail(line_of(spec, a.line),
                 where + ": expected " + std::string(kAxisForms) +
                     " (or a plain sequence of values), got " + describe(spec),
                 a.key);
    }
    const int line = line_of(list, a.line);
    if (form == "values") {
        if (!list.IsSequence() || list.size() == 0)
            src.fail(line,
                     where + ": expected a non-empty sequence of values, got " + describe(list),
                     a.key);
        for (std::size_t i = 0; i < list.size(); ++i) {
            const YAML::Node& v = list[i];
            if (!v.IsScalar())
                src.fail(line_of(v, line),
                         where + " value " + std::to_string(i + 1) + ": expected a scalar, got " +
                             describe(v),
                         a.key);
            a.values.push_back({v.Scalar(), v.Tag() == "!"});
        }
        return a;
    }
    const std::string what = where + " " + form;
    if (!list.IsSequence() || list.size() != 3)
        src.fail(line, what + ": expected [first, last, count], got " + describe(list), a.key);
    const double first = src.number(list[0], a.key, what + " first", line);
    const double last = src.number(list[1], a.key, what + " last", line);
    const std::optional<std::uint64_t> n =
        text::is_plain_scalar(list[2]) ? text::parse_count(list[2].Scalar()) : std::nullopt;
    if (!n || *n < 1 || *n > 1000000)
        src.fail(line,
                 what + " count: expected an integer in [1, 1000000], got " + describe(list[2]),
                 a.key);
    if (*n == 1 && first != last)
        src.fail(line,
                 what + ": a count of 1 needs first == last, got " + format_display(first) +
                     " and " + format_display(last),
                 a.key);
    if (form == "logspace" && !(first > 0 && last > 0))
        src.fail(line,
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

namespace reader {

void read_set(Sweep& sw, const Source& src, const YAML::Node& v, int key_line, KeyLines& given) {
    const int line = line_of(v, key_line);
    if (!v.IsMap() || v.size() == 0)
        src.fail(line,
                 "key 'set': expected a map of dotted scene keys to values, got " + describe(v),
                 "set");
    for (const auto& kv : v) {
        Axis a;
        a.line = line_of(kv.first, line);
        if (!kv.first.IsScalar())
            src.fail(a.line, "expected a dotted scene key, got " + describe(kv.first));
        a.key = kv.first.Scalar();
        src.check_key(a.key, a.line, "set");
        if (const auto it = given.find(a.key); it != given.end())
            src.fail(a.line,
                     "set '" + a.key + "' given twice (first on line " +
                         std::to_string(it->second) + ")",
                     a.key);
        given[a.key] = a.line;
        if (!kv.second.IsScalar())
            src.fail(line_of(kv.second, a.line),
                     "set '" + a.key + "': expected a scalar value, got " + describe(kv.second),
                     a.key);
        a.values.push_back({kv.second.Scalar(), kv.second.Tag() == "!"});
        sw.set.push_back(std::move(a));
    }
}

void read_vary(Sweep& sw, const Source& src, const YAML::Node& v, int key_line, KeyLines& given) {
    const int line = line_of(v, key_line);
    if (!v.IsMap() || v.size() == 0)
        src.fail(line,
                 "key 'vary': expected a map of dotted scene keys to axes (" +
                     std::string(kAxisForms) + "), got " + describe(v),
                 "vary");
    for (const auto& kv : v) {
        AxisGroup g;
        g.axes.push_back(read_axis(src, kv.first, kv.second, given));
        g.line = g.axes.back().line;
        sw.groups.push_back(std::move(g));
    }
}

void read_zip(Sweep& sw, const Source& src, const YAML::Node& z, int key_line, KeyLines& given) {
    const int line = line_of(z, key_line);
    if (!z.IsSequence() || z.size() == 0)
        src.fail(line,
                 "key 'zip': expected a sequence of groups, each a map of dotted scene "
                 "keys to axes of equal length, got " +
                     describe(z),
                 "zip");
    for (std::size_t gi = 0; gi < z.size(); ++gi) {
        const YAML::Node& gn = z[gi];
        const int gline = line_of(gn, line);
        const std::string gname = "zip group " + std::to_string(gi + 1);
        if (!gn.IsMap() || gn.size() == 0)
            src.fail(gline,
                     gname + ": expected a map of dotted scene keys to axes, got " + describe(gn));
        AxisGroup g;
        g.zipped = true;
        g.line = gline;
        for (const auto& kv : gn)
            g.axes.push_back(read_axis(src, kv.first, kv.second, given));
        for (const Axis& a : g.axes) {
            if (a.values.size() != g.axes.front().values.size())
                src.fail(gline, gname + ": expected axes of equal length, got '" +
                                    g.axes.front().key + "' with " +
                                    std::to_string(g.axes.front().values.size()) + " values and '" +
                                    a.key + "' with " + std::to_string(a.values.size()));
        }
        sw.groups.push_back(std::move(g));
    }
}

void read_variants(Sweep& sw, const Source& src, const YAML::Node& v, int key_line,
                   const KeyLines& given) {
    const int line = line_of(v, key_line);
    sw.variants_line = line;
    if (!v.IsSequence() || v.size() == 0)
        src.fail(line,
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
            src.fail(vline,
                     where + ": expected a map {name: <name>, set: {...}}, got " + describe(n),
                     "variants");
        Variant var;
        var.line = vline;
        for (const auto& kv : n) {
            const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
            if (k != "name" && k != "set")
                src.fail(line_of(kv.first, vline),
                         where + ": unknown key '" + k + "'; accepted keys: name, set", "variants");
        }
        const YAML::Node name = n["name"];
        if (!name.IsDefined() || !name.IsScalar() || name.Scalar().empty() ||
            name.Scalar().find_first_of(",\"\n") != std::string::npos)
            src.fail(vline,
                     where +
                         ": key 'name': expected a name (text without commas or quotes), "
                         "got " +
                         (name.IsDefined() ? describe(name) : std::string("nothing")),
                     "variants");
        var.name = name.Scalar();
        if (const auto it = names.find(var.name); it != names.end())
            src.fail(vline,
                     where + ": name '" + var.name + "' given twice (first on line " +
                         std::to_string(it->second) + ")",
                     "variants");
        names[var.name] = vline;
        const YAML::Node set = n["set"];
        if (set.IsDefined() && !set.IsNull()) {
            if (!set.IsMap())
                src.fail(line_of(set, vline),
                         where + " '" + var.name +
                             "': key 'set': expected a map of dotted scene keys to values, got " +
                             describe(set),
                         "variants");
            for (const auto& kv : set) {
                Axis a;
                a.line = line_of(kv.first, vline);
                if (!kv.first.IsScalar())
                    src.fail(a.line, "expected a dotted scene key, got " + describe(kv.first));
                a.key = kv.first.Scalar();
                src.check_key(a.key, a.line, "variant '" + var.name + "' set");
                if (const auto it = given.find(a.key); it != given.end())
                    src.fail(a.line,
                             "variant '" + var.name + "' sets '" + a.key +
                                 "', which an axis or the sweep's 'set' also gives (line " +
                                 std::to_string(it->second) + ")",
                             a.key);
                if (!kv.second.IsScalar())
                    src.fail(line_of(kv.second, a.line),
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

} // namespace reader
} // namespace gs::study
