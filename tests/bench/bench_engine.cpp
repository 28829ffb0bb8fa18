// Hot-loop benchmarks on the shaken paper scene (studies/scenes/paper.yaml, or $GS_SCENE): the
// force kernel for the paper law, the frictionless law and the Cundall-Strack law (same state,
// springs started at zero), a neighbour-list rebuild without and with the contact history, the
// rebuild test, and one time step for gear6 and verlet with and without the energy ledger
// (docs/model.md §1.3-1.5, §4). 5 interleaved repetitions each; a closing table gives medians and
// ratios against an in-run baseline.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/observe/field.hpp"
#include "engine/run/forces.hpp"
#include "engine/run/setup.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace fs = std::filesystem;
using namespace gs;
using namespace gs::engine;

namespace {
template <class Damping, class Tangential>
using Law = contact::ContactLaw<contact::Hertz, Damping, contact::ClampZero,
                                contact::TangentialChoice<Tangential>, contact::NoRolling>;
using ViscoHW = Law<contact::Viscoelastic, contact::HaffWerner>;
using ViscoCS = Law<contact::Viscoelastic, contact::CundallStrack>;
using Visco = Law<contact::Viscoelastic, contact::NoTangential>;

/// The scene: $GS_SCENE, else studies/scenes/paper.yaml in the working directory or above it,
/// else the copy in the source tree this file was compiled from.
std::string scene_path() {
    if (const char* env = std::getenv("GS_SCENE"); env && *env) return env;
    const fs::path rel = fs::path("studies") / "scenes" / "paper.yaml";
    std::error_code ec;
    for (fs::path d = fs::current_path(ec); !ec && !d.empty(); d = d.parent_path()) {
        if (fs::exists(d / rel)) return (d / rel).string();
        if (d == d.root_path()) break;
    }
    const fs::path src = fs::path(__FILE__).parent_path().parent_path().parent_path() / rel;
    if (fs::exists(src)) return src.string();
    throw InputError("gs_bench: cannot find " + rel.string() +
                     " (set GS_SCENE, or run from inside the repository)");
}

/// A settled engine shaken for about one drive cycle, built once per process per integrator.
struct Fixture {
    Engine engine;
    long steps_per_cycle = 0;
};

const Fixture& fixture(IntegratorKind kind) {
    static std::map<IntegratorKind, std::unique_ptr<Fixture>> cache;
    auto& slot = cache[kind];
    if (!slot) {
        const auto t0 = std::chrono::steady_clock::now();
        Scene s = load_scene(scene_path());
        s.integrator.kind = kind;
        auto f = std::make_unique<Fixture>();
        f->engine = build_engine(s);
        settle_and_start_drive(f->engine, s);
        if (s.output.ledger) f->engine.reset_ledger();
        f->steps_per_cycle = resolve_timing(s).steps_per_cycle;
        f->engine.advance(f->steps_per_cycle);
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr,
                     "gs_bench: %s fixture from %s (%d particles, dt = %g s, settled + %ld "
                     "steps) in %.1f s\n",
                     f->engine.integrator_name(), s.source.c_str(), f->engine.sys.p.n,
                     f->engine.sys.dt, f->steps_per_cycle, secs);
        slot = std::move(f);
    }
    return *slot;
}

/// Pairs in the lists that touch (xi > 0) and all listed pairs, for the counters.
void pair_counters(benchmark::State& st, const Engine& e) {
    st.counters["pairs"] =
        static_cast<double>(e.sys.nl.grain_pairs().size() + e.sys.nl.wall_pairs().size());
    st.counters["contacts"] = static_cast<double>(e.count_contacts());
}

