// Number lexing and formatting shared by the scene, sweep and analysis-option readers: one
// definition of what a number is in a grainshake text file, and the two ways numbers are printed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace gs::text {

/// A decimal number: [+-] digits [. digits] [(e|E) [+-] digits], or with the digits after the point
/// only. One sign at most ("+-1" is not a number), no inf/nan, hex or digit separators; the value
/// must be finite. -0 reads as 0, so that equal values print equal.
std::optional<double> parse_number(std::string_view s);

/// An integer: its sign and magnitude (-0 is not negative).
struct Integer {
    bool negative = false;
    std::uint64_t magnitude = 0;
};

/// An integer literal ([+-] digits, up to 2^64 - 1), or a number with an integral value of
/// magnitude up to 2^53 (1e3, 1000.0).
std::optional<Integer> parse_integer(std::string_view s);

/// A non-negative integer (parse_integer without a minus sign).
std::optional<std::uint64_t> parse_count(std::string_view s);

/// Shortest text that reads back as `v`; integral values below 1e15 without an exponent.
std::string format_short(double v);

/// Shortest text that reads back as `v`, in fixed notation for decimal exponents -4 ... 15 (0.0004,
/// 100, 60.1846146447) and scientific otherwise (1e-05, 1e+20): sweep values for display.
std::string format_display(double v);

/// "%.17g", independent of the C locale.
std::string format_canonical(double v);

/// v in printf's %g with `digits` significant digits (1 ... 17), infinities as "inf" and "-inf",
/// NaN as `nan` whatever its sign bit (printf would write "-nan" for some): a number in a text
/// where a non-finite value is itself the finding (a run's first bad value, a gnuplot datum).
std::string format_significant(double v, int digits, std::string_view nan = "nan");

} // namespace gs::text
