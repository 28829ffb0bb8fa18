// Test helper for the CI transition check (tests/study/ci_transitions.sh, ctest label
// `transitions`):
//   check_transitions ANALYSIS_DIR BANDS.yaml [--values-only] [--scale-gamma-n X]
// reads `study analyze`'s transitions.json, indicators_mean.dat and runs.csv from ANALYSIS_DIR
// (and the energy ledger of each run file runs.csv names) and checks them against the
// expectations of BANDS.yaml (tests/study/ci_transitions.yaml):
//   transitions: {KEY: {status: located, band: [lo, hi]} | {status: absent} |
//                      {status: [absent, undetermined]}}
//       each transition's status (one of a list: "not located", for a transition decided by
//       significance, which a 3-seed study may leave undetermined), and a located estimate
//       inside [lo, hi];
//   regimes: [{gamma_n: G, bulk: present|absent|any, surface: present|absent|any}]
//       the seed-mean indicators at gamma_n = G (relative match 1e-6): bulk present when D < 0,
//       absent when D > 0; surface present when S > 2 se, absent when S < 2 se;
//   and, for each order the analysis's transition table asserts (TransitionSpec::above), when
//   both are located, e.g. that surface rolls appear at a larger gamma_n than the one at which
//   bulk rolls disappear (gamma_1 > gamma_2, the paper's order); a key the table does not have
//   fails;
//   trend: {indicator: D | S, high: [G...], low: [G...]}
//       the indicator's mean over the `low` gamma_n exceeds its mean over the `high` ones by more
//       than 2 combined standard errors (D rising as gamma_n falls: the bulk rolls weaken);
//   values: [{gamma_n: G, QUANTITY: [reference mean, sigma], ...}], alpha: A
//       the seed mean of each quantity (kValues) at each gamma_n within its band: with
//       z = (mean - reference) / sigma over the k values checked, every |z| <= z_max, the
//       two-sided normal quantile at A / k (Bonferroni: all k inside with probability >= 1 - A
//       for a correct engine), and sum z^2 <= the chi-square quantile with k degrees of freedom
//       at 1 - A (many small shifts together, e.g. a damping off by a factor 2).
// --values-only checks the values alone, at the gamma_n the analysis has (a subset of the
// points: the negative controls); --scale-gamma-n X multiplies the analysis' gamma_n by X before
// matching (a run at 2 g checked at g is what an engine that doubles gamma_n computes at g).
// Prints one line per check; exit 0 when all hold, 1 otherwise, 2 on unreadable input.
//
//   check_transitions derive REF_ANALYSIS_DIR FACTOR
// writes such a bands file (stdout) from a reference study of the same system: FACTOR is the
// expected ratio of the checked study's standard errors to the reference's (sqrt of the ratio of
// seeds times cycles). A regime is asserted at a gamma_n only where the reference is decisive,
// |indicator| > 3 FACTOR se_ref (wrong sign in the checked study: < 0.2 % per point), se_ref
// being at least the median of the reference's standard errors over the points; a transition
// the reference locates in >= 90 % of its bootstrap resamples gets a band of its estimate +- (3
// FACTOR times its 16-84 % half-width + the grid half-spacing) in ln gamma_n, one it locates in
// <= 10 % is asserted absent; the trend compares the 3 largest and 3 smallest gamma_n. Each
// value's sigma is that of the difference of two independent means: sqrt(se_ci^2 + se_ref^2)
// with se_ci = FACTOR se_ref, se_ref floored at the median over the points (of se for D and S,
// which cross zero; of se / |mean| times |mean| for the positive quantities): a 6-seed standard
// error alone is uncertain by ~30 %, the median over 12 points by ~10 %.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/transitions/table.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"

