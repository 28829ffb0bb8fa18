// Minimal JSON writer (see json.hpp).
#include "analysis/output/json.hpp"

#include <cmath>
#include <cstdio>

namespace gs::analysis {

namespace {

std::string quote(const std::string& s) {
    std::string o = "\"";
    for (const char c : s) {
        switch (c) {
        case '"':
            o += "\\\"";
            break;
        case '\\':
            o += "\\\\";
            break;
        case '\n':
            o += "\\n";
            break;
        case '\t':
            o += "\\t";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char b[8];
                std::snprintf(b, sizeof b, "\\u%04x", c);
                o += b;
            } else {
                o += c;
            }
        }
    }
    return o + "\"";
}

std::string number(double d) {
    if (!std::isfinite(d)) return "null";
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", d);
    return b;
}

} // namespace

Json Json::numbers(const std::vector<double>& v) {
    Array a;
    for (double d : v)
        a.emplace_back(d);
    return Json(std::move(a));
}

Json Json::strings(const std::vector<std::string>& v) {
    Array a;
    for (const std::string& s : v)
        a.emplace_back(s);
    return Json(std::move(a));
}

Json& Json::set(const std::string& key, Json value) {
    if (std::holds_alternative<std::monostate>(v_)) v_ = Object{};
    std::get<Object>(v_).emplace_back(key, std::move(value));
    return *this;
}

Json& Json::push(Json value) {
    if (std::holds_alternative<std::monostate>(v_)) v_ = Array{};
    std::get<Array>(v_).push_back(std::move(value));
    return *this;
}

std::string Json::dump(int indent) const {
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    const std::string end(static_cast<std::size_t>(indent), ' ');
    if (std::holds_alternative<std::monostate>(v_)) return "null";
    if (const bool* b = std::get_if<bool>(&v_)) return *b ? "true" : "false";
    if (const double* d = std::get_if<double>(&v_)) return number(*d);
    if (const std::string* s = std::get_if<std::string>(&v_)) return quote(*s);
    if (const Array* a = std::get_if<Array>(&v_)) {
        if (a->empty()) return "[]";
        bool scalars = true;
        for (const Json& j : *a)
            if (std::holds_alternative<Array>(j.v_) || std::holds_alternative<Object>(j.v_))
                scalars = false;
        std::string o = "[";
        if (scalars) {
            for (std::size_t i = 0; i < a->size(); ++i)
                o += (i ? ", " : "") + (*a)[i].dump(indent + 2);
            return o + "]";
        }
        for (std::size_t i = 0; i < a->size(); ++i)
            o += (i ? ",\n" : "\n") + pad + (*a)[i].dump(indent + 2);
        return o + "\n" + end + "]";
    }
    const Object& ob = std::get<Object>(v_);
    if (ob.empty()) return "{}";
    std::string o = "{";
    for (std::size_t i = 0; i < ob.size(); ++i)
        o += (i ? ",\n" : "\n") + pad + quote(ob[i].first) + ": " + ob[i].second.dump(indent + 2);
    return o + "\n" + end + "}";
}

} // namespace gs::analysis
