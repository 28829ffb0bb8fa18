// The responses of the sensitivity-global kind (see responses.hpp): the named observables of the
// one run analysis (analysis/run/), and attributes and datasets of the run file by path.
#include "analysis/gsa/responses.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <optional>

#include "analysis/output/files.hpp"
#include "analysis/run/observables.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"

namespace gs::analysis::gsa {

using engine::io::RunFileReader;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string number_cell(double v) {
    return format_roundtrip(v, "");
}

/// Splits a trailing "[i]" off s.
bool split_index(std::string& s, long& index, const std::string& name) {
    if (s.empty() || s.back() != ']') return false;
    const auto open = s.rfind('[');
    if (open == std::string::npos) throw InputError("response '" + name + "': unbalanced ']'");
    const std::string num = s.substr(open + 1, s.size() - open - 2);
    char* end = nullptr;
    index = std::strtol(num.c_str(), &end, 10);
    if (num.empty() || end != num.c_str() + num.size())
        throw InputError("response '" + name + "': expected an integer index in [...], got '" +
                         num + "'");
    s.erase(open);
    return true;
}

/// The value of element `index` (negative: from the end) of v, or NaN.
double element(const std::vector<double>& v, bool indexed, long index) {
    if (!indexed) return v.size() == 1 ? v.front() : kNaN;
    const long n = static_cast<long>(v.size());
    const long i = index < 0 ? n + index : index;
    return i >= 0 && i < n ? v[static_cast<std::size_t>(i)] : kNaN;
}

} // namespace

ResponseSpec parse_response(const std::string& name) {
    ResponseSpec r;
    r.name = name;
    if (name.empty() || name.front() != '/') {
        if (const Observable* obs = find_observable(name)) {
            r.kind = obs->source == Observable::Source::ledger ? ResponseSpec::ledger
                                                               : ResponseSpec::indicator;
            return r;
        }
        throw InputError("response '" + name + "': expected one of " + observable_names() +
                         ", or a run-file path: /group@attribute, /path/dataset or "
                         "/path/dataset[i]");
    }
    std::string s = name;
    r.indexed = split_index(s, r.index, name);
    const auto at = s.find('@');
    if (at != std::string::npos) {
        r.kind = ResponseSpec::attr;
        r.object = s.substr(0, at);
        r.attribute = s.substr(at + 1);
        if (r.object.empty()) r.object.push_back('/'); // (= "/": GCC 12 -Wrestrict)
        if (r.attribute.empty() || r.attribute.find_first_of("@/") != std::string::npos)
            throw InputError("response '" + name +
                             "': expected /group@attribute with an attribute name after '@'");
    } else {
        r.kind = ResponseSpec::dataset;
        r.path = s;
        if (s.size() < 2 || s.back() == '/')
            throw InputError("response '" + name +
                             "': expected a dataset path such as "
                             "/observables/energy/residual[-1]");
    }
    return r;
}

const std::vector<std::string>& default_responses() {
    static const std::vector<std::string> d = {"S", "D", "uy_wall", "surface", "regime"};
    return d;
}

std::vector<std::string> run_responses(const RunRecord& rec, const std::vector<ResponseSpec>& rs,
                                       const AnalysisOptions& o) {
    std::vector<std::string> out(rs.size());
    // The named observables from the one analysis of the run (analysis/run/).
    auto any = [&](ResponseSpec::Kind k) {
        return std::any_of(rs.begin(), rs.end(),
                           [k](const ResponseSpec& r) { return r.kind == k; });
    };
    std::optional<RunAnalysis> a;
    if (any(ResponseSpec::indicator))
        a = analyse_run(rec, o);
    else if (any(ResponseSpec::ledger))
        a = analyse_run(rec, o, FieldChoice::none);
    const RunFileReader r(rec.path);
    for (std::size_t k = 0; k < rs.size(); ++k) {
        const ResponseSpec& s = rs[k];
        switch (s.kind) {
        case ResponseSpec::indicator:
        case ResponseSpec::ledger:
            out[k] = observable_cell(*find_observable(s.name), *a);
            break;
        case ResponseSpec::attr:
            if (!r.has_attr(s.object, s.attribute)) break;
            try {
                out[k] =
                    number_cell(element(r.attr_doubles(s.object, s.attribute), s.indexed, s.index));
            } catch (const std::exception&) {
                out[k] = s.indexed ? "" : r.attr_string(s.object, s.attribute);
            }
            break;
        case ResponseSpec::dataset: {
            if (!r.has(s.path) || r.is_group(s.path)) break;
            std::vector<double> v;
            try {
                v = r.read_doubles(s.path);
            } catch (const std::exception&) {
                if (!s.indexed) out[k] = r.read_string(s.path);
                break;
            }
            if (!s.indexed && v.size() != 1)
                throw InputError("response '" + s.name + "': " + rec.path + ":" + s.path + " has " +
                                 std::to_string(v.size()) + " values; name one element, e.g. " +
                                 s.path + "[-1]");
            out[k] = number_cell(element(v, s.indexed, s.index));
            break;
        }
        }
    }
    return out;
}

} // namespace gs::analysis::gsa
