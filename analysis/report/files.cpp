// Output files of the self-contained analysis kinds (see files.hpp).
#include "analysis/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

std::string analysis_stamp() {
    return "grainshake " + std::string(engine::build::version) + " (" +
           std::string(engine::build::git_revision) + "), " + utc_now();
}

} // namespace gs::analysis
