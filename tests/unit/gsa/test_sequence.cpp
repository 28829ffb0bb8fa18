// Target sequences (analysis/gsa/sequence.hpp): the class distance on the ordinal regime scale,
// replica majorities, the grouping of design rows into sample points, the ranking, and the
// errors, on hand-made design and response tables whose scores are counted by hand.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "analysis/gsa/sequence.hpp"
#include "engine/core/errors.hpp"

using namespace gs::analysis::gsa;

namespace {

const std::string B = "bulk rolls only", C = "coexisting", S = "surface rolls only";

/// A design of two sample points (mu = 0.3 and 0.6) x gamma_n {1e4, 200, 50}, replicas 0 and 1
/// at gamma_n = 200 for the first point; ids "p<point>g<gamma>r<replica>".
Table design() {
    Table d;
    d.header = {"id", "seed", "replica", "block", "material.gamma_n", "material.mu"};
    auto row = [&](const std::string& id, const std::string& g, const std::string& rep,
                   const std::string& mu) {
        d.rows.push_back({id, "1", rep, "", g, mu});
    };
    row("p1g1e4r0", "10000", "0", "0.3");
    row("p1g200r0", "200", "0", "0.3");
    row("p1g200r1", "200", "1", "0.3");
    row("p1g50r0", "50", "0", "0.3");
    row("p2g1e4r0", "10000", "0", "0.6");
    row("p2g200r0", "200", "0", "0.6");
    row("p2g50r0", "50", "0", "0.6");
    return d;
}

Table responses(const std::vector<std::pair<std::string, std::string>>& cls) {
    Table r;
    r.header = {"id", "uy_wall", "regime"};
    for (const auto& [id, c] : cls)
        r.rows.push_back({id, "0.1", c});
    return r;
}

SequenceSpec paper_like() {
    SequenceSpec s;
    s.axis = "material.gamma_n";
    s.values = {1e4, 200, 50};
    s.classes = {B, C, S};
    return s;
}

} // namespace

TEST_CASE("sequence: the class distance is the rank difference on bulk < coexisting < surface") {
    CHECK(class_distance(B, B) == 0);
    CHECK(class_distance(C, B) == 1);
    CHECK(class_distance(S, B) == 2);
    CHECK(class_distance(B, S) == 2);
    CHECK(class_distance("none", S) == 1);
    CHECK(class_distance("unclear", C) == 1);
    CHECK(class_distance("none", "none") == 0);
    CHECK(class_distance("", B) == 2); // no run
    CHECK(class_distance(B + " | " + C, C) == 1);
}

TEST_CASE("sequence: replicas give their majority class, ties name every tied class") {
    CHECK(majority_class({B, B, C}) == B);
    CHECK(majority_class({C, B}) == B + " | " + C);
    CHECK(majority_class({"", C}) == C);
    CHECK(majority_class({"", ""}).empty());
    CHECK(majority_class({}).empty());
}

TEST_CASE("sequence: points are scored and ranked against the target") {
    // Point 1: bulk at 1e4, replicas at 200 coexisting and bulk (a tie), surface at 50:
    //   distances 0 + 1 + 0 = 1, matches 2.
    // Point 2: bulk, coexisting, surface: the whole sequence, distance 0, matches 3.
    const Table r = responses({{"p1g1e4r0", B},
                               {"p1g200r0", C},
                               {"p1g200r1", B},
                               {"p1g50r0", S},
                               {"p2g1e4r0", B},
                               {"p2g200r0", C},
                               {"p2g50r0", S}});
    const SequenceResult res = score_sequences(design(), r, paper_like());
    REQUIRE(res.points.size() == 2);
    CHECK(res.key_columns == std::vector<std::string>{"material.mu"});
    CHECK(res.full_matches == 1);
    const SequencePoint& first = res.points[0];
    CHECK(first.point == 2);
    CHECK(first.key == std::vector<std::string>{"0.6"});
    CHECK(first.distance == 0);
    CHECK(first.matches == 3);
    const SequencePoint& second = res.points[1];
    CHECK(second.point == 1);
    CHECK(second.classes == std::vector<std::string>{B, B + " | " + C, S});
    CHECK(second.distance == 1);
    CHECK(second.matches == 2);
    CHECK(second.ids[1] == std::vector<std::string>{"p1g200r0", "p1g200r1"});

    const std::string csv = sequence_csv(res);
    CHECK(csv.rfind("rank,point,material.mu,class@10000,class@200,class@50,matches,distance,"
                    "missing,ids\n",
                    0) == 0);
    CHECK(csv.find("1,2,0.6,bulk rolls only,coexisting,surface rolls only,3,0,0,"
                   "p2g1e4r0;p2g200r0;p2g50r0\n") != std::string::npos);
    const std::string rep = sequence_report(res, 10);
    CHECK(rep.find("1 of 2 sample points show the whole sequence") != std::string::npos);
}

