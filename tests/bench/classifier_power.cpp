// Power and false-positive rate of the per-run topology classifier (analysis/flow/topology.hpp)
// on real runs (tests/bench/classifier_power.sh makes them; results/classifier-power/summary.md
// holds what it printed). Usage: classifier_power DEEP_DIR SHALLOW_DIR.
//   DEEP_DIR: single runs of a bed whose wall flow is down (expected: a bulk cell present);
//   SHALLOW_DIR: single runs of a bed whose grains rise at the walls (expected: a surface cell).
// Power: the fraction of the runs whose expected cell is called present. False positives: fields
// of two seeds of the same case, (psi_1 - psi_2) / sqrt 2 with se sqrt(se_1^2 + se_2^2) / sqrt 2
// and dof_1 + dof_2: their mean flow is zero, so every cell called present (or anything but
// "none") is false. Disjoint pairs (0, 1), (2, 3), ... are independent fields; all pairs are
// reported too (dependent, so no binomial interval). Rules: the former classifier (before), the
// block error of the folded psi with the storage telescoped (stream.hpp BlockError), and that
// error pooled over neighbouring points (TopologySpec::pool_radius; the default, after).
// Exit status 2 for a bad command line or an unreadable folder.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "analysis/fields/runs.hpp"
#include "analysis/flow/regimes.hpp"
#include "analysis/flow/stream.hpp"
#include "analysis/flow/topology.hpp"
#include "analysis/options/options.hpp"
#include "analysis/run/run_analysis.hpp"

using namespace gs::analysis;

namespace {

struct Rule {
    const char* name;
    TopologySpec spec;
    bool old_se = false; // the inputs with the former block error (plain, mirrors independent)
};

/// Each run's classifier input as study analyze forms it (the current block error of psi) and
/// with the former one: the plain scatter of the blocks' psi (storage included,
/// BlockError::plain) and the two mirror nodes' errors combined as independent.
struct Inputs {
    std::vector<TopologyInput> now, old;
};

Inputs load(const std::string& dir) {
    const Discovery d = discover_runs(dir);
    Inputs out;
    for (const RunRecord& r : d.used) {
        AnalysisOptions o;
        resolve_options(o, r.scene);
        const RunAnalysis a = analyse_run(r, o, FieldChoice::stored);
        out.now.push_back(a.topo_in);
        StreamFunction plain = stream_from_faces(*a.field.faces, 1, BlockError::plain);
        plain.psi_fold_se.clear(); // topology_input then combines the mirrors as independent
        out.old.push_back(topology_input(a.field, plain, a.surface, o.bottom));
    }
    return out;
}

TopologyInput difference(const TopologyInput& a, const TopologyInput& b) {
    TopologyInput d = a;
    for (std::size_t i = 0; i < a.psi.size(); ++i) {
        d.psi[i] = (a.psi[i] - b.psi[i]) / std::sqrt(2.0);
        d.se[i] = std::hypot(a.se[i], b.se[i]) / std::sqrt(2.0);
    }
    for (std::size_t i = 0; i < a.surface.size(); ++i)
        d.surface[i] = 0.5 * (a.surface[i] + b.surface[i]);
    d.dof = a.dof + b.dof;
    return d;
}

/// Wilson 95 % interval of k of n.
std::pair<double, double> wilson(int k, int n) {
    if (n == 0) return {0, 1};
    const double z = 1.96, p = static_cast<double>(k) / n, z2 = z * z / n;
    const double c = (p + z2 / 2) / (1 + z2),
                 h = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n)) / (1 + z2);
    return {std::max(0.0, c - h), std::min(1.0, c + h)};
}

double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::vector<std::string> scatter_rows;

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

void power(const char* label, const Inputs& set, const std::string& kind, const Rule& rule) {
    const std::vector<TopologyInput>& runs = rule.old_se ? set.old : set.now;
    int present = 0, undet = 0;
    std::vector<double> z, zp, dof;
    std::string regimes;
    for (const TopologyInput& in : runs) {
        const Topology t = classify_topology(in, rule.spec);
        const std::string& p = kind == "bulk" ? t.bulk : t.surface;
        present += p == "present";
        undet += p == "undetermined";
        z.push_back(kind == "bulk" ? t.z_bulk : t.z_surface);
        zp.push_back(t.z_present);
        dof.push_back(t.dof);
    }
    // The run-to-run scatter of the cell's strength against the run's own (block) error: their
    // ratio is what the blocks' error gets right (1) or overstates (< 1). Robust scatter: 1.4826
    // times the median absolute deviation (a run whose cell's extremum fell elsewhere does not
    // dominate it).
    std::vector<double> gv, gse;
    for (const TopologyInput& in : runs) {
        const Topology t = classify_topology(in, rule.spec);
        gv.push_back(kind == "bulk" ? t.gamma_bulk : t.gamma_surface);
        gse.push_back(kind == "bulk" ? t.gamma_bulk_se : t.gamma_surface_se);
    }
    const double gm = median(gv);
    std::vector<double> dev;
    for (double v : gv)
        dev.push_back(std::abs(v - gm));
    scatter_rows.push_back(std::string("| ") + label + " | " + rule.name + " | " + fmt(gm) + " | " +
                           fmt(1.4826 * median(dev)) + " | " + fmt(median(gse)) + " | " +
                           fmt(1.4826 * median(dev) / median(gse)) + " |");
    const auto [lo, hi] = wilson(present, static_cast<int>(runs.size()));
    std::printf("| %s | %s | %zu | %d (%.2f, 95 %% %.2f-%.2f) | %d | %.1f | %.2f | %.1f |\n", label,
                rule.name, runs.size(), present, static_cast<double>(present) / runs.size(), lo, hi,
                undet, median(z), median(zp), median(dof));
}

