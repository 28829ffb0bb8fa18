// Test helper for the CI transition check (tests/study/ci_transitions.sh, ctest label
// `transitions`):
//   check_transitions ANALYSIS_DIR BANDS.yaml
// reads `study analyze`'s transitions.json and indicators_mean.dat from ANALYSIS_DIR and checks
// them against the expectations of BANDS.yaml (tests/study/ci_transitions.yaml):
//   transitions: {KEY: {status: located, band: [lo, hi]} | {status: absent}}
//       each transition's status, and a located estimate inside [lo, hi];
//   regimes: [{gamma_n: G, bulk: present|absent|any, surface: present|absent|any}]
//       the seed-mean indicators at gamma_n = G (relative match 1e-6): bulk present when D < 0,
//       absent when D > 0; surface present when S > 2 se, absent when S < 2 se;
//   and, when both are located, that surface rolls appear at a larger gamma_n than the one at
//   which bulk rolls vanish (gamma_1 > gamma_2, the paper's order).
//   trend: {indicator: D | S, high: [G...], low: [G...]}
//       the indicator's mean over the `low` gamma_n exceeds its mean over the `high` ones by more
//       than 2 combined standard errors (D rising as gamma_n falls: the bulk rolls weaken).
// Prints one line per check; exit 0 when all hold, 1 otherwise, 2 on unreadable input.
//
//   check_transitions derive REF_ANALYSIS_DIR FACTOR
// writes such a bands file (stdout) from a reference study of the same system: FACTOR is the
// expected ratio of the checked study's standard errors to the reference's (sqrt of the ratio of
// seeds times cycles). A regime is asserted at a gamma_n only where the reference is decisive,
// |indicator| > 3 FACTOR se_ref (wrong sign in the checked study: < 0.2 % per point), se_ref
// being at least the median of the reference's standard errors over the points; a transition
// the reference locates in >= 90 % of its bootstrap resamples gets a band of its estimate +- (3
// FACTOR times its 16-84 % half-width + the grid half-spacing) in ln gamma_n; the trend compares
// the 3 largest and 3 smallest gamma_n.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

int failures = 0;

void report(bool ok, const std::string& what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    if (!ok) ++failures;
}

struct Indicators {
    double S, S_err, D, D_err;
};

std::map<double, Indicators> read_indicators(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::map<double, Indicators> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        double g;
        Indicators v;
        int n;
        if (ls >> g >> v.S >> v.S_err >> v.D >> v.D_err >> n) out[g] = v;
    }
    return out;
}

std::string fmt(double v, int digits) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