namespace {

namespace layout = gs::engine::layout;

int failures = 0;

/// A key of the analysis's transition table.
bool known(const std::string& key) {
    for (const gs::analysis::TransitionSpec& s : gs::analysis::transition_specs())
        if (key == s.key) return true;
    return false;
}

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

/// The quantities of `values`: the roll indicators D and S (cm per snapshot interval) and the
/// stream function's extremes psi_ccw_max, psi_cw_max (g per interval) of runs.csv; from the
/// run's energy ledger over the averaged cycles: the mean translational kinetic energy
/// (`kinetic`) and the energy dissipated per cycle in the normal and the tangential damping
/// (`diss_normal`, `diss_tangential`; erg). The last four are positive: their standard errors
/// are floored in relative terms (derive).
const std::vector<std::string> kValues = {"D",       "S",           "psi_ccw_max",    "psi_cw_max",
                                          "kinetic", "diss_normal", "diss_tangential"};
bool positive_quantity(const std::string& q) {
    return q != "D" && q != "S";
}

std::vector<std::string> split_csv(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (const char c : line) {
        if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

struct Stat {
    double mean = 0, se = 0;
    int n = 0;
};
using PointValues = std::map<double, std::map<std::string, Stat>>;

/// Per gamma_n, the seed mean and its standard error (sd / sqrt(n)) of each of kValues, from
/// runs.csv and the run files it names.
PointValues read_values(const std::string& dir, double scale) {
    const std::string path = dir + "/runs.csv";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string line;
    std::vector<std::string> head;
    std::map<double, std::map<std::string, std::vector<double>>> per;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (head.empty()) {
            head = split_csv(line);
            continue;
        }
        const std::vector<std::string> f = split_csv(line);
        auto col = [&](const std::string& name) -> const std::string& {
            for (std::size_t i = 0; i < head.size() && i < f.size(); ++i)
                if (head[i] == name) return f[i];
            throw std::runtime_error(path + ": no column '" + name + "'");
        };
        const double g = std::stod(col("gamma_n")) * scale;
        auto& v = per[g];
        for (const char* q : {"D", "S", "psi_ccw_max", "psi_cw_max"})
            v[q].push_back(std::stod(col(q)));
        std::string file = col("path");
        if (!std::ifstream(file)) file = dir + "/../runs/" + col("run_id") + "/run.h5";
        const gs::engine::io::RunFileReader r(file);
        const YAML::Node scene = YAML::Load(r.read_string(layout::kSceneDataset));
        const auto t = static_cast<std::size_t>(scene["schedule"]["transient_cycles"].as<int>());
        auto ledger = [&](const char* m) {
            const std::vector<double> x = r.read_doubles(layout::member(layout::kEnergy, m));
            if (x.size() < t + 2)
                throw std::runtime_error(file + ": " + m + " has " + std::to_string(x.size()) +
                                         " rows, expected more than transient_cycles + 1");
            return x;
        };
        const std::vector<double> ke = ledger(layout::kEnergyKinTrans);
        const std::vector<double> dn = ledger(layout::kEnergyDissNormal);
        const std::vector<double> dt = ledger(layout::kEnergyDissTangential);
        const double cycles = static_cast<double>(ke.size() - 1 - t);
        double k = 0;
        for (std::size_t i = t; i < ke.size(); ++i)
            k += ke[i];
        v["kinetic"].push_back(k / static_cast<double>(ke.size() - t));
        v["diss_normal"].push_back((dn.back() - dn[t]) / cycles);
        v["diss_tangential"].push_back((dt.back() - dt[t]) / cycles);
    }
    PointValues out;
    for (const auto& [g, qs] : per)
        for (const auto& [q, x] : qs) {
            Stat st;
            st.n = static_cast<int>(x.size());
            for (const double xi : x)
                st.mean += xi / st.n;
            double ss = 0;
            for (const double xi : x)
                ss += (xi - st.mean) * (xi - st.mean);
            st.se = st.n > 1 ? std::sqrt(ss / (st.n - 1) / st.n) : 0.0;
            out[g][q] = st;
        }
    if (out.empty()) throw std::runtime_error(path + ": no run");
    return out;
}

/// Upper quantile of the standard normal distribution: z with P(Z > z) = p (bisection on erfc).
double normal_upper(double p) {
    double lo = 0, hi = 40;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Upper quantile of chi-square with k degrees of freedom at probability p (Wilson-Hilferty:
/// (X/k)^(1/3) is nearly normal with mean 1 - 2/(9k), variance 2/(9k); relative error of the
/// quantile below 1 % for k >= 5 at p = 1e-3).
double chi2_upper(int k, double p) {
    const double v = 2.0 / (9.0 * k);
    return k * std::pow(1 - v + normal_upper(p) * std::sqrt(v), 3);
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
        // A status only where the reference's bootstrap is decisive: located in >= 90 % of the
        // resamples (with a band) or in <= 10 % (absent).
        const std::string key = tr["key"].as<std::string>();
        const double frac = tr["bootstrap"]["located_fraction"].as<double>();
        const std::string status = tr["status"].as<std::string>();
        // A step_fit row of the table (the flow rows, the column fits): its located fraction is the
        // share of Monte Carlo redraws that locate it inside the grid. Decisively not located (<=
        // 10 %): the fitted step misses the grid or does not cross zero, and with other seeds it
        // may do either, so both are accepted. Decisively located (>= 90 %): the band below.
        const bool step_fit = known(key) && gs::analysis::transition_spec(key).rule ==
                                                gs::analysis::DecisionRule::step_fit;
        if (step_fit && status != "located" && frac <= 0.1) {
            std::printf("  %s: {status: [absent, undetermined]} # reference: %s (step fit)\n",
                        key.c_str(), status.c_str());
            ++located;
            continue;
        }
        if (status != "located" && frac <= 0.1) {
            // Decided by significance: the checked study's fewer seeds may leave it undetermined
            // where the reference says absent, or the reverse; either is "not located".
            const bool sig =
                tr["decision"] && tr["decision"].as<std::string>().rfind("significance", 0) == 0;
            std::printf("  %s: {status: %s} # reference: %s, located in %s of the resamples\n",
                        key.c_str(), sig ? "[absent, undetermined]" : status.c_str(),
                        status.c_str(), fmt(frac, 3).c_str());
            ++located;
            continue;
        }
        if (status != "located" || frac < 0.9) {
            std::printf("  # %s: not asserted, the reference is not decisive (%s, located in %s "
                        "of the resamples)\n",
                        key.c_str(), status.c_str(), fmt(frac, 3).c_str());
            continue;
        }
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
    // Values: the reference mean and sigma of each quantity at each gamma_n (see the header).
    const PointValues pv = read_values(dir, 1.0);
    std::map<std::string, double> floor_abs, floor_rel;
    for (const std::string& q : kValues) {
        std::vector<double> a, r;
        for (const auto& [g, qs] : pv) {
            a.push_back(qs.at(q).se);
            r.push_back(qs.at(q).se / std::max(std::abs(qs.at(q).mean), 1e-300));
        }
        std::sort(a.begin(), a.end());
        std::sort(r.begin(), r.end());
        floor_abs[q] = a[a.size() / 2];
        floor_rel[q] = r[r.size() / 2];
    }
    std::printf("# values: [reference mean, sigma], sigma = sqrt(1 + FACTOR^2) max(se_ref, floor); "
                "floors (median over gamma_n):");
    for (const std::string& q : kValues)
        std::printf(" %s %s%s", q.c_str(),
                    fmt(positive_quantity(q) ? floor_rel[q] : floor_abs[q], 2).c_str(),
                    positive_quantity(q) ? " x |mean|" : "");
    std::printf("\nalpha: 0.001\nvalues:\n");
    for (auto it = pv.rbegin(); it != pv.rend(); ++it) {
        std::printf("  - {gamma_n: %s", fmt(it->first, 10).c_str());
        for (const std::string& q : kValues) {
            const Stat& st = it->second.at(q);
            const double fl =
                positive_quantity(q) ? floor_rel[q] * std::abs(st.mean) : floor_abs[q];
            const double sigma = std::sqrt(1 + factor * factor) * std::max(st.se, fl);
            std::printf(", %s: [%s, %s]", q.c_str(), fmt(st.mean, 6).c_str(),
                        fmt(sigma, 3).c_str());
        }
        std::printf("}\n");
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
    bool values_only = false;
    double scale = 1.0;
    bool usage = argc < 3;
    for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--values-only")
            values_only = true;
        else if (a == "--scale-gamma-n" && i + 1 < argc)
            scale = std::stod(argv[++i]);
        else
            usage = true;
    }
    if (usage) {
        std::fprintf(stderr, "usage: check_transitions ANALYSIS_DIR BANDS.yaml [--values-only] "
                             "[--scale-gamma-n X]\n"
                             "       check_transitions derive REF_ANALYSIS_DIR FACTOR\n");
        return 2;
    }
    const std::string dir = argv[1];
    try {
        const YAML::Node bands = YAML::LoadFile(argv[2]);
        if (const YAML::Node vals = bands["values"]) {
            const PointValues pv = read_values(dir, scale);
            const double alpha = bands["alpha"].as<double>();
            std::vector<std::pair<std::string, double>> z;
            int points = 0;
            for (const YAML::Node& row : vals) {
                const double g = row["gamma_n"].as<double>();
                const std::map<std::string, Stat>* qs = nullptr;
                for (const auto& [gi, vi] : pv)
                    if (std::abs(gi - g) <= 1e-6 * g) qs = &vi;
                if (!qs) {
                    if (!values_only)
                        report(false, "gamma_n = " + fmt(g) + ": no such point in runs.csv");
                    continue;
                }
                ++points;
                for (const std::string& q : kValues) {
                    const double ref = row[q][0].as<double>(), sigma = row[q][1].as<double>();
                    z.emplace_back("gamma_n = " + fmt(g) + ": " + q + " = " + fmt(qs->at(q).mean) +
                                       ", reference " + fmt(ref) + " +- " + fmt(sigma),
                                   (qs->at(q).mean - ref) / sigma);
                }
            }
            if (z.empty()) throw std::runtime_error("no gamma_n of the analysis is in the bands");
            const int k = static_cast<int>(z.size());
            const double zmax = normal_upper(alpha / (2 * k));
            double chi2 = 0;
            for (const auto& [what, zi] : z) {
                report(std::abs(zi) <= zmax,
                       what + ": |z| = " + fmt(std::abs(zi)) + " <= " + fmt(zmax));
                chi2 += zi * zi;
            }
            const double lim = chi2_upper(k, alpha);
            report(chi2 <= lim, "values at " + std::to_string(points) + " gamma_n: sum z^2 = " +
                                    fmt(chi2) + " <= chi-square(" + std::to_string(k) +
                                    ") at 1 - " + fmt(alpha) + " = " + fmt(lim));
        } else if (values_only) {
            throw std::runtime_error(std::string(argv[2]) + ": no values");
        }
        if (values_only) return failures == 0 ? 0 : 1;
        const YAML::Node t = YAML::LoadFile(dir + "/transitions.json");
        const auto ind = read_indicators(dir + "/indicators_mean.dat");
        std::map<std::string, YAML::Node> found;
        for (const YAML::Node& tr : t["transitions"])
            found[tr["key"].as<std::string>()] = tr;
        for (const auto& b : bands["transitions"]) {
            const std::string key = b.first.as<std::string>();
            std::vector<std::string> wants;
            if (b.second["status"].IsSequence())
                for (const YAML::Node& w : b.second["status"])
                    wants.push_back(w.as<std::string>());
            else
                wants.push_back(b.second["status"].as<std::string>());
            std::string want = wants.front();
            for (std::size_t i = 1; i < wants.size(); ++i)
                want += "' or '" + wants[i];
            if (!known(key)) {
                report(false, key + ": not a transition of the analysis (its table: "
                                    "analysis/transitions/table.cpp)");
                continue;
            }
            if (!found.count(key)) {
                report(false, key + ": not in transitions.json");
                continue;
            }
            const YAML::Node& tr = found[key];
            const std::string status = tr["status"].as<std::string>();
            report(std::find(wants.begin(), wants.end(), status) != wants.end(),
                   key + ": status '" + status + "', expected '" + want + "'");
            if (want == "located" && status == "located") {
                const double est = tr["estimate"].as<double>();
                const double lo = b.second["band"][0].as<double>();
                const double hi = b.second["band"][1].as<double>();
                report(est >= lo && est <= hi,
                       key + ": estimate " + fmt(est) + " in [" + fmt(lo) + ", " + fmt(hi) + "]");
            }
        }
        // The order the table asserts (TransitionSpec::above): e.g. surface rolls appear at a
        // larger gamma_n than the one at which bulk rolls vanish, per family.
        auto feature = [](const gs::analysis::TransitionSpec& s) {
            const std::string n = s.name;
            return n.substr(0, n.find(" ("));
        };
        for (const gs::analysis::TransitionSpec& s : gs::analysis::transition_specs()) {
            if (!*s.above) continue;
            const gs::analysis::TransitionSpec& b = gs::analysis::transition_spec(s.above);
            if (found.count(s.key) && found.count(b.key) &&
                found[s.key]["status"].as<std::string>() == "located" &&
                found[b.key]["status"].as<std::string>() == "located") {
                const double g1 = found[s.key]["estimate"].as<double>();
                const double g2 = found[b.key]["estimate"].as<double>();
                report(g1 > g2, std::string(s.family) + ": " + feature(s) + " at " + s.symbol +
                                    " = " + fmt(g1) + " > " + b.symbol + " = " + fmt(g2) +
                                    " where " + feature(b));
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
