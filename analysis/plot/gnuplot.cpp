// gnuplot availability, script runs and PNG checks (see gnuplot.hpp).
#include "analysis/plot/gnuplot.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace gs::analysis {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
    std::string o = "'";
    for (const char c : s) {
        if (c == '\'')
            o += "'\\''";
        else
            o += c;
    }
    return o + "'";
}

GnuplotCheck gnuplot_check() {
    GnuplotCheck c;
    if (const char* e = std::getenv("GS_NO_GNUPLOT"); e && *e && std::string(e) != "0") {
        c.reason = "disabled by the environment (GS_NO_GNUPLOT=" + std::string(e) + ")";
        return c;
    }
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
        c.reason = "gnuplot not found on PATH";
        return c;
    }
    if (std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") != 0) {
        c.reason = "gnuplot has no pngcairo terminal";
        return c;
    }
    c.ok = true;
    return c;
}

std::string run_gnuplot(const std::string& dir, const std::string& script) {
    const std::string log = script + ".log";
    const std::string cmd = "cd " + shell_quote(dir) + " && gnuplot " + shell_quote(script) +
                            " >/dev/null 2>" + shell_quote(log);
    const int st = std::system(cmd.c_str());
    if (st == 0) {
        std::error_code ec;
        const fs::path lp = fs::path(dir) / log;
        if (fs::exists(lp, ec) && fs::file_size(lp, ec) == 0) fs::remove(lp, ec);
        return "";
    }
    std::ifstream in(fs::path(dir) / log);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
        lines.push_back(l);
    std::ostringstream m;
    m << script << ": gnuplot exit status " << (WIFEXITED(st) ? WEXITSTATUS(st) : st);
    for (std::size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i)
        m << " | " << lines[i];
    return m.str();
}

bool is_png(const std::string& path, std::size_t min_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    char sig[8] = {};
    in.read(sig, 8);
    if (in.gcount() != 8) return false;
    const unsigned char want[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    for (int i = 0; i < 8; ++i)
        if (static_cast<unsigned char>(sig[i]) != want[i]) return false;
    std::error_code ec;
    return fs::file_size(path, ec) >= min_bytes;
}

} // namespace gs::analysis
