// The number formats of the analysis's tables and reports (analysis/output/files.hpp): %g with a
// stated number of significant digits, %f with stated decimals, the shortest round trip, each
// with its own text for a non-finite value.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <limits>
#include <string>

#include "analysis/output/files.hpp"

using namespace gs::analysis;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
} // namespace

TEST_CASE("analysis output: format_g keeps the stated significant digits") {
    CHECK(format_g(1234.5678, 4) == "1235");
    CHECK(format_g(0.000123456, 3) == "0.000123");
    CHECK(format_g(1.0e-5, 8) == "1e-05");
    CHECK(format_g(3470, 7) == "3470");
    CHECK(format_g(-0.5, 2) == "-0.5");
    CHECK(format_g(kNaN, 4) == "nan");
    CHECK(format_g(kInf, 4) == "nan");
    CHECK(format_g(-kInf, 7, "NaN") == "NaN");
    CHECK(format_g(kNaN, 4, "–") == "–");
}

TEST_CASE("analysis output: format_fixed keeps the stated decimals") {
    CHECK(format_fixed(0.8251, 3) == "0.825");
    CHECK(format_fixed(2.0 / 3.0, 2) == "0.67");
    CHECK(format_fixed(12.25, 1) == "12.2"); // 12.25 is exact: printf rounds half to even
    CHECK(format_fixed(-1.0, 2) == "-1.00");
    CHECK(format_fixed(1.0e20, 1) == "100000000000000000000.0");
    CHECK(format_fixed(std::numeric_limits<double>::max(), 0).size() == 309);
    CHECK(format_fixed(kNaN, 3) == "nan");
    CHECK(format_fixed(-kInf, 3, "–") == "–");
    CHECK(format_fixed(kInf, 2, "–") == "–");
}

TEST_CASE("analysis output: format_roundtrip reads back as the same double") {
    for (const double v : {0.1, 1.0 / 3.0, 6.02214076e23, -2.5e-300, 3470.0}) {
        const std::string s = format_roundtrip(v);
        CHECK(std::strtod(s.c_str(), nullptr) == v);
    }
    CHECK(format_roundtrip(0.1) == "0.1");
    CHECK(format_roundtrip(kNaN) == "nan");
    CHECK(format_roundtrip(-kInf, "") == "");
}
