// A minimal JSON value for the analysis outputs (transitions.json): null, bool, number, string,
// array, object (keys kept in insertion order); non-finite numbers are written as null.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace gs::analysis {

class Json {
  public:
    using Array = std::vector<Json>;
    using Object = std::vector<std::pair<std::string, Json>>;

    Json() = default; // null
    Json(bool b)
        : v_(b) {}
    Json(double d)
        : v_(d) {}
    Json(int i)
        : v_(static_cast<double>(i)) {}
    Json(long i)
        : v_(static_cast<double>(i)) {}
    Json(std::uint64_t i)
        : v_(static_cast<double>(i)) {}
    Json(const char* s)
        : v_(std::string(s)) {}
    Json(std::string s)
        : v_(std::move(s)) {}
    Json(Array a)
        : v_(std::move(a)) {}
    Json(Object o)
        : v_(std::move(o)) {}

    /// An array of numbers.
    static Json numbers(const std::vector<double>& v);
    /// An array of strings.
    static Json strings(const std::vector<std::string>& v);

    /// Adds key: value to an object (a null value becomes an object first).
    Json& set(const std::string& key, Json value);
    /// Appends to an array (a null value becomes an array first).
    Json& push(Json value);

    /// Indented text (two spaces); short arrays of scalars stay on one line.
    std::string dump(int indent = 0) const;

  private:
    std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
};

} // namespace gs::analysis
