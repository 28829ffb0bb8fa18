// The shared text utility (engine/text/): one number lexer for scene, sweep and analysis-option
// files (one sign at most, decimal only, finite), the number formats, dotted key paths and
// did-you-mean, the structured SourceError, and YAML loading with line-numbered syntax errors.

#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace gs::text;

TEST_CASE("text: numbers are decimal, finite, with one sign at most") {
    CHECK(parse_number("1000") == 1000.0);
    CHECK(parse_number("1e3") == 1000.0);
    CHECK(parse_number("1.0e-5") == 1.0e-5);
    CHECK(parse_number("+2.5") == 2.5);
    CHECK(parse_number("-.5") == -0.5);
    CHECK(parse_number("5.") == 5.0);
    CHECK(parse_number("1E+2") == 100.0);
    // -0 reads as +0: equal scenes print equal.
    REQUIRE(parse_number("-0"));
    CHECK_FALSE(std::signbit(*parse_number("-0")));
    // Two signs: the sweep reader once took "+-1" for -1 while the scene reader refused it.
    for (const char* bad :
         {"+-1",  "-+1",   "--1", "++1",  "",    "+",    "-",     ".",  "e5", "1e",  "1e+",
          "0x10", "1_000", "inf", "-inf", "nan", ".inf", "1e999", " 1", "1 ", "1,5", "one"}) {
        INFO(bad);
        CHECK_FALSE(parse_number(bad));
    }
}

TEST_CASE("text: integers as literals or integral numbers") {
    CHECK(parse_integer("150")->magnitude == 150);
    CHECK(parse_integer("1.5e2")->magnitude == 150);
    CHECK(parse_integer("-3")->negative);
    CHECK_FALSE(parse_integer("-0")->negative);
    CHECK(parse_integer("18446744073709551615")->magnitude == 18446744073709551615ULL);
    CHECK_FALSE(parse_integer("18446744073709551616")); // beyond 2^64 - 1
    CHECK_FALSE(parse_integer("2.5"));
    CHECK_FALSE(parse_integer("1e17")); // integral, but past 2^53 as a double
    CHECK_FALSE(parse_integer("+-1"));
    CHECK(parse_count("+7") == 7u);
    CHECK(parse_count("-0") == 0u);
    CHECK_FALSE(parse_count("-1"));
}

TEST_CASE("text: number formats") {
    CHECK(format_short(1000) == "1000");
    CHECK(format_short(0.1) == "0.1");
    CHECK(format_short(1e20) == "1e+20");
    CHECK(format_canonical(0.1) == "0.10000000000000001");
    CHECK(format_canonical(1000) == "1000");
    CHECK(format_display(0.0004) == "0.0004");
    CHECK(format_display(1e-5) == "1e-05");
    CHECK(format_display(60.1846146447) == "60.1846146447");
    CHECK(format_display(1e20) == "1e+20");
    CHECK(format_display(0) == "0");
}

TEST_CASE("text: %g with infinities signed and one spelling of NaN") {
    CHECK(format_significant(0.000123456, 3) == "0.000123");
    CHECK(format_significant(1234567.0, 3) == "1.23e+06");
    CHECK(format_significant(2.75e-4, 6) == "0.000275");
    CHECK(format_significant(0.1, 17) == "0.10000000000000001");
    CHECK(format_significant(-2.5, 9) == "-2.5");
    CHECK(format_significant(0, 6) == "0");
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(format_significant(inf, 3) == "inf");
    CHECK(format_significant(-inf, 3) == "-inf");
    // Either sign of NaN (0/0 on x86 sets the sign bit, which printf shows as "-nan").
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(format_significant(nan, 3) == "nan");
    CHECK(format_significant(std::copysign(nan, -1.0), 3) == "nan");
    CHECK(format_significant(-nan, 6, "NaN") == "NaN");
    CHECK(format_significant(inf, 6, "NaN") == "inf");
}

TEST_CASE("text: dotted key paths") {
    CHECK(join_key("", "seed") == "seed");
    CHECK(join_key("material", "mu") == "material.mu");
    CHECK(leaf_key("container.material.mu") == "mu");
    CHECK(leaf_key("seed") == "seed");
    CHECK(parent_key("container.material.mu") == "container.material");
    CHECK(parent_key("seed").empty());
    CHECK(is_below("material.mu", "material"));
    CHECK_FALSE(is_below("material", "material"));
    CHECK_FALSE(is_below("materials.mu", "material"));
}

