// Refinement of a boundary (study/sweep/refine.hpp, study/exec/refine_rounds.hpp): the refine
// block's reading and its messages; refined points are points of the finer grid, with the
// finer grid's values, seeds and ids; the planner bisects exactly the brackets of differing
// classes, widest first within the budget, converges to brackets no wider than the target that
// contain the boundary, and stops on a budget or an undecided midpoint; the replay from an empty
// folder is round 0 running. The top-up (refine.replicas): its block key's errors, the planner's
// budget accounting, and a replay over fake run files whose added replicas have the ids and
// seeds of a grid with more replicas, numbered after the earlier rounds' runs.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "study/exec/refine_rounds.hpp"
#include "study/sweep/refine.hpp"
#include "study/sweep/sweep.hpp"

using namespace gs::study;
using Catch::Contains;

namespace {

const std::string data = std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/";

/// A response for these tests (it never reads the run files).
void register_test_response() {
    register_response({"test_sign",
                       "test: always +",
                       [](const std::vector<std::string>&, const Sweep&) { return "+"; },
                       {}});
}

std::string sweep_text(const std::string& body) {
    return "name: t\nscene: tiny_scene.yaml\nseed: 11\nreplicas: 2\n" + body;
}

Sweep parse(const std::string& body) {
    register_test_response();
    return parse_sweep(sweep_text(body), data + "mem.yaml");
}

std::string error_of(const std::string& body) {
    try {
        parse(body);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

const std::string kGood = "vary:\n"                                           // 5
                          "  material.gamma_n: {logspace: [100, 10000, 5]}\n" // 6
                          "refine:\n"                                         // 7
                          "  axis: material.gamma_n\n"                        // 8
                          "  response: test_sign\n"                           // 9
                          "  width: 0.2\n"                                    // 10
                          "  max_runs: 40\n";                                 // 11

/// The classes of a boundary at ln x = b (x below: "+", above: "-").
std::string threshold_class(const Axis& a, std::size_t count, const GridPoint& p, double b) {
    return std::log(grid_point_value(a, count, p)) < b ? "+" : "-";
}

} // namespace

TEST_CASE("refine block: read, with its axis spacing", "[study][refine]") {
    const Sweep s = parse(kGood);
    REQUIRE(s.refine);
    CHECK(s.refine->axis == "material.gamma_n");
    CHECK(s.refine->response == "test_sign");
    CHECK(s.refine->width == 0.2);
    CHECK(s.refine->max_runs == 40);
    CHECK(s.refine->width_line == 10);
    const Axis& a = s.groups.front().axes.front();
    CHECK(a.form == AxisForm::logspace);
    CHECK(a.first == 100);
    CHECK(a.last == 10000);
}

TEST_CASE("refine block: bad input names the file, line and key", "[study][refine]") {
    const std::string vary = "vary:\n  material.gamma_n: {logspace: [100, 10000, 5]}\n";
    CHECK_THAT(error_of(vary + "refine: 3\n"), Contains("mem.yaml:7") && Contains("key 'refine'"));
    CHECK_THAT(error_of(vary + "refine:\n  axis: material.gamma_n\n  response: test_sign\n"
                               "  width: 0.2\n  max_runs: 40\n  widht: 1\n"),
               Contains("mem.yaml:12") && Contains("unknown key 'widht'"));
    CHECK_THAT(error_of(vary + "refine:\n  axis: material.gamma_n\n  response: test_sign\n"
                               "  width: 0.2\n"),
               Contains("missing required key 'max_runs'"));
    CHECK_THAT(error_of(vary + "refine:\n  axis: material.mu\n  response: test_sign\n"
                               "  width: 0.2\n  max_runs: 40\n"),
               Contains("mem.yaml:8") && Contains("'material.mu' is not an axis of 'vary'"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: [100, 1000]\nrefine:\n"
                        "  axis: material.gamma_n\n  response: test_sign\n  width: 0.2\n"
                        "  max_runs: 40\n"),
               Contains("mem.yaml:8") && Contains("is a list of values"));
    CHECK_THAT(error_of(vary + "refine:\n  axis: material.gamma_n\n  response: nope\n"
                               "  width: 0.2\n  max_runs: 40\n"),
               Contains("mem.yaml:9") && Contains("unknown response 'nope'") &&
                   Contains("test_sign"));
    CHECK_THAT(error_of(vary + "refine:\n  axis: material.gamma_n\n  response: test_sign\n"
                               "  width: 0\n  max_runs: 40\n"),
               Contains("mem.yaml:10") && Contains("expected a number > 0") &&
                   Contains("in ln of"));
    CHECK_THAT(error_of(vary + "refine:\n  axis: material.gamma_n\n  response: test_sign\n"
                               "  width: 0.2\n  max_runs: 9\n"),
               Contains("mem.yaml:11") && Contains(">= the initial grid's 10 runs"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {logspace: [100, 10000, 5]}\n"
                        "  material.mu: [0.3, 0.5]\nrefine:\n  axis: material.gamma_n\n"
                        "  response: test_sign\n  width: 0.2\n  max_runs: 40\n"),
               Contains("mem.yaml:8") && Contains("only varied key is its axis"));
}

TEST_CASE("refined points are points of the finer grid: same values, seeds and ids",
          "[study][refine]") {
    const Sweep coarse = parse(kGood);
    const Axis& a = coarse.groups.front().axes.front();
    // Depth 2 of a 5-point grid is the 17-point grid.
    const Sweep fine = parse("vary:\n  material.gamma_n: {logspace: [100, 10000, 17]}\n");
    const std::vector<RunSpec> fr = expand(fine);
    for (std::uint64_t j = 0; j < 17; ++j) {
        GridPoint g{j, 2};
        while (g.depth > 0 && g.index % 2 == 0) {
            g.index /= 2;
            --g.depth;
        }
        CHECK(gs::text::format_display(grid_point_value(a, 5, g)) ==
              fine.groups.front().axes.front().values[j].text);
    }
    // A sweep whose axis lists refined points (as the replay builds it) has the fine grid's runs.
    Sweep s2 = coarse;
    s2.refine.reset();
    s2.groups.front().axes.front().values = {
        {gs::text::format_display(grid_point_value(a, 5, {3, 2})), false},
        {gs::text::format_display(grid_point_value(a, 5, {1, 1})), false}};
    const std::vector<RunSpec> rr = expand(s2);
    REQUIRE(rr.size() == 4);
    CHECK(rr[0].id == fr[3 * 2].id);
    CHECK(rr[0].seed == fr[3 * 2].seed);
    CHECK(rr[1].id == fr[3 * 2 + 1].id);
    CHECK(rr[2].id == fr[2 * 2].id);
    CHECK(rr[3].seed == fr[2 * 2 + 1].seed);
    // Midpoints, widths.
    CHECK(grid_midpoint({1, 0}, {2, 0}) == GridPoint{3, 1});
    CHECK(grid_midpoint({3, 1}, {2, 0}) == GridPoint{7, 2});
    CHECK(grid_midpoint({1, 1}, {1, 0}) == GridPoint{3, 2});
    // ln(10000 / 100) / 4 intervals.
    CHECK(bracket_width(a, 5, {1, 0}, {2, 0}) == Approx(std::log(100.0) / 4).epsilon(1e-12));
}

TEST_CASE("planner: bisects differing neighbours until every bracket is narrow enough",
          "[study][refine]") {
    const Sweep s = parse(kGood);
    const Axis& a = s.groups.front().axes.front();
    const double ln_lo = std::log(100.0), ln_hi = std::log(10000.0);
    for (const double b : {std::log(350.0), std::log(2000.0), std::log(9000.0)}) {
        std::vector<ClassedPoint> pts;
        for (std::uint64_t i = 0; i < 5; ++i)
            pts.push_back({{i, 0}, threshold_class(a, 5, {i, 0}, b)});
        int rounds = 0;
        for (;;) {
            const RoundPlan plan = plan_round(a, 5, pts, 0.2, pts.size() * 2, 2, 1000);
            // One boundary: one bracket of differing classes, which contains b.
            REQUIRE(plan.all.size() == 1);
            const double lo = std::log(grid_point_value(a, 5, plan.all[0].lo));
            const double hi = std::log(grid_point_value(a, 5, plan.all[0].hi));
            CHECK(lo < b);
            CHECK(hi >= b);
            if (plan.add.empty()) {
                CHECK(plan.all[0].width <= 0.2);
                CHECK(plan.kept_out == 0);
                break;
            }
            REQUIRE(plan.add.size() == 1);
            CHECK(plan.all[0].width > 0.2);
            pts.push_back({plan.add[0], threshold_class(a, 5, plan.add[0], b)});
            ++rounds;
        }
        // Halving (ln_hi - ln_lo) / 4 = 1.151 until <= 0.2: 1.151 / 2^k <= 0.2 at k = 3.
        CHECK(rounds == static_cast<int>(std::ceil(std::log2((ln_hi - ln_lo) / 4 / 0.2))));
    }
}

TEST_CASE("planner: widest first within the budget, undecided points skipped", "[study][refine]") {
    const Sweep s = parse(kGood);
    const Axis& a = s.groups.front().axes.front();
    // Classes + - - + + over the 5 points, and a refined point between 3 and 4 with class "-":
    // brackets [0, 1] (width 1.15), [2, 3] (1.15), [(7, 1), 4] (0.58).
    std::vector<ClassedPoint> pts = {{{0, 0}, "+"}, {{1, 0}, "-"}, {{2, 0}, "-"},
                                     {{3, 0}, "+"}, {{4, 0}, "+"}, {{7, 1}, "-"}};
    RoundPlan p = plan_round(a, 5, pts, 0.2, 12, 2, 1000);
    REQUIRE(p.all.size() == 4);
    REQUIRE(p.add.size() == 4);
    // Budget for two more points (4 runs): the two widest, [0, 1] and [2, 3] (equal widths in axis
    // order), then [3, (7, 1)] (0.58) which equals [(7, 1), 4].
    p = plan_round(a, 5, pts, 0.2, 12, 2, 16);
    REQUIRE(p.add.size() == 2);
    CHECK(p.add[0] == GridPoint{1, 1});
    CHECK(p.add[1] == GridPoint{5, 1});
    CHECK(p.kept_out == 2);
    // No budget left: nothing added, budget reported.
    p = plan_round(a, 5, pts, 0.2, 12, 2, 13);
    CHECK(p.add.empty());
    CHECK(p.kept_out == 4);
    // An undecided point is not a bracket end: + "" - is one bracket [0, 2]...
    pts = {{{0, 0}, "+"}, {{1, 0}, ""}, {{2, 0}, "-"}, {{3, 0}, "-"}, {{4, 0}, "-"}};
    p = plan_round(a, 5, pts, 0.2, 10, 2, 1000);
    REQUIRE(p.all.size() == 1);
    CHECK(p.all[0].lo == GridPoint{0, 0});
    CHECK(p.all[0].hi == GridPoint{2, 0});
    // ... whose midpoint is the undecided point itself: not proposed again.
    CHECK(p.add.empty());
    CHECK(p.stuck == 1);
    // Equal classes everywhere: nothing to do.
    pts = {{{0, 0}, "+"}, {{1, 0}, "+"}, {{2, 0}, "+"}, {{3, 0}, "+"}, {{4, 0}, "+"}};
    p = plan_round(a, 5, pts, 0.2, 10, 2, 1000);
    CHECK(p.all.empty());
    CHECK(p.add.empty());
    CHECK(p.kept_out == 0);
}

TEST_CASE("replay: an empty folder is round 0, running", "[study][refine]") {
    const Sweep s = parse(kGood);
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "gs_test_refine_replay";
    std::filesystem::remove_all(dir);
    const RefineRounds r = replay_refinement(s, ResultsDir(dir.string()));
    CHECK(r.state == "running");
    CHECK(r.rounds == 1);
    CHECK(r.points.size() == 5);
    CHECK(r.expansion.runs.size() == 10);
    CHECK_FALSE(r.finished());
    CHECK_THAT(refine_csv(s, r), Contains("round,value,depth,index,class,runs,done,failed\n"
                                          "0,100,0,0,,2,0,0\n"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("refine replicas: read, and bad values name the file, line and key", "[study][refine]") {
    const Sweep s = parse(kGood + "  replicas: 5\n");
    REQUIRE(s.refine);
    CHECK(s.refine->replicas == 5);
    CHECK(s.refine->replicas_line == 12);
    CHECK(parse(kGood).refine->replicas == 0);
    // The sweep has 2 replicas: a top-up to 2 or fewer adds nothing.
    CHECK_THAT(error_of(kGood + "  replicas: 2\n"),
               Contains("mem.yaml:12") && Contains("refine key 'replicas'") &&
                   Contains("expected an integer > the sweep's 2 replicas"));
    CHECK_THAT(error_of(kGood + "  replicas: 3.5\n"),
               Contains("mem.yaml:12") && Contains("refine key 'replicas'"));
    CHECK_THAT(error_of(kGood + "  replicas: many\n"),
               Contains("mem.yaml:12") && Contains("got 'many'"));
    // 10 grid runs and max_runs 11: not even one point can be topped up from 2 to 4 replicas.
    const std::string tight = "vary:\n  material.gamma_n: {logspace: [100, 10000, 5]}\n"
                              "refine:\n  axis: material.gamma_n\n  response: test_sign\n"
                              "  width: 0.2\n  max_runs: 11\n  replicas: 4\n";
    CHECK_THAT(error_of(tight), Contains("mem.yaml:12") && Contains("needs max_runs >= 12") &&
                                    Contains("line 11: 11"));
}

TEST_CASE("top-up planner: undecided ends of the widest brackets first, within the budget",
          "[study][refine]") {
    const Sweep s = parse(kGood);
    const Axis& a = s.groups.front().axes.front();
    // Brackets [0, 1] (width 1.15) and [(3, 1), 2] (0.58): ends 0 and 1 undecided, (3, 1) and 2
    // undecided, 2 replicas each, target 5 (3 more runs each).
    const std::vector<Bracket> br = {{{0, 0}, {1, 0}, bracket_width(a, 5, {0, 0}, {1, 0})},
                                     {{3, 1}, {2, 0}, bracket_width(a, 5, {3, 1}, {2, 0})}};
    std::vector<EndState> ends = {
        {{0, 0}, 2, false}, {{1, 0}, 2, false}, {{3, 1}, 2, false}, {{2, 0}, 2, false}};
    TopUpPlan t = plan_topup(br, ends, 5, 20, 1000);
    CHECK(t.add.size() == 4);
    CHECK(t.runs == 12);
    CHECK(t.kept_out == 0);
    // Budget for 7 more runs: the widest bracket's two ends (6 runs), the rest left out.
    t = plan_topup(br, ends, 5, 20, 27);
    REQUIRE(t.add.size() == 2);
    CHECK(t.add[0] == GridPoint{0, 0});
    CHECK(t.add[1] == GridPoint{1, 0});
    CHECK(t.runs == 6);
    CHECK(t.kept_out == 2);
    // Decided ends and ends already at the target are not topped up; a shared end counts once.
    ends = {{{0, 0}, 2, true}, {{1, 0}, 5, false}, {{3, 1}, 2, false}, {{2, 0}, 2, true}};
    t = plan_topup(br, ends, 5, 20, 1000);
    REQUIRE(t.add.size() == 1);
    CHECK(t.add[0] == GridPoint{3, 1});
    const std::vector<Bracket> shared = {{{0, 0}, {1, 0}, 1.15}, {{1, 0}, {2, 0}, 1.15}};
    ends = {{{0, 0}, 2, true}, {{1, 0}, 2, false}, {{2, 0}, 2, true}};
    t = plan_topup(shared, ends, 5, 20, 1000);
    CHECK(t.add.size() == 1);
    CHECK(t.runs == 3);
}

namespace {

/// A fake complete run file with one value (the probe's done state needs only the marker).
void write_fake_run(const ResultsDir& dir, const RunSpec& run, double value) {
    std::filesystem::create_directories(dir.run_dir(run.id));
    gs::engine::io::RunFileWriter w(dir.run_file(run.id));
    w.create_group(gs::engine::layout::kProvenance);
    w.attr(gs::engine::layout::kProvenance, gs::engine::layout::kComplete, std::int64_t{1});
    w.attr(gs::engine::layout::kProvenance, "test_value", value);
    w.commit();
}

std::vector<double> fake_values(const std::vector<std::string>& files) {
    std::vector<double> v;
    for (const std::string& f : files)
        v.push_back(gs::engine::io::RunFileReader(f).attr_double(gs::engine::layout::kProvenance,
                                                                 "test_value"));
    return v;
}

/// Replays, writes the runs the replay asks for (value ln 1000 - ln g, plus `noise` of the
/// replica), until the refinement ends.
RefineRounds run_fake(const Sweep& s, const ResultsDir& dir,
                      const std::function<double(int)>& noise) {
    for (int pass = 0; pass < 40; ++pass) {
        const RefineRounds r = replay_refinement(s, dir);
        if (r.finished()) return r;
        for (const RunSpec& run : r.expansion.runs)
            if (dir.probe(run.id).state != RunState::done)
                write_fake_run(dir, run,
                               std::log(1000.0) - std::log(run.scene.material.gamma_n) +
                                   noise(run.replica));
    }
    FAIL("the refinement did not end in 40 passes");
    return {};
}

} // namespace

TEST_CASE("replay with refine replicas: the bracket ends get the runs of a grid with more "
          "replicas, after the earlier rounds",
          "[study][refine]") {
    // Sign of the seed mean; decided when |mean| > 0.15 (a stand-in for the t-test).
    register_response({"test_value", "test: sign of the fake runs' value",
                       [](const std::vector<std::string>& f, const Sweep&) {
                           double m = 0;
                           for (double x : fake_values(f))
                               m += x / static_cast<double>(f.size());
                           return sign_class(m);
                       },
                       [](const std::vector<std::string>& f, const Sweep&) {
                           double m = 0;
                           for (double x : fake_values(f))
                               m += x / static_cast<double>(f.size());
                           return std::abs(m) > 0.15;
                       }});
    const std::string body = "vary:\n  material.gamma_n: {logspace: [100, 10000, 5]}\n"
                             "refine:\n  axis: material.gamma_n\n  response: test_value\n"
                             "  width: 0.3\n  max_runs: 40\n  replicas: 4\n";
    const Sweep s = parse(body);
    const std::filesystem::path root =
        std::filesystem::temp_directory_path() / "gs_test_refine_topup";
    std::filesystem::remove_all(root);
    const ResultsDir dir(root.string());
    // Replicas 0, 1 read +0.1 (pulling the mean up), 2, 3 read -0.1: with 2 replicas the point
    // at 1000 (value 0) is "+" and undecided, with 4 its mean is 0 ("0").
    const RefineRounds r = run_fake(s, dir, [](int rep) { return rep < 2 ? 0.1 : -0.1; });
    // Bisection from [100, 10000, 5] (1.15 in ln) towards 1000 + 0.1 (ln 1000 exactly is a
    // grid point, 2 of the grid): [1000, 3162] is a bracket of + and - from round 0 and is
    // bisected to <= 0.3: 0.576, 0.288 (2 rounds); then its undecided ends are topped up.
    CHECK(r.state == "converged");
    CHECK_THAT(r.detail, Contains("topped up to 4 replicas"));
    REQUIRE(r.topped_up >= 1);
    std::size_t topped = 0;
    for (const RefinedPoint& p : r.points) {
        CHECK(p.runs == static_cast<std::size_t>(p.replicas));
        CHECK(p.done == p.runs);
        if (p.topup_round >= 0) {
            ++topped;
            CHECK(p.replicas == 4);
            CHECK(p.topup_round > p.round);
        } else {
            CHECK(p.replicas == 2);
        }
    }
    CHECK(topped == r.topped_up);
    CHECK(r.expansion.runs.size() <= 40);
    // Indices are positions, and each run is the run of its value in a 4-replica grid.
    std::size_t extra = 0;
    for (std::size_t i = 0; i < r.expansion.runs.size(); ++i) {
        const RunSpec& run = r.expansion.runs[i];
        CHECK(run.index == i);
        CHECK(r.expansion.rows[i].run == i);
        Sweep g = s;
        g.refine.reset();
        g.replicas = 4;
        g.groups.front().axes.front().values = {{r.points[r.expansion.rows[i].point].text, false}};
        const std::vector<RunSpec> gr = expand(g);
        REQUIRE(run.replica < 4);
        CHECK(run.id == gr[static_cast<std::size_t>(run.replica)].id);
        CHECK(run.seed == gr[static_cast<std::size_t>(run.replica)].seed);
        if (run.replica >= 2) ++extra;
    }
    CHECK(extra == 2 * r.topped_up);
    // The runs of a top-up round come after every run of the rounds before it.
    for (std::size_t i = 1; i < r.expansion.runs.size(); ++i) {
        const RefinedPoint& a = r.points[r.expansion.rows[i - 1].point];
        const RefinedPoint& b = r.points[r.expansion.rows[i].point];
        const int ra = r.expansion.runs[i - 1].replica >= 2 ? a.topup_round : a.round;
        const int rb = r.expansion.runs[i].replica >= 2 ? b.topup_round : b.round;
        CHECK(ra <= rb);
    }
    const std::string csv = refine_csv(s, r);
    CHECK_THAT(csv, Contains("(bracket ends topped up to 4)") &&
                        Contains("round,value,depth,index,class,runs,done,failed,topup_round\n"));
    // A replay of the finished folder is the same refinement.
    CHECK(refine_csv(s, replay_refinement(s, dir)) == csv);
    std::filesystem::remove_all(root);

    // Step by step: bisection of [1000, 3162] at 1778 and 1333 (rounds 1, 2; 14 runs), then
    // 1000 (mean 0.1, undecided) is topped up (round 3) and reads 0, so [316, 1000] is a
    // bracket of + and 0, bisected at 562 and 750 (rounds 4, 5; 20 runs); 750 (0.39) and 1333
    // (-0.19) are decided.
    INFO(csv);
    CHECK(r.topped_up == 1);
    CHECK(r.rounds == 6);
    CHECK(r.expansion.runs.size() == 20);
    // The budget: 14 runs after bisection, and max_runs 15 leaves no room for a top-up to 4
    // replicas (2 more runs).
    const Sweep tight = parse("vary:\n  material.gamma_n: {logspace: [100, 10000, 5]}\n"
                              "refine:\n  axis: material.gamma_n\n  response: test_value\n"
                              "  width: 0.3\n  max_runs: 15\n  replicas: 4\n");
    std::filesystem::remove_all(root);
    const RefineRounds b =
        run_fake(tight, ResultsDir(root.string()), [](int rep) { return rep < 2 ? 0.1 : -0.1; });
    CHECK(b.expansion.runs.size() == 14);
    CHECK(b.state == "budget");
    CHECK_THAT(b.detail, Contains("1 undecided bracket ends not topped up"));
    CHECK(b.topped_up == 0);
    std::filesystem::remove_all(root);
}
