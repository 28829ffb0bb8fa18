// gnuplot as the figure back end (ARCHITECTURE.md, "Folders"): a run-time
// check that it is there and has the pngcairo terminal, running one script in its folder, and
// checking that a PNG came out.
#pragma once

#include <cstddef>
#include <string>

namespace gs::analysis {

struct GnuplotCheck {
    bool ok = false;
    std::string reason; // why figures cannot be made
};

/// Not ok if the environment variable GS_NO_GNUPLOT is set to anything but "" or "0", if
/// `gnuplot` is not on PATH, or if it lacks the pngcairo terminal.
GnuplotCheck gnuplot_check();

/// Runs `gnuplot script` with dir as the working directory, stderr to script.log; "" on
/// success, else a message with the exit status and the log's last lines.
std::string run_gnuplot(const std::string& dir, const std::string& script);

/// True if path starts with the PNG signature and has at least min_bytes.
bool is_png(const std::string& path, std::size_t min_bytes = 100);

/// s in single quotes for /bin/sh.
std::string shell_quote(const std::string& s);

} // namespace gs::analysis
