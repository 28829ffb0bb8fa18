// Sensitivity studies (see sensitivity.hpp).
#include "analysis/sensitivity/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "analysis/output/files.hpp"
#include "analysis/run/run_analysis.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// A canonical scalar as a table shows it: numbers to 6 significant digits, text as it is.
std::string short_value(const std::string& v) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size()) return v;
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", x);
    return b;
}

struct RunValues {
    double gamma_n = 0, S = nan, D = nan, uy = nan, uy_se = nan, h = nan;
    std::string regime;
};

/// Mean and standard error of the finite values (se from the scatter; NaN for fewer than 2).
std::pair<double, double> mean_se(const std::vector<double>& v) {
    double s = 0, s2 = 0;
    int n = 0;
    for (double x : v)
        if (std::isfinite(x)) {
            s += x;
            ++n;
        }
    if (n == 0) return {nan, nan};
    const double m = s / n;
    for (double x : v)
        if (std::isfinite(x)) s2 += (x - m) * (x - m);
    return {m, n > 1 ? std::sqrt(s2 / (n - 1) / n) : nan};
}

const std::vector<std::string>& neutral_keys() {
    static const std::vector<std::string> k = {"material.gamma_n", "seed"};
    return k;
}

} // namespace

SensitivityStudy analyse_sensitivity(const std::string& dir, AnalysisOptions o, std::ostream* log) {
    SensitivityStudy st;
    st.dir = dir;
    st.out_dir = o.out.empty() ? (fs::path(dir) / layout::kAnalysisDir).string() : o.out;
    // Every scene key is free: the variants are found below.
    const Discovery d = discover_runs(dir, o.sweep, engine::scene_key_list());
    st.left_out = d.left_out;
    if (d.used.empty()) throw InputError(dir + ": no complete run to analyse");
    resolve_options(o, d.used.front().scene);

    std::map<std::string, int> variant_of;    // canonical text without gamma_n, seed
    std::vector<engine::Scene> variant_scene; // one scene per variant
    auto variant = [&](const engine::Scene& s) {
        const std::string key = engine::canonical_yaml_without(s, neutral_keys());
        const auto [it, fresh] =
            variant_of.try_emplace(key, static_cast<int>(variant_scene.size()));
        if (fresh) variant_scene.push_back(s);
        return it->second;
    };
    std::map<std::pair<int, double>, std::vector<RunValues>> groups;
    for (const RunRecord& rec : d.used) {
        const RunAnalysis a = analyse_run(rec, o);
        RunValues v;
        v.gamma_n = rec.gamma_n;
        v.S = a.ind.S;
        v.D = a.ind.D;
        v.h = a.h;
        v.uy = a.uy_wall;
        v.uy_se = a.uy_wall_se;
        v.regime = a.ind.regime;
        groups[{variant(rec.scene), rec.gamma_n}].push_back(v);
    }
    std::map<std::pair<int, double>, std::pair<int, std::string>> failures;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / layout::kRunsDir)) {
        const fs::path fp = e.path() / layout::kFailedRunFile;
        if (!fs::exists(fp) || fs::exists(e.path() / layout::kRunFile)) continue;
        try {
            engine::io::RunFileReader r(fp.string());
            const engine::Scene s =
                engine::parse_scene(r.read_string(layout::kSceneDataset), fp.string());
            auto& [n, msg] = failures[{variant(s), s.material.gamma_n}];
            if (n++ == 0 && r.has_attr(layout::kProvenance, layout::kError))
                msg = r.attr_string(layout::kProvenance, layout::kError);
        } catch (const std::exception&) {
        }
    }

    // The keys in which the variants differ, and each variant's label.
    for (const std::string& k : engine::scene_key_list()) {
        if (k == "material.gamma_n" || k == "seed") continue;
        const std::string first = engine::canonical_value_of(variant_scene.front(), k);
        if (std::any_of(variant_scene.begin(), variant_scene.end(), [&](const engine::Scene& s) {
                return engine::canonical_value_of(s, k) != first;
            }))
            st.varied.push_back(k);
    }
    // A key's reference value is its most common one; labels name only the keys where a variant
    // leaves its reference (a key without a unique most common value is always named), so a
    // one-change-at-a-time design reads "grains.count=1500" and its base "reference".
    std::vector<std::string> reference(st.varied.size());
    std::vector<bool> tied(st.varied.size(), false);
    for (std::size_t k = 0; k < st.varied.size(); ++k) {
        std::map<std::string, int> count;
        for (const engine::Scene& s : variant_scene)
            ++count[engine::canonical_value_of(s, st.varied[k])];
        int best = 0;
        for (const auto& [value, n] : count) {
            if (n > best) {
                best = n;
                reference[k] = value;
                tied[k] = false;
            } else if (n == best) {
                tied[k] = true;
            }
        }
        if (!tied[k]) st.reference.push_back(st.varied[k] + "=" + short_value(reference[k]));
    }
    std::vector<std::string> labels;
    for (const engine::Scene& s : variant_scene) {
        std::string label;
        for (std::size_t k = 0; k < st.varied.size(); ++k) {
            const std::string v = engine::canonical_value_of(s, st.varied[k]);
            if (tied[k] || v != reference[k])
                label += (label.empty() ? "" : ", ") + st.varied[k] + "=" + short_value(v);
        }
        labels.push_back(
            label.empty() ? (variant_scene.size() > 1 ? "reference" : "(single variant)") : label);
    }
    // Variants numbered with the reference first, then by label.
    std::vector<int> order(variant_scene.size());
    for (std::size_t v = 0; v < order.size(); ++v)
        order[v] = static_cast<int>(v);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const bool ra = labels[static_cast<std::size_t>(a)] == "reference";
        const bool rb = labels[static_cast<std::size_t>(b)] == "reference";
        if (ra != rb) return ra;
        return labels[static_cast<std::size_t>(a)] < labels[static_cast<std::size_t>(b)];
    });
    std::vector<int> rank(order.size());
    for (std::size_t r = 0; r < order.size(); ++r) {
        rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
        st.labels.push_back(labels[static_cast<std::size_t>(order[r])]);
    }
    {
        std::map<std::pair<int, double>, std::vector<RunValues>> renumbered;
        for (auto& [key, runs] : groups)
            renumbered[{rank[static_cast<std::size_t>(key.first)], key.second}] = std::move(runs);
        groups = std::move(renumbered);
        std::map<std::pair<int, double>, std::pair<int, std::string>> f2;
        for (auto& [key, v] : failures)
            f2[{rank[static_cast<std::size_t>(key.first)], key.second}] = std::move(v);
        failures = std::move(f2);
    }
    for (const auto& [key, n_msg] : failures)
        groups.try_emplace(key);
    for (const auto& [key, runs] : groups) {
        SensitivityRow row;
        row.variant = key.first;
        row.gamma_n = key.second;
        row.runs = static_cast<int>(runs.size());
        if (failures.count(key)) {
            row.failed = failures[key].first;
            row.failure = failures[key].second;
        }
        std::vector<double> S, D, uy, h;
        std::map<std::string, int> regimes;
        for (const RunValues& v : runs) {
            S.push_back(v.S);
            D.push_back(v.D);
            uy.push_back(v.uy);
            h.push_back(v.h);
            ++regimes[v.regime];
        }
        std::tie(row.S, row.S_se) = mean_se(S);
        std::tie(row.D, row.D_se) = mean_se(D);
        std::tie(row.uy_wall, row.uy_wall_se) = mean_se(uy);
        if (runs.size() == 1) row.uy_wall_se = runs.front().uy_se; // within-run blocks
        row.surface = mean_se(h).first;
        for (const auto& [name, n] : regimes)
            row.regime += (row.regime.empty() ? "" : ", ") + name +
                          (regimes.size() > 1 ? " (" + std::to_string(n) + ")" : "");
        if (!std::isfinite(row.uy_wall) || !std::isfinite(row.uy_wall_se))
            row.wall_flow = "unclear";
        else if (row.uy_wall > 2 * row.uy_wall_se)
            row.wall_flow = "up";
        else if (row.uy_wall < -2 * row.uy_wall_se)
            row.wall_flow = "down";
        else
            row.wall_flow = "unclear";
        st.rows.push_back(row);
    }
    std::sort(st.rows.begin(), st.rows.end(), [](const SensitivityRow& a, const SensitivityRow& b) {
        if (a.variant != b.variant) return a.variant < b.variant;
        return a.gamma_n > b.gamma_n;
    });
    if (log)
        *log << "analysed " << d.used.size() << " runs: " << variant_scene.size() << " variants, "
             << st.rows.size() << " (variant, gamma_n) points\n";
    return st;
}

