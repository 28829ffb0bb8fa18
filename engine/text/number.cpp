// Number lexing and formatting (number.hpp): a hand-written grammar check before from_chars, so
// that what counts as a number does not depend on the C library or the locale.
#include "engine/text/number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace gs::text {

std::optional<double> parse_number(std::string_view s) {
    std::size_t i = 0;
    const auto digits = [&] {
        const std::size_t start = i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9')
            ++i;
        return i - start;
    };
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t mantissa = digits();
    if (i < s.size() && s[i] == '.') {
        ++i;
        mantissa += digits();
    }
    if (mantissa == 0) return std::nullopt;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (digits() == 0) return std::nullopt;
    }
    if (i != s.size()) return std::nullopt;
    if (s.front() == '+') s.remove_prefix(1);
    double v = 0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc{} || res.ptr != s.data() + s.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v == 0 ? 0.0 : v;
}

std::optional<Integer> parse_integer(std::string_view s) {
    std::string_view d = s;
    const bool negative = !d.empty() && d.front() == '-';
    if (!d.empty() && (d.front() == '+' || d.front() == '-')) d.remove_prefix(1);
    if (!d.empty() &&
        std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        std::uint64_t m = 0;
        const auto res = std::from_chars(d.data(), d.data() + d.size(), m);
        if (res.ec != std::errc{}) return std::nullopt;
        return Integer{negative && m != 0, m};
    }
    const std::optional<double> v = parse_number(s);
    if (!v || *v != std::floor(*v) || std::fabs(*v) > 9007199254740992.0) return std::nullopt;
    return Integer{*v < 0, static_cast<std::uint64_t>(std::fabs(*v))};
}

std::optional<std::uint64_t> parse_count(std::string_view s) {
    const std::optional<Integer> n = parse_integer(s);
    if (!n || n->negative) return std::nullopt;
    return n->magnitude;
}

std::string format_short(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
        return std::to_string(static_cast<long long>(v));
    }
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

std::string format_display(double v) {
    if (v == 0) return "0";
    char buf[64];
    const auto sci = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    const std::string s(buf, sci.ptr);
    const std::size_t e = s.find('e');
    const int exponent = std::stoi(s.substr(e + 1));
    if (exponent < -4 || exponent > 15) return s;
    const auto digits = std::count_if(s.begin(), s.begin() + static_cast<long>(e),
                                      [](char c) { return c >= '0' && c <= '9'; });
    const int decimals = std::max(0, static_cast<int>(digits) - 1 - exponent);
    const auto fix = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    return std::string(buf, fix.ptr);
}

std::string format_canonical(double v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    return std::string(buf, res.ptr);
}

std::string format_significant(double v, int digits, std::string_view nan) {
    if (std::isnan(v)) return std::string(nan);
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

} // namespace gs::text
