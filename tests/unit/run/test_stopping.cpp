// Sequential stopping of the averaging (engine/run/stopping.hpp): the error rate of the sign
// rule measured on synthetic block-mean series, against the bound it is built for; its power;
// the bias of the se rule; the threshold against tabulated t quantiles; and the scene keys'
// validation.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/run/simulation.hpp"
#include "engine/run/stopping.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/source_error.hpp"

using namespace gs::engine;
using Catch::Contains;

namespace {

namespace fs = std::filesystem;

/// A folder of its own, emptied and removed at the end.
class Scratch {
  public:
    Scratch() {
        std::string pattern = (fs::temp_directory_path() / "gs_stop_XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

/// The small scene, 1 + 8 cycles, blocks of one cycle, with the stop rule given.
Scene short_scene(StopRule rule, double se, double alpha) {
    Scene s = load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 8;
    s.output.block_cycles = 1;
    s.schedule.stop.rule = rule;
    s.schedule.stop.x_min = 2;
    s.schedule.stop.x_max = 8;
    s.schedule.stop.y_min = 2;
    s.schedule.stop.y_max = 20;
    s.schedule.stop.se = se;
    s.schedule.stop.alpha = alpha;
    s.schedule.stop.min_cycles = 3;
    return s;
}

struct Outcome {
    double decided = 0; // fraction of series the rule stopped (a decision)
    double wrong = 0;   // fraction stopped with the sign opposite to mu (mu = 0: any decision)
    double mean_blocks = 0;
    double mean_at_stop = 0; // mean of the kept estimates (stopped or not)
};

/// `n` series of block means b_k = mu + e_k, e an AR(1) process with coefficient phi and unit
/// stationary variance, looked at after every block from min_blocks to max_blocks.
Outcome simulate(StopRule rule, double target_se, double alpha, double mu, double phi, int n,
                 int min_blocks, int max_blocks, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> z(0.0, 1.0);
    const double innov = std::sqrt(1 - phi * phi);
    Outcome o;
    for (int i = 0; i < n; ++i) {
        AveragingStop st(rule, target_se, alpha, min_blocks, max_blocks);
        std::vector<double> b;
        double e = z(rng);
        bool stopped = false;
        for (int k = 1; k <= max_blocks; ++k) {
            if (k > 1) e = phi * e + innov * z(rng);
            b.push_back(mu + e);
            std::string why;
            if (st.decide(b, why)) {
                stopped = true;
                break;
            }
        }
        o.mean_blocks += static_cast<double>(b.size());
        o.mean_at_stop += st.mean();
        if (stopped) {
            o.decided += 1;
            if (mu == 0 || (st.mean() > 0) != (mu > 0)) o.wrong += 1;
        }
    }
    o.decided /= n;
    o.wrong /= n;
    o.mean_blocks /= n;
    o.mean_at_stop /= n;
    return o;
}

} // namespace

TEST_CASE("stopping: the sign threshold is the t quantile at alpha / (2 looks)", "[stopping]") {
    // Student t upper quantiles (tables): t_4(0.975) = 2.776, t_9(0.995) = 3.250,
    // t_19(0.9995) = 3.883.
    CHECK(sign_threshold(0.05, 1, 4) == Approx(2.776).margin(1e-3));
    CHECK(sign_threshold(0.05, 5, 9) == Approx(3.250).margin(1e-3));
    CHECK(sign_threshold(0.01, 10, 19) == Approx(3.883).margin(1e-3));
}

TEST_CASE("stopping: the sign rule's error rate at zero mean is at most alpha", "[stopping]") {
    // Independent normal block means at mu = 0 (the worst case: every decision is an error). The
    // Bonferroni bound over the L = 16 looks gives P(any decision) <= alpha exactly for each look
    // being a t test; the looks are positively correlated, so the rate is below alpha. N = 20000
    // series: the binomial standard error of a rate p is sqrt(p (1 - p) / N) <= 0.0016 at
    // p = 0.05, so alpha + 4 se is a bound a correct rule exceeds with probability 3e-5.
    const int n = 20000;
    const Outcome o = simulate(StopRule::sign, 0, 0.05, 0.0, 0.0, n, 5, 20, 1);
    const double se = std::sqrt(0.05 * 0.95 / n);
    CHECK(o.wrong <= 0.05 + 4 * se);
    // The rule is not vacuous: a single look (min = max) at 20 blocks decides at rate alpha
    // exactly (t test), so 0.05 +- 4 se.
    const Outcome one = simulate(StopRule::sign, 0, 0.05, 0.0, 0.0, n, 20, 20, 2);
    CHECK(one.decided == Approx(0.05).margin(4 * se));
    // Positively correlated block means (AR(1), phi = 0.3) understate the se by
    // sqrt((1 - phi) / (1 + phi)) = 0.73 for long series, so the rate exceeds alpha: measured
    // (docs/studies.md quotes it), and bounded here by the single-look rate of a t test whose
    // threshold is 0.73 of the nominal, P(|t_19| > 0.73 x 3.60) = 0.016 per look, x 16 looks.
    const Outcome ar = simulate(StopRule::sign, 0, 0.05, 0.0, 0.3, n, 5, 20, 3);
    WARN("sign rule, alpha 0.05, looks at 5..20 blocks, mu = 0: error rate "
         << o.wrong << " (independent blocks), " << ar.wrong << " (AR(1), phi = 0.3)");
    CHECK(ar.wrong > o.wrong);
    CHECK(ar.wrong <= 16 * 0.016);
}

TEST_CASE("stopping: the sign rule decides a clear sign early and rarely wrongly", "[stopping]") {
    // mu = 1 sd of a block mean: the t statistic after k blocks is about sqrt(k), above the
    // threshold (3.6-4.6 for 5-20 blocks, L = 16, alpha = 0.05) from k ~ 20: most series decide,
    // a wrong sign needs |t| > 3.6 against the true sign, probability < alpha / 2.
    const int n = 4000;
    const Outcome o = simulate(StopRule::sign, 0, 0.05, 1.0, 0.0, n, 5, 20, 4);
    CHECK(o.decided > 0.5);
    CHECK(o.wrong <= 0.025);
    // mu = 3 sd: by 10 blocks the t statistic is about 9.5 against a threshold t_9(1 - 0.05 /
    // 32) = 4.0, so nearly every series has decided (P > 0.99); blocks used on average
    // <= 10 + 10 x 0.01.
    const Outcome big = simulate(StopRule::sign, 0, 0.05, 3.0, 0.0, n, 5, 20, 5);
    CHECK(big.decided > 0.99);
    CHECK(big.mean_blocks < 10.5);
}

TEST_CASE("stopping: the se rule stops at the target and keeps the mean unbiased", "[stopping]") {
    // Block sd 1, target se 0.3: sd / sqrt(k) < 0.3 from k = 12 on average. The stop depends on
    // the sample sds only, which reflecting every block mean about mu (b -> 2 mu - b) leaves
    // unchanged while it reflects the kept mean: for a symmetric distribution the kept mean is
    // unbiased. Checked within 4 standard errors of the mean over N series (one series' kept
    // mean has sd <= 1 / sqrt(5), at least 5 blocks).
    const int n = 20000;
    const Outcome o = simulate(StopRule::se, 0.3, 0, 0.7, 0.0, n, 5, 40, 6);
    CHECK(o.mean_at_stop == Approx(0.7).margin(4 / std::sqrt(5.0 * n)));
    CHECK(o.mean_blocks > 5);
    CHECK(o.mean_blocks < 20);
}

TEST_CASE("stopping: schedule.stop keys are checked", "[stopping][scene]") {
    // The tiny test scene (30 cm box, output.block_cycles 2) without its schedule block.
    std::string base;
    {
        std::ifstream in(std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/tiny_scene.yaml");
        bool skip = false;
        for (std::string line; std::getline(in, line);) {
            if (!line.empty() && line[0] != ' ' && line[0] != '#')
                skip = line.rfind("schedule:", 0) == 0;
            if (!skip) base += line + "\n";
        }
    }
    auto err = [&](const std::string& schedule) {
        try {
            parse_scene(base + schedule, "s.yaml");
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    const std::string ok = "schedule: {transient_cycles: 1, averaged_cycles: 50, stop: {rule: "
                           "sign, x_min: 2, x_max: 4, y_min: 2, y_max: 30, min_cycles: 20}}\n";
    CHECK(err(ok) == "(no error)");
    CHECK_THAT(err("schedule: {transient_cycles: 1, averaged_cycles: 50, stop: {rule: sign, "
                   "x_min: 2, x_max: 20, y_min: 2, y_max: 30}}\n"),
               Contains("schedule.stop.x_max") && Contains("container.width / 2"));
    CHECK_THAT(err("schedule: {transient_cycles: 1, averaged_cycles: 50, stop: {rule: sign, "
                   "x_min: 2, x_max: 4, y_min: 2, y_max: 1}}\n"),
               Contains("schedule.stop.y_max"));
    CHECK_THAT(err("schedule: {transient_cycles: 1, averaged_cycles: 50, stop: {rule: sign, "
                   "x_min: 2, x_max: 4, y_min: 2, y_max: 30, min_cycles: 60}}\n"),
               Contains("schedule.stop.min_cycles"));
    CHECK_THAT(err("schedule: {transient_cycles: 1, averaged_cycles: 3, stop: {rule: se, "
                   "x_min: 2, x_max: 4, y_min: 2, y_max: 30, min_cycles: 2}}\n"),
               Contains("at least two blocks"));
    CHECK_THAT(err("schedule: {transient_cycles: 1, averaged_cycles: 50, stop: {rule: maybe}}\n"),
               Contains("schedule.stop.rule"));
    CHECK_THAT(err("schedule: {transient_cycles: 1, averaged_cycles: 50, checkpoint_every: 10, "
                   "stop: {rule: sign, x_min: 2, x_max: 4, y_min: 2, y_max: 30, min_cycles: "
                   "20}}\n"),
               Contains("schedule.checkpoint_every") && Contains("0 while schedule.stop.rule"));
    // Without a rule the keys change nothing, and a scene without them has no stop in its
    // canonical text (so its seeds and ids are those it had before the keys existed).
    const Scene s =
        parse_scene(base + "schedule: {transient_cycles: 1, averaged_cycles: 50}\n", "s.yaml");
    CHECK(to_canonical_yaml(s).find("stop") == std::string::npos);
}

TEST_CASE("stopping: a run stops at the first look the rule accepts and records why",
          "[stopping][run]") {
    namespace L = gs::engine::layout;
    using gs::engine::io::RunFileReader;
    Scratch dir;
    RunOptions o;
    // Rule se with a target no standard error misses: stops at the first look, 3 blocks.
    o.out_file = (dir.path() / "se.h5").string();
    run_scene(short_scene(StopRule::se, 1e6, 0.01), o);
    {
        const RunFileReader r(o.out_file);
        CHECK(r.attr_int(L::kDisplacement, kAveragingCycles) == 3);
        CHECK_THAT(r.attr_string(L::kDisplacement, kAveragingStop), Contains("se: standard error"));
        const int spc = short_scene(StopRule::se, 1e6, 0.01).schedule.snapshots_per_cycle;
        CHECK(r.attr_int(L::kDisplacement, L::kFieldIntervals) == 3 * spc);
        const std::vector<double> b = r.attr_doubles(L::kDisplacement, kAveragingBlocks);
        const std::vector<double> ind = r.attr_doubles(L::kDisplacement, kAveragingIndicator);
        REQUIRE(b.size() == 3);
        REQUIRE(ind.size() == 3);
        CHECK(ind[0] == Approx((b[0] + b[1] + b[2]) / 3).epsilon(1e-12));
        CHECK(ind[2] == 3);
    }
    // Rule se with a target below any standard error of real block means: runs to the end.
    o.out_file = (dir.path() / "max.h5").string();
    run_scene(short_scene(StopRule::se, 1e-300, 0.01), o);
    {
        const RunFileReader r(o.out_file);
        CHECK(r.attr_int(L::kDisplacement, kAveragingCycles) == 8);
        CHECK_THAT(r.attr_string(L::kDisplacement, kAveragingStop), Contains("max:"));
        CHECK(r.attr_doubles(L::kDisplacement, kAveragingBlocks).size() == 8);
    }
    // No rule: none of the attributes (the fixed schedule's file).
    o.out_file = (dir.path() / "none.h5").string();
    run_scene(short_scene(StopRule::none, 0.01, 0.01), o);
    {
        const RunFileReader r(o.out_file);
        CHECK_FALSE(r.has_attr(L::kDisplacement, kAveragingStop));
        CHECK_FALSE(r.has_attr(L::kDisplacement, kAveragingCycles));
    }
}
