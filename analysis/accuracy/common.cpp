// Helpers of the accuracy studies (see common.hpp).
#include "analysis/accuracy/common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "analysis/output/files.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/layout.hpp"

namespace gs::analysis::accuracy {

namespace layout = engine::layout;
namespace fs = std::filesystem;
using engine::io::RunFileReader;

std::string sci(double v) {
    if (!std::isfinite(v)) return "nan";
    char b[40];
    std::snprintf(b, sizeof b, "%.2e", v);
    return b;
}

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty()) return nan;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool same_dt(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

std::string attr_string_or(const RunFileReader& r, const std::string& obj, const std::string& name,
                           const std::string& fallback) {
    if (!r.has_attr(obj, name)) return fallback;
    try {
        return r.attr_string(obj, name);
    } catch (const std::exception&) {
        return fallback;
    }
}

bool complete(const RunFileReader& r) {
    return r.has_attr(layout::kProvenance, layout::kComplete) &&
           r.attr_int(layout::kProvenance, layout::kComplete) == 1 &&
           attr_string_or(r, layout::kProvenance, layout::kStatus) == "complete";
}

std::vector<fs::path> run_folders(const std::string& dir) {
    const fs::path runs = fs::path(dir) / layout::kRunsDir;
    if (!fs::is_directory(runs))
        throw InputError(dir + ": no runs/ folder (expected " + runs.string() + "/*/run.h5)");
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(runs))
        if (e.is_directory()) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

double loglog_slope(const std::vector<double>& x, const std::vector<double>& y, int& used) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    used = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (!(y[k] > 1e-12) || !(x[k] > 0)) continue;
        const double lx = std::log(x[k]), ly = std::log(y[k]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++used;
    }
    if (used < 3) return nan;
    const double n = used;
    const double den = n * sxx - sx * sx;
    return den > 0 ? (n * sxy - sx * sy) / den : nan;
}

std::string render(const std::string& out_dir, const std::vector<std::string>& scripts,
                   bool figures, std::vector<std::string>& files, std::ostream* log) {
    if (!figures) return "figures skipped (--no-figures or figures: false)";
    const GnuplotCheck g = gnuplot_check();
    if (!g.ok) return "figures skipped: " + g.reason;
    std::string errors;
    for (const std::string& s : scripts) {
        const std::string err = run_gnuplot(out_dir, s + ".gp");
        const std::string png = s + ".png";
        if (err.empty() && is_png((fs::path(out_dir) / png).string())) {
            files.push_back(png);
            if (log) *log << "figure " << (fs::path(out_dir) / png).string() << "\n";
        } else {
            errors += s + ": " + (err.empty() ? "no PNG written" : err) + "; ";
        }
    }
    return errors;
}

std::string png_header(const std::string& name, int w, int h) {
    return "set terminal pngcairo size " + std::to_string(w) + "," + std::to_string(h) +
           " font 'Sans,10'\nset output '" + name + ".png'\n";
}

} // namespace gs::analysis::accuracy