int derive(const std::string& dir, double factor) {
    const YAML::Node t = YAML::LoadFile(dir + "/transitions.json");
    const auto ind = read_indicators(dir + "/indicators_mean.dat");
    std::printf(
        "# Acceptance bands for the CI transition check, derived by\n"
        "#   check_transitions derive %s %g\n"
        "# from the reference study (sweep '%s', git %s). FACTOR = expected ratio of the CI "
        "study's\n# standard errors to the reference's. Regimes only where the reference "
        "is decisive\n# (|indicator| > 3 FACTOR max(se_ref, median se_ref)); transition bands: "
        "estimate +- (3 "
        "FACTOR x 16-84 %% half-width\n# + grid half-spacing) in ln gamma_n.\n",
        dir.c_str(), factor, t["sweep"].as<std::string>().c_str(),
        t["git_revision"].as<std::string>().c_str());
    std::printf("transitions:\n");
    int located = 0;
    for (const YAML::Node& tr : t["transitions"]) {
        // Only a transition the reference's bootstrap locates robustly (>= 90 % of resamples).
        if (tr["status"].as<std::string>() != "located" ||
            tr["bootstrap"]["located_fraction"].as<double>() < 0.9)
            continue;
        const double est = tr["estimate"].as<double>();
        const double lo16 = tr["interval_16_84"][0].as<double>();
        const double hi84 = tr["interval_16_84"][1].as<double>();
        const double half = 0.5 * (std::log(hi84) - std::log(lo16));
        const double grid = tr["grid_half_spacing_ln"].as<double>();
        const double w = 3 * factor * half + grid;
        std::printf("  %s: {status: located, band: [%s, %s]} # reference %s [%s, %s]\n",
                    tr["key"].as<std::string>().c_str(), fmt(est * std::exp(-w), 4).c_str(),
                    fmt(est * std::exp(w), 4).c_str(), fmt(est, 4).c_str(), fmt(lo16, 4).c_str(),
                    fmt(hi84, 4).c_str());
        ++located;
    }
    if (located == 0) std::printf("  {}\n");
    std::printf("regimes:\n");
    // A point's seed scatter from few seeds can be small by chance; the median over the points
    // is the floor of each point's standard error.
    auto median_err = [&](bool d) {
        std::vector<double> e;
        for (const auto& [g, v] : ind)
            e.push_back(d ? v.D_err : v.S_err);
        std::sort(e.begin(), e.end());
        return e.empty() ? 0.0 : e[e.size() / 2];
    };
    const double floor_D = median_err(true), floor_S = median_err(false);
    std::printf("# se floors (median over gamma_n): D %s, S %s\n", fmt(floor_D, 2).c_str(),
                fmt(floor_S, 2).c_str());
    for (auto it = ind.rbegin(); it != ind.rend(); ++it) {
        const auto& [g, v] = *it;
        const double dD = 3 * factor * std::max(v.D_err, floor_D);
        const double dS = 3 * factor * std::max(v.S_err, floor_S);
        const char* bulk = v.D < -dD ? "present" : v.D > dD ? "absent" : "any";
        const char* surf = v.S > dS ? "present" : v.S < -dS ? "absent" : "any";
        std::printf("  - {gamma_n: %s, bulk: %s, surface: %s} # reference D = %s +- %s, S = %s "
                    "+- %s\n",
                    fmt(g, 10).c_str(), bulk, surf, fmt(v.D, 3).c_str(), fmt(v.D_err, 2).c_str(),
                    fmt(v.S, 3).c_str(), fmt(v.S_err, 2).c_str());
    }
    if (ind.size() >= 6) {
        std::vector<double> g;
        for (const auto& [gi, vi] : ind)
            g.push_back(gi);
        const std::size_t n = g.size();
        std::printf("trend: {indicator: D, high: [%s, %s, %s], low: [%s, %s, %s]}\n",
                    fmt(g[n - 1], 10).c_str(), fmt(g[n - 2], 10).c_str(), fmt(g[n - 3], 10).c_str(),
                    fmt(g[0], 10).c_str(), fmt(g[1], 10).c_str(), fmt(g[2], 10).c_str());
    }
    return 0;
}

