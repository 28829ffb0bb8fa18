// Output files and number formats of the analysis (see files.hpp).
#include "analysis/output/files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/core/clock.hpp"
#include "engine/core/version.hpp"

namespace gs::analysis {

void write_text(std::vector<std::string>& files, const std::string& out_dir,
                const std::string& name, const std::string& text) {
    const std::filesystem::path p = std::filesystem::path(out_dir) / name;
    std::ofstream out(p);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + p.string());
    if (std::find(files.begin(), files.end(), name) == files.end()) files.push_back(name);
}

std::string format_g(double v, int digits, std::string_view non_finite) {
    if (!std::isfinite(v)) return std::string(non_finite);
    char b[40];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string format_fixed(double v, int decimals, std::string_view non_finite) {
    if (!std::isfinite(v)) return std::string(non_finite);
    char b[352]; // %f of DBL_MAX: 309 digits before the point
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

std::string format_roundtrip(double v, std::string_view non_finite) {
    if (!std::isfinite(v)) return std::string(non_finite);
    char b[40];
    for (int p = 15; p <= 17; ++p) {
        std::snprintf(b, sizeof b, "%.*g", p, v);
        if (std::strtod(b, nullptr) == v) break;
    }
    return b;
}

std::string analysis_stamp() {
    return "grainshake " + std::string(engine::build::version) + " (" +
           std::string(engine::build::git_revision) + "), " + utc_now();
}

} // namespace gs::analysis