double stat_min(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
}
double stat_max(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

template <class Law>
void BM_ForceKernel(benchmark::State& st) {
    Engine e = fixture(IntegratorKind::gear6).engine;
    const double t = e.sys.time();
    e.sys.place_walls(t);
    for (auto _ : st) {
        compute_forces<Law, false>(e.sys, t);
        benchmark::DoNotOptimize(e.sys.p.fx.data());
        benchmark::ClobberMemory();
    }
    pair_counters(st, e);
}

/// The Cundall-Strack kernel on the Haff-Werner fixture's state: history on, lists rebuilt, the
/// springs advancing by dt at every evaluation (as in the time loop).
void BM_ForceKernelHistory(benchmark::State& st) {
    Engine e = fixture(IntegratorKind::gear6).engine;
    const double t = e.sys.time();
    e.sys.place_walls(t);
    e.sys.nl.set_history(contact::history_layout<ViscoCS>());
    e.sys.nl.build(e.sys.p, e.sys.drive.x(t));
    for (auto _ : st) {
        compute_forces<ViscoCS, false>(e.sys, t);
        benchmark::DoNotOptimize(e.sys.p.fx.data());
        benchmark::ClobberMemory();
    }
    pair_counters(st, e);
}

void BM_NeighborRebuild(benchmark::State& st, bool history) {
    Engine e = fixture(IntegratorKind::gear6).engine;
    const double xb = e.sys.drive.x(e.sys.time());
    e.sys.nl.set_history(history ? contact::history_layout<ViscoCS>() : contact::HistoryLayout{});
    if (history) { // touching pairs get a non-zero zeta, which every rebuild then carries
        e.sys.nl.build(e.sys.p, xb);
        compute_forces<ViscoCS, false>(e.sys, e.sys.time());
    }
    for (auto _ : st) {
        e.sys.nl.build(e.sys.p, xb);
        benchmark::ClobberMemory();
    }
    pair_counters(st, e);
}

void BM_NeedsRebuild(benchmark::State& st) {
    const Engine& e = fixture(IntegratorKind::gear6).engine;
    const double xb = e.sys.drive.x(e.sys.time());
    for (auto _ : st) {
        bool need = e.sys.nl.needs_rebuild(e.sys.p, xb);
        benchmark::DoNotOptimize(need);
    }
}

/// One Engine::advance(1) per iteration from the shaken state. Rebuilds happen when due, so the
/// time per step includes them at their natural rate (counter rebuilds_per_step).
void BM_Step(benchmark::State& st, IntegratorKind kind, bool ledger) {
    Engine e = fixture(kind).engine;
    e.set_ledger(ledger);
    const long b0 = e.rebuilds();
    try {
        for (auto _ : st)
            e.advance(1);
    } catch (const RunError& err) {
        st.SkipWithError(err.what());
        return;
    }
    st.counters["rebuilds_per_step"] = benchmark::Counter(static_cast<double>(e.rebuilds() - b0),
                                                          benchmark::Counter::kAvgIterations);
}

/// One DisplacementField::snapshot of the paper scene's grains (binning, face-flux walk, masses,
/// block bookkeeping), alternating between the shaken state and the state half a cycle later, so
/// that every call accumulates displacements of the size a run's snapshots see (2 per cycle),
/// without closing blocks (see below).
void BM_FieldSnapshot(benchmark::State& st) {
    const Fixture& fx = fixture(IntegratorKind::gear6);
    Engine a = fx.engine, b = fx.engine;
    b.advance(fx.steps_per_cycle / 2);
    const Scene s = load_scene(scene_path());
    // One block never closes here (closing one costs O(cells) once per block_cycles cycles and
    // stores the block means: unbounded storage over the benchmark's iterations).
    DisplacementField f;
    f.setup(s.container.width, s.output.field_height, s.output.field_cell, 1 << 30);
    bool odd = false;
    for (auto _ : st) {
        const Engine& e = odd ? b : a;
        f.snapshot(e.sys.p, e.sys.drive.x(e.sys.time()));
        odd = !odd;
    }
    benchmark::DoNotOptimize(f.intervals());
}

template <class B>
B* common(B* b) {
    return b->Unit(benchmark::kMicrosecond)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true)
        ->ComputeStatistics("min", stat_min)
        ->ComputeStatistics("max", stat_max);
}

/// Ratio table rows in registration order: name and the baseline it is divided by.
struct Row {
    std::string name, baseline;
};
std::vector<Row> rows;

void add(const std::string& name, const std::string& baseline, auto fn, auto... args) {
    common(benchmark::RegisterBenchmark(name.c_str(), fn, args...));
    rows.push_back({name, baseline});
}

