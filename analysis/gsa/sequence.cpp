// Target sequences of a sampled design (see sequence.hpp).
#include "analysis/gsa/sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "analysis/output/files.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/csv.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis::gsa {

namespace {

int ordinal(const std::string& c) {
    if (c == "bulk rolls only") return 0;
    if (c == "coexisting") return 1;
    if (c == "surface rolls only") return 2;
    return -1;
}

std::size_t find_column(const Table& t, const std::string& name, const std::string& what) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    if (it == t.header.end())
        throw InputError("sequence: the " + what + " has no column '" + name + "'");
    return static_cast<std::size_t>(it - t.header.begin());
}

std::string g6(double v) {
    return format_g(v, 6);
}

} // namespace

int class_distance(const std::string& observed, const std::string& target) {
    if (observed.empty()) return 2;
    if (observed == target) return 0;
    const int a = ordinal(observed), b = ordinal(target);
    if (a >= 0 && b >= 0) return std::abs(a - b);
    return 1;
}

std::string majority_class(const std::vector<std::string>& classes) {
    std::map<std::string, int> n;
    for (const std::string& c : classes)
        if (!c.empty()) ++n[c];
    if (n.empty()) return "";
    int best = 0;
    for (const auto& [c, k] : n)
        best = std::max(best, k);
    std::string out;
    for (const auto& [c, k] : n) // std::map: sorted
        if (k == best) out.append(out.empty() ? "" : " | ").append(c);
    return out;
}

SequenceResult score_sequences(const Table& design, const Table& responses,
                               const SequenceSpec& spec) {
    if (spec.values.empty()) throw InputError("sequence: no target values");
    if (spec.values.size() != spec.classes.size())
        throw InputError("sequence: " + std::to_string(spec.values.size()) + " values but " +
                         std::to_string(spec.classes.size()) + " classes");
    SequenceResult r;
    r.spec = spec;
    const std::size_t ax = find_column(design, spec.axis, "design");
    const std::size_t rc = find_column(responses, spec.response, "response table");
    std::map<std::string, std::string> cls; // id -> class
    for (const auto& row : responses.rows)
        if (rc < row.size()) cls[row[0]] = row[rc];

    // Key columns: everything but id, seed, replica, block and the axis.
    std::vector<std::size_t> kc;
    for (std::size_t c = 0; c < design.header.size(); ++c) {
        const std::string& h = design.header[c];
        if (c == ax || h == "id" || h == "seed" || h == "replica" || h == "block") continue;
        kc.push_back(c);
        r.key_columns.push_back(h);
    }
    auto target_index = [&](const std::string& cell) -> int {
        double v = 0;
        const std::optional<double> x = text::parse_number(cell); // no inf, nan or hex
        if (!x) return -1;
        v = *x;
        for (std::size_t k = 0; k < spec.values.size(); ++k)
            if (std::abs(v - spec.values[k]) <=
                1e-9 * std::max(std::abs(v), std::abs(spec.values[k])))
                return static_cast<int>(k);
        return -1;
    };

    std::map<std::vector<std::string>, std::size_t> index;  // key -> point
    std::vector<std::vector<std::vector<std::string>>> raw; // point, value, replica classes
    std::vector<bool> seen_value(spec.values.size(), false);
    for (const auto& row : design.rows) {
        if (row.size() != design.header.size()) continue;
        const int k = target_index(row[ax]);
        if (k < 0) continue;
        seen_value[static_cast<std::size_t>(k)] = true;
        std::vector<std::string> key;
        for (const std::size_t c : kc)
            key.push_back(row[c]);
        auto [it, fresh] = index.try_emplace(key, r.points.size());
        if (fresh) {
            SequencePoint p;
            p.point = static_cast<int>(r.points.size()) + 1;
            p.key = key;
            p.ids.resize(spec.values.size());
            r.points.push_back(p);
            raw.emplace_back(spec.values.size());
        }
        SequencePoint& p = r.points[it->second];
        auto& ids = p.ids[static_cast<std::size_t>(k)];
        if (std::find(ids.begin(), ids.end(), row[0]) != ids.end()) continue; // one run, two rows
        ids.push_back(row[0]);
        const auto c = cls.find(row[0]);
        raw[it->second][static_cast<std::size_t>(k)].push_back(c == cls.end() ? "" : c->second);
    }
    for (std::size_t k = 0; k < spec.values.size(); ++k)
        if (!seen_value[k])
            throw InputError("sequence: no design row has " + spec.axis + " = " +
                             g6(spec.values[k]));
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        SequencePoint& p = r.points[i];
        p.classes.resize(spec.values.size());
        for (std::size_t k = 0; k < spec.values.size(); ++k) {
            p.classes[k] = majority_class(raw[i][k]);
            if (p.classes[k].empty()) ++p.missing;
            if (p.classes[k] == spec.classes[k]) ++p.matches;
            p.distance += class_distance(p.classes[k], spec.classes[k]);
        }
        if (p.matches == static_cast<int>(spec.values.size())) ++r.full_matches;
    }
    std::stable_sort(r.points.begin(), r.points.end(),
                     [](const SequencePoint& a, const SequencePoint& b) {
                         if (a.distance != b.distance) return a.distance < b.distance;
                         if (a.matches != b.matches) return a.matches > b.matches;
                         return a.point < b.point;
                     });
    return r;
}