void nulls(const char* label, const Inputs& set, const Rule& rule) {
    const std::vector<TopologyInput>& runs = rule.old_se ? set.old : set.now;
    int n = 0, present = 0, not_none = 0, all = 0, all_present = 0, all_not_none = 0;
    std::vector<double> zmax_over_level;
    for (std::size_t i = 0; i < runs.size(); ++i)
        for (std::size_t j = i + 1; j < runs.size(); ++j) {
            const Topology t = classify_topology(difference(runs[i], runs[j]), rule.spec);
            const bool p = !t.cells.empty(), nn = t.regime != "none";
            ++all;
            all_present += p;
            all_not_none += nn;
            double zm = 0;
            for (double v : {t.z_bulk, t.z_surface})
                zm = std::max(zm, v);
            zmax_over_level.push_back(zm / t.z_present);
            if (i % 2 == 0 && j == i + 1) {
                ++n;
                present += p;
                not_none += nn;
            }
        }
    const auto [lo, hi] = wilson(present, n);
    const auto [lo2, hi2] = wilson(not_none, n);
    std::printf("| %s | %s | %d | %d (95 %% %.2f-%.2f) | %d (95 %% %.2f-%.2f) | %d / %d | %d / %d "
                "| %.2f |\n",
                label, rule.name, n, present, lo, hi, not_none, lo2, hi2, all_present, all,
                all_not_none, all, median(zmax_over_level));
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: classifier_power DEEP_DIR SHALLOW_DIR\n");
        return 2;
    }
    Inputs deep, shallow;
    try {
        deep = load(argv[1]);
        shallow = load(argv[2]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "classifier_power: %s\n", e.what());
        return 2;
    }
    TopologySpec per_point;
    per_point.pool_radius = 0;
    const Rule before{"before: block se with storage, mirrors independent, per-point t", per_point,
                      true};
    const Rule split{"block se of the fold, storage telescoped, per-point t", per_point, false};
    const Rule after{"after: that se pooled over radius 2 (default)", TopologySpec{}, false};
    const Rule* rules[] = {&before, &split, &after};
    std::printf("Power: runs whose expected cell is present\n\n");
    std::printf("| case | rule | runs | present | undetermined | median z of the cell | median "
                "presence level | median dof |\n|---|---|---|---|---|---|---|---|\n");
    for (const Rule* r : rules) {
        power("deep bed, bulk cell", deep, "bulk", *r);
        power("shallow bed, surface cell", shallow, "surface", *r);
    }
    std::printf(
        "\nThe cell's strength G (g per interval): seed scatter against the run's block error\n\n");
    std::printf("| case | rule | median G | seed scatter (1.4826 MAD) | median block se | ratio "
                "|\n|---|---|---|---|---|---|\n");
    for (const std::string& r : scatter_rows)
        std::printf("%s\n", r.c_str());
    std::printf("\nFalse positives: seed-difference fields (no mean flow)\n\n");
    std::printf(
        "| case | rule | disjoint pairs | a cell present (nominal 0.01) | not none (nominal "
        "0.05) | all pairs: present | all pairs: not none | median max z / level |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (const Rule* r : rules) {
        nulls("deep bed", deep, *r);
        nulls("shallow bed", shallow, *r);
    }
    std::printf("\nPooled variance per run: measured correlations of neighbouring variances\n\n");
    std::printf("| case | run | r_x | r_y | k_eff | dof |\n|---|---|---|---|---|---|\n");
    for (const auto* set : {&deep, &shallow}) {
        int k = 0;
        for (const TopologyInput& in : set->now) {
            const Topology t = classify_topology(in, after.spec);
            std::printf("| %s | %d | %.2f | %.2f | %.2f | %.1f |\n",
                        set == &deep ? "deep" : "shallow", k++, t.pool_rx, t.pool_ry, t.pool_k_eff,
                        t.dof);
        }
    }
    return 0;
}