// Baselines: the paper law's force pass for kernels and rebuilds; the `study bench`
// configuration of the paper scene (gear6, ledger on) for steps.
[[maybe_unused]] const bool registered = [] {
    const std::string force = "BM_ForceKernel/paper_ViscoHW";
    const std::string step = "BM_Step/gear6/ledger";
    add(force, force, BM_ForceKernel<ViscoHW>);
    add("BM_ForceKernel/frictionless_Visco", force, BM_ForceKernel<Visco>);
    add("BM_ForceKernel/cundall_strack_ViscoCS", force, BM_ForceKernelHistory);
    add("BM_NeighborRebuild", force, BM_NeighborRebuild, false);
    add("BM_NeighborRebuild/history", "BM_NeighborRebuild", BM_NeighborRebuild, true);
    add("BM_NeedsRebuild", force, BM_NeedsRebuild);
    add(step, step, BM_Step, IntegratorKind::gear6, true);
    add("BM_Step/gear6/no_ledger", step, BM_Step, IntegratorKind::gear6, false);
    add("BM_Step/verlet/ledger", step, BM_Step, IntegratorKind::verlet, true);
    add("BM_Step/verlet/no_ledger", step, BM_Step, IntegratorKind::verlet, false);
    add("BM_FieldSnapshot", step, BM_FieldSnapshot);
    return true;
}();

/// Passes everything to the display reporter and keeps the aggregates for the ratio table.
/// Ratios use CPU time, which time slices lost to other processes on a shared machine do not
/// inflate (both are single-threaded, so CPU time = real time on an idle machine).
class RatioReporter : public benchmark::BenchmarkReporter {
  public:
    explicit RatioReporter(benchmark::BenchmarkReporter* inner)
        : inner_(inner) {}
    bool ReportContext(const Context& c) override { return inner_->ReportContext(c); }
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& r : runs) {
            if (r.run_type != Run::RT_Aggregate || r.error_occurred) continue;
            // run_name.str() carries a "/repeats:5" suffix; the function name does not.
            Agg& a = agg_[r.run_name.function_name];
            if (r.aggregate_name == "median") {
                a.real = r.GetAdjustedRealTime();
                a.cpu = r.GetAdjustedCPUTime();
            }
            if (r.aggregate_name == "min") a.cpu_min = r.GetAdjustedCPUTime();
            if (r.aggregate_name == "max") a.cpu_max = r.GetAdjustedCPUTime();
        }
        inner_->ReportRuns(runs);
    }
    void Finalize() override {
        inner_->Finalize();
        std::printf(
            "\nus per iteration, 5 repetitions: median real, median / min / max CPU; ratio of "
            "CPU medians to the baseline\n");
        std::printf("%-34s %9s %9s %9s %9s  %s\n", "benchmark", "real", "cpu", "cpu min", "cpu max",
                    "ratio");
        for (const Row& r : rows) {
            const auto it = agg_.find(r.name);
            if (it == agg_.end()) continue;
            const Agg& a = it->second;
            std::printf("%-34s %9.3f %9.3f %9.3f %9.3f", r.name.c_str(), a.real, a.cpu, a.cpu_min,
                        a.cpu_max);
            if (const auto b = agg_.find(r.baseline); b != agg_.end())
                std::printf("  %.3f x %s", a.cpu / b->second.cpu, r.baseline.c_str());
            std::printf("\n");
        }
    }

  private:
    struct Agg {
        double real = 0, cpu = 0, cpu_min = 0, cpu_max = 0;
    };
    benchmark::BenchmarkReporter* inner_;
    std::map<std::string, Agg> agg_;
};

} // namespace

int main(int argc, char** argv) {
    // Interleave repetitions across benchmarks by default (noisy shared cores).
    std::vector<char*> args(argv, argv + argc);
    bool has_interleave = false;
    for (int k = 1; k < argc; ++k)
        has_interleave |=
            std::string(argv[k]).rfind("--benchmark_enable_random_interleaving", 0) == 0;
    static char interleave[] = "--benchmark_enable_random_interleaving=true";
    if (!has_interleave) args.push_back(interleave);
    int n = static_cast<int>(args.size());
    args.push_back(nullptr);
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
    try {
        std::unique_ptr<benchmark::BenchmarkReporter> display(
            benchmark::CreateDefaultDisplayReporter());
        RatioReporter rep(display.get());
        benchmark::RunSpecifiedBenchmarks(&rep);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "gs_bench: %s\n", e.what());
        return 1;
    }
    benchmark::Shutdown();
    return 0;
}