TEST_CASE("sequence: a failed run counts as missing, at the largest distance") {
    // Point 1's run at 50 has no class (failed): distance 2 there; point 2 has 'none' at 50
    // (distance 1) and surface rolls at 1e4 (distance 2).
    const Table r = responses({{"p1g1e4r0", B},
                               {"p1g200r0", C},
                               {"p1g200r1", C},
                               {"p1g50r0", ""},
                               {"p2g1e4r0", S},
                               {"p2g200r0", C},
                               {"p2g50r0", "none"}});
    const SequenceResult res = score_sequences(design(), r, paper_like());
    REQUIRE(res.points.size() == 2);
    CHECK(res.full_matches == 0);
    CHECK(res.points[0].point == 1);
    CHECK(res.points[0].distance == 2);
    CHECK(res.points[0].missing == 1);
    CHECK(res.points[0].matches == 2);
    CHECK(res.points[1].point == 2);
    CHECK(res.points[1].distance == 3);
    CHECK(res.points[1].matches == 1);
}

TEST_CASE("sequence: a point differing only in its seed or replica is one point") {
    Table d = design();
    d.rows.push_back({"p1g1e4r1", "2", "1", "", "1e4", "0.3"}); // 1e4 written otherwise
    const Table r = responses({{"p1g1e4r0", B}, {"p1g1e4r1", B}});
    const SequenceResult res = score_sequences(d, r, paper_like());
    REQUIRE(res.points.size() == 2);
    const SequencePoint& p1 = res.points[0].point == 1 ? res.points[0] : res.points[1];
    CHECK(p1.ids[0] == std::vector<std::string>{"p1g1e4r0", "p1g1e4r1"});
    CHECK(p1.classes[0] == B);
    CHECK(p1.missing == 2); // 200 and 50 have no class in this response table
}

TEST_CASE("sequence: bad specifications are errors naming what is wrong") {
    const Table r = responses({{"p1g1e4r0", B}});
    SequenceSpec s = paper_like();
    s.axis = "material.gamma_s";
    CHECK_THROWS_WITH(score_sequences(design(), r, s),
                      Catch::Contains("the design has no column 'material.gamma_s'"));
    s = paper_like();
    s.response = "regime_topology";
    CHECK_THROWS_WITH(score_sequences(design(), r, s),
                      Catch::Contains("the response table has no column 'regime_topology'"));
    s = paper_like();
    s.values = {1e4, 2000, 50};
    CHECK_THROWS_WITH(score_sequences(design(), r, s),
                      Catch::Contains("no design row has material.gamma_n = 2000"));
    s = paper_like();
    s.classes.pop_back();
    CHECK_THROWS_WITH(score_sequences(design(), r, s), Catch::Contains("3 values but 2 classes"));
    s = paper_like();
    s.values.clear();
    s.classes.clear();
    CHECK_THROWS_AS(score_sequences(design(), r, s), gs::InputError);
}