void write_sensitivity(SensitivityStudy& st) {
    fs::create_directories(st.out_dir);
    auto put = [&](const std::string& name, const std::string& text) {
        write_text(st.files, st.out_dir, name, text);
    };
    const std::string head = analysis_stamp();
    std::ostringstream c;
    c << "# " << head << ", study " << st.dir << "\n"
      << "# per (variant, gamma_n): seed means and standard errors; uy_wall: mean u_y of the "
         "folded bulk column over the bed (cm per snapshot interval, > 0 up)\n"
      << "variant,label,gamma_n,runs,failed,surface,S,S_se,D,D_se,uy_wall,uy_wall_se,wall_flow,"
         "regime,failure\n";
    for (const SensitivityRow& r : st.rows)
        c << r.variant << ",\"" << st.labels[static_cast<std::size_t>(r.variant)] << "\","
          << format_g(r.gamma_n, 4) << "," << r.runs << "," << r.failed << ","
          << format_g(r.surface, 4) << "," << format_g(r.S, 4) << "," << format_g(r.S_se, 4) << ","
          << format_g(r.D, 4) << "," << format_g(r.D_se, 4) << "," << format_g(r.uy_wall, 4) << ","
          << format_g(r.uy_wall_se, 4) << "," << r.wall_flow << ",\"" << r.regime << "\",\""
          << r.failure << "\"\n";
    put("sensitivity.csv", c.str());

    std::ostringstream m;
    int used = 0, failed = 0;
    for (const SensitivityRow& r : st.rows) {
        used += r.runs;
        failed += r.failed;
    }
    m << "# Sensitivity study: " << st.dir << "\n\n"
      << head << ". " << used << " complete runs used, " << failed
      << " failed (runs still missing from the sweep are not counted).\n\nVariants differ in: ";
    for (std::size_t k = 0; k < st.varied.size(); ++k)
        m << (k ? ", " : "") << "`" << st.varied[k] << "`";
    m << ".";
    if (!st.reference.empty()) {
        m << " Reference values (the most common value of each; labels name the departures): ";
        for (std::size_t k = 0; k < st.reference.size(); ++k)
            m << (k ? ", " : "") << "`" << st.reference[k] << "`";
        m << ".";
    }
    m << "\n\n| variant | gamma_n | runs | failed | surface (cm) | S (x = 0.3 L) | D (x = 0.1 L) "
         "| "
         "u_y at the wall column | wall flow | regime "
         "|\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SensitivityRow& r : st.rows)
        m << "| " << st.labels[static_cast<std::size_t>(r.variant)] << " | "
          << format_g(r.gamma_n, 4) << " | " << r.runs << " | " << r.failed << " | "
          << format_g(r.surface, 4) << " | " << format_g(r.S, 4) << " ± " << format_g(r.S_se, 4)
          << " | " << format_g(r.D, 4) << " ± " << format_g(r.D_se, 4) << " | "
          << format_g(r.uy_wall, 4) << " ± " << format_g(r.uy_wall_se, 4) << " | " << r.wall_flow
          << " | " << r.regime << " |\n";
    m << "\nS > 0: flow away from the wall along the surface (surface roll); D < 0: downward "
         "flow at the wall column (bulk roll; debiased, docs/analysis.md); u_y at the wall "
         "column averaged from the bottom layer to the top band, 'up'/'down' beyond 2 standard "
         "errors of the seed mean. Per-point data: `sensitivity.csv`.\n";
    bool any = false;
    for (const SensitivityRow& r : st.rows)
        if (r.failed > 0) {
            if (!any) m << "\nGuard stops:\n\n";
            any = true;
            m << "- " << st.labels[static_cast<std::size_t>(r.variant)]
              << ", gamma_n = " << format_g(r.gamma_n, 4) << ": " << r.failed
              << " run(s); first: " << r.failure << "\n";
        }
    if (!st.left_out.empty()) {
        m << "\nLeft out:\n\n";
        for (const LeftOut& l : st.left_out)
            m << "- " << l.path << ": " << l.reason << "\n";
    }
    put("report.md", m.str());
}

} // namespace gs::analysis
