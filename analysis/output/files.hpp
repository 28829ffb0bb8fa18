// Output files of the analysis: one text file written whole, the number formats every table and
// report uses (format_g with a stated number of digits, format_fixed with stated decimals,
// format_roundtrip where nothing may be lost), and the stamp reports and CSVs open with. The
// lowest layer of the analysis.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gs::analysis {

/// Writes `text` to out_dir/name, replacing the file; throws std::runtime_error naming the path
/// if it cannot. Appends name to `files` (once).
void write_text(std::vector<std::string>& files, const std::string& out_dir,
                const std::string& name, const std::string& text);

/// v in printf's %g with `digits` significant digits; `non_finite` for NaN and infinities.
std::string format_g(double v, int digits, std::string_view non_finite = "nan");

/// v in printf's %f with `decimals` (0 ... 40) digits after the point; `non_finite` for NaN and
/// infinities.
std::string format_fixed(double v, int decimals, std::string_view non_finite = "nan");

/// The shortest of %.15g, %.16g, %.17g that reads back as v (a table cell or command-line value
/// that loses nothing); `non_finite` for NaN and infinities.
std::string format_roundtrip(double v, std::string_view non_finite = "nan");

/// "grainshake VERSION (REVISION), UTC time": who wrote an analysis file, and when.
std::string analysis_stamp();

} // namespace gs::analysis