std::string sequence_csv(const SequenceResult& r) {
    std::vector<std::string> head = {"rank", "point"};
    head.insert(head.end(), r.key_columns.begin(), r.key_columns.end());
    for (const double v : r.spec.values)
        head.push_back(std::string("class@").append(g6(v)));
    for (const char* h : {"matches", "distance", "missing", "ids"})
        head.emplace_back(h);
    std::string out = text::csv_row(head);
    int rank = 0;
    for (const SequencePoint& p : r.points) {
        std::vector<std::string> row = {std::to_string(++rank), std::to_string(p.point)};
        row.insert(row.end(), p.key.begin(), p.key.end());
        row.insert(row.end(), p.classes.begin(), p.classes.end());
        row.push_back(std::to_string(p.matches));
        row.push_back(std::to_string(p.distance));
        row.push_back(std::to_string(p.missing));
        std::string ids;
        for (const auto& v : p.ids)
            for (const std::string& id : v)
                ids.append(ids.empty() ? "" : ";").append(id);
        row.push_back(ids);
        out += text::csv_row(row);
    }
    return out;
}

std::string sequence_report(const SequenceResult& r, std::size_t top) {
    const SequenceSpec& s = r.spec;
    std::ostringstream out;
    out << "## Target sequence\n\nTarget (`" << s.response << "` along `" << s.axis << "`): ";
    for (std::size_t k = 0; k < s.values.size(); ++k)
        out << (k ? ", " : "") << s.classes[k] << " at " << g6(s.values[k]);
    out << ".\n\n"
        << r.full_matches << " of " << r.points.size()
        << " sample points show the whole sequence. Each point's distance is the sum over the "
           "target values of the distance of its class from the target's: the difference of "
           "ranks on bulk rolls only < coexisting < surface rolls only, 1 for any other class "
           "(none, unclear, undetermined, a tie of replicas), 2 for a failed or missing run. "
           "All points with their runs' ids: `sequence.csv`.\n\n";
    const std::size_t n = std::min(top, r.points.size());
    if (n == 0) return out.str();
    out << "The " << n << " closest points:\n\n| rank | point | distance | matches |";
    for (const double v : s.values)
        out << " " << g6(v) << " |";
    for (const std::string& c : r.key_columns)
        out << " " << c << " |";
    out << "\n|---|---|---|---|";
    for (std::size_t k = 0; k < s.values.size() + r.key_columns.size(); ++k)
        out << "---|";
    out << "\n";
    for (std::size_t i = 0; i < n; ++i) {
        const SequencePoint& p = r.points[i];
        out << "| " << i + 1 << " | " << p.point << " | " << p.distance << " | " << p.matches
            << " |";
        for (const std::string& c : p.classes)
            out << " " << (c.empty() ? std::string("(no run)") : c) << " |";
        for (const std::string& v : p.key)
            out << " " << v << " |";
        out << "\n";
    }
    out << "\n";
    return out.str();
}

} // namespace gs::analysis::gsa