TEST_CASE("text: did-you-mean picks the closest key within 3 edits") {
    CHECK(edit_distance("", "abc") == 3);
    CHECK(edit_distance("kitten", "sitting") == 3);
    const std::vector<std::string> keys = {"material.gamma_n", "container.material.gamma_n",
                                           "material.mu", "gravity"};
    CHECK(closest_key("material.gama_n", keys) == "material.gamma_n");
    CHECK(closest_key("gravty", keys) == "gravity");
    // A leaf given without its map: of the keys with that leaf, the shorter.
    CHECK(closest_key("gamma_n", keys) == "material.gamma_n");
    CHECK(closest_key("drive.phase", keys).empty());
    CHECK(did_you_mean("gravty", keys) == " (did you mean 'gravity'?)");
    CHECK(did_you_mean("frequency", keys).empty());
}

TEST_CASE("text: a SourceError keeps file, line and key apart from its message") {
    const SourceError e("a.yaml", 12, "material.gamma_n",
                        expected_got("material.gamma_n", "a number >= 0", "'-3'"));
    CHECK(std::string(e.what()) ==
          "a.yaml:12: key 'material.gamma_n': expected a number >= 0, got '-3'");
    CHECK(e.file() == "a.yaml");
    CHECK(e.line() == 12);
    CHECK(e.key() == "material.gamma_n");
    CHECK(e.message() == "key 'material.gamma_n': expected a number >= 0, got '-3'");
    CHECK(std::string(SourceError("built", 0, "", "no line").what()) == "built: no line");
}

TEST_CASE("text: YAML loading, lines and descriptions") {
    try {
        load_yaml("a: 1\nb: [1, 2\n", "s.yaml");
        FAIL("no syntax error");
    } catch (const SourceError& e) {
        CHECK(e.file() == "s.yaml");
        CHECK(e.line() > 0);
        CHECK(e.key().empty());
        CHECK_THAT(e.what(), Catch::StartsWith("s.yaml:" + std::to_string(e.line()) +
                                               ": YAML syntax error: "));
        CHECK_THAT(e.what(), Catch::Contains("(column "));
    }
    const YAML::Node n =
        load_yaml("a: 1\nb: \"2\"\nc: []\nd: [1, 2]\ne: {}\nf: {x: 1}\ng:\n", "s.yaml");
    CHECK(line_of(n["d"]) == 4);
    CHECK(line_of(YAML::Node("built"), 7) == 7);
    CHECK(describe(n["a"]) == "'1'");
    CHECK(describe(n["b"]) == "the quoted string '2'");
    CHECK(describe(n["c"]) == "an empty sequence");
    CHECK(describe(n["d"]) == "a sequence of 2");
    CHECK(describe(n["e"]) == "an empty map");
    CHECK(describe(n["f"]) == "a map");
    CHECK(describe(n["g"]) == "null");
    CHECK(is_plain_scalar(n["a"]));
    CHECK_FALSE(is_plain_scalar(n["b"]));
    CHECK_FALSE(is_plain_scalar(n["d"]));
}

TEST_CASE("text: set_at_path creates maps and keeps quoted values strings") {
    YAML::Node root = YAML::Load("material: {mu: 0.5}\nseed: 1\n");
    set_at_path(root, "material.gamma_n", "50", false);
    set_at_path(root, "schedule.settle.v_rest", "2", false);
    set_at_path(root, "name", "7", true);
    set_at_path(root, "seed.sub", "1", false); // a scalar in the way becomes a map
    CHECK(root["material"]["mu"].Scalar() == "0.5");
    CHECK(root["material"]["gamma_n"].Scalar() == "50");
    CHECK(root["schedule"]["settle"]["v_rest"].Scalar() == "2");
    CHECK(root["name"].Tag() == "!");
    CHECK(root["seed"]["sub"].Scalar() == "1");
}

TEST_CASE("text: YAML nested deeper than the reader's limit is named as such") {
    // yaml-cpp's own message for this was "bad file". kMaxYamlDepth levels of sequences (flow)
    // or maps (block) still load, one more does not: both sides of the limit.
    const auto flow = [](int n) { return std::string(n, '[') + "1" + std::string(n, ']'); };
    const auto block = [](int n) {
        std::string s;
        for (int i = 0; i < n; ++i)
            s += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
        return s + std::string(static_cast<std::size_t>(n), ' ') + "v\n";
    };
    CHECK(load_yaml(flow(kMaxYamlDepth), "deep.yaml").IsSequence());
    CHECK(load_yaml(block(kMaxYamlDepth), "deep.yaml").IsMap());
    for (const std::string& text :
         {flow(kMaxYamlDepth + 1), block(kMaxYamlDepth + 1), flow(10000)}) {
        try {
            load_yaml(text, "deep.yaml");
            FAIL("no error");
        } catch (const SourceError& e) {
            CHECK_THAT(e.what(), Catch::Contains("deep.yaml:") &&
                                     Catch::Contains("YAML nested too deep: more than 498 levels "
                                                     "of maps and sequences"));
            CHECK_THAT(e.what(), !Catch::Contains("bad file"));
        }
    }
}