const Indicators* at(const std::map<double, Indicators>& ind, double g) {
    for (const auto& [gi, vi] : ind)
        if (std::abs(gi - g) <= 1e-6 * g) return &vi;
    return nullptr;
}

} // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::string(argv[1]) == "derive") {
        try {
            return derive(argv[2], std::stod(argv[3]));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "check_transitions: %s\n", e.what());
            return 2;
        }
    }
    if (argc != 3) {
        std::fprintf(stderr, "usage: check_transitions ANALYSIS_DIR BANDS.yaml\n"
                             "       check_transitions derive REF_ANALYSIS_DIR FACTOR\n");
        return 2;
    }
    const std::string dir = argv[1];
    try {
        const YAML::Node t = YAML::LoadFile(dir + "/transitions.json");
        const YAML::Node bands = YAML::LoadFile(argv[2]);
        const auto ind = read_indicators(dir + "/indicators_mean.dat");
        std::map<std::string, YAML::Node> found;
        for (const YAML::Node& tr : t["transitions"])
            found[tr["key"].as<std::string>()] = tr;
        for (const auto& b : bands["transitions"]) {
            const std::string key = b.first.as<std::string>();
            const std::string want = b.second["status"].as<std::string>();
            if (!found.count(key)) {
                report(false, key + ": not in transitions.json");
                continue;
            }
            const YAML::Node& tr = found[key];
            const std::string status = tr["status"].as<std::string>();
            report(status == want, key + ": status '" + status + "', expected '" + want + "'");
            if (want == "located" && status == "located") {
                const double est = tr["estimate"].as<double>();
                const double lo = b.second["band"][0].as<double>();
                const double hi = b.second["band"][1].as<double>();
                report(est >= lo && est <= hi,
                       key + ": estimate " + fmt(est) + " in [" + fmt(lo) + ", " + fmt(hi) + "]");
            }
        }
        for (const char* m : {"columns", "pattern"}) {
            const std::string k1 = std::string("gamma_1_") + m, k2 = std::string("gamma_2_") + m;
            if (found.count(k1) && found.count(k2) &&
                found[k1]["status"].as<std::string>() == "located" &&
                found[k2]["status"].as<std::string>() == "located") {
                const double g1 = found[k1]["estimate"].as<double>();
                const double g2 = found[k2]["estimate"].as<double>();
                report(g1 > g2, std::string(m) + ": surface rolls appear at gamma_1 = " + fmt(g1) +
                                    " > gamma_2 = " + fmt(g2) + " where bulk rolls vanish");
            }
        }
        for (const YAML::Node& r : bands["regimes"]) {
            const double g = r["gamma_n"].as<double>();
            const Indicators* v = at(ind, g);
            if (!v) {
                report(false, "gamma_n = " + fmt(g) + ": no such point in indicators_mean.dat");
                continue;
            }
            const std::string bulk = r["bulk"] ? r["bulk"].as<std::string>() : "any";
            const std::string surf = r["surface"] ? r["surface"].as<std::string>() : "any";
            const std::string at = "gamma_n = " + fmt(g) + ": ";
            if (bulk == "present")
                report(v->D < 0, at + "bulk rolls present, D = " + fmt(v->D) + " < 0");
            if (bulk == "absent")
                report(v->D > 0, at + "bulk rolls absent, D = " + fmt(v->D) + " > 0");
            const double s2 = 2 * v->S_err;
            if (surf == "present")
                report(v->S > s2,
                       at + "surface rolls present, S = " + fmt(v->S) + " > 2 se = " + fmt(s2));
            if (surf == "absent")
                report(v->S < s2,
                       at + "surface rolls absent, S = " + fmt(v->S) + " < 2 se = " + fmt(s2));
        }
        if (const YAML::Node tr = bands["trend"]) {
            const std::string which = tr["indicator"].as<std::string>();
            auto mean = [&](const YAML::Node& list, double& se) {
                double m = 0, v2 = 0;
                int n = 0;
                for (const YAML::Node& gn : list) {
                    const Indicators* v = at(ind, gn.as<double>());
                    if (!v) throw std::runtime_error("trend: no gamma_n = " + gn.as<std::string>());
                    m += which == "D" ? v->D : v->S;
                    const double e = which == "D" ? v->D_err : v->S_err;
                    v2 += e * e;
                    ++n;
                }
                se = std::sqrt(v2) / n;
                return m / n;
            };
            double se_h = 0, se_l = 0;
            const double mh = mean(tr["high"], se_h), ml = mean(tr["low"], se_l);
            const double lim = 2 * std::sqrt(se_h * se_h + se_l * se_l);
            report(ml - mh > lim, which + " rises as gamma_n falls: mean " + fmt(ml) +
                                      " at the smallest gamma_n - mean " + fmt(mh) +
                                      " at the largest = " + fmt(ml - mh) +
                                      " > 2 se = " + fmt(lim));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_transitions: %s\n", e.what());
        return 2;
    }
    return failures == 0 ? 0 : 1;
}
