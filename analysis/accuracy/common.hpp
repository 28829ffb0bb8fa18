// What the collision and bed accuracy studies share: number formats, medians over the finite
// values, run-file checks, the run folders of a study, the log-log slope and figure rendering.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "engine/io/h5file.hpp"

namespace gs::analysis::accuracy {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// %.2e, "nan" for a non-finite value.
std::string sci(double v);
/// Median of the finite values; NaN if there is none.
double median(std::vector<double> v);
/// Equal time steps up to rounding (relative 1e-9).
bool same_dt(double a, double b);
/// A string attribute, or fallback if it is missing or not a string.
std::string attr_string_or(const engine::io::RunFileReader& r, const std::string& obj,
                           const std::string& name, const std::string& fallback = "");
/// A run file that records a complete run.
bool complete(const engine::io::RunFileReader& r);
/// The run folders of dir/runs, sorted; throws gs::InputError without dir/runs.
std::vector<std::filesystem::path> run_folders(const std::string& dir);
/// Least-squares slope of ln y against ln x (points with y > 1e-12 and x > 0 only; their count
/// in used); NaN if < 3 points.
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y, int& used);
/// Renders the figures (script + data already written) if gnuplot is usable; the PNGs made are
/// added to files. Returns the note for the report (empty when every figure was rendered).
std::string render(const std::string& out_dir, const std::vector<std::string>& scripts,
                   bool figures, std::vector<std::string>& files, std::ostream* log);
/// The gnuplot lines that open a w x h PNG named name.png.
std::string png_header(const std::string& name, int w, int h);

} // namespace gs::analysis::accuracy
