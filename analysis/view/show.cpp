// Run and study pictures through gnuplot (see show.hpp).
#include "analysis/view/show.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "analysis/plot/gnuplot.hpp"
#include "analysis/view/output.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/layout.hpp"
#include "engine/text/csv.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis {

namespace fs = std::filesystem;
namespace L = engine::layout;

namespace {

/// A gnuplot single-quoted string ('' stands for ').
std::string quoted(const std::string& s) {
    std::string o = "'";
    for (const char c : s)
        o += c == '\'' ? std::string("''") : std::string(1, c > 0 && c < ' ' ? ' ' : c);
    return o + "'";
}

/// A gnuplot double-quoted string: lines joined by "\n", backslashes and quotes escaped.
std::string lines(const std::vector<std::string>& parts) {
    std::string o = "\"";
    for (std::size_t k = 0; k < parts.size(); ++k) {
        if (k > 0) o += "\\n";
        for (const char c : parts[k]) {
            if (c == '"' || c == '\\') o += '\\';
            o += c > 0 && c < ' ' ? ' ' : c; // a line break would end the command
        }
    }
    return o + "\"";
}

/// The colour value of grain i in frame f.
double colour_value(const RunView& v, const ViewFrame& f, std::size_t i, Colour c) {
    switch (c) {
    case Colour::radius:
        return v.radius[i];
    case Colour::speed:
        return std::hypot(f.v[2 * i], f.v[2 * i + 1]);
    case Colour::spin:
        return f.omega[i];
    }
    return 0;
}

/// The q-quantile of the finite values (0 if there are none).
double quantile(std::vector<double> x, double q) {
    x.erase(std::remove_if(x.begin(), x.end(), [](double a) { return !std::isfinite(a); }),
            x.end());
    if (x.empty()) return 0;
    const auto k = static_cast<std::size_t>(q * static_cast<double>(x.size() - 1));
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
    return x[k];
}

struct Bounds {
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
};

/// The extent of every disc shown (grains of the frames, wall particles), and the box width.
/// Unless all: the top is the higher of the walls' top and the frames' bed_top (plus r_max), so
/// that a few grains thrown far up do not shrink the bed.
Bounds bounds(const RunView& v, bool all) {
    Bounds b{0, v.width, 0, 0};
    bool any = false;
    auto take = [&](double x, double y, double r) {
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r)) return;
        b.xlo = std::min(b.xlo, x - r);
        b.xhi = std::max(b.xhi, x + r);
        b.ylo = std::min(b.ylo, y - r);
        b.yhi = std::max(b.yhi, y + r);
        any = true;
    };
    double cut = -std::numeric_limits<double>::infinity(), rmax = 0;
    for (std::size_t j = 0; j < v.wx.size(); ++j) {
        take(v.wx[j], v.wy[j], v.wr[j]);
        if (std::isfinite(v.wy[j] + v.wr[j])) cut = std::max(cut, v.wy[j] + v.wr[j]);
    }
    for (const double r : v.radius)
        if (std::isfinite(r)) rmax = std::max(rmax, r);
    for (const ViewFrame& f : v.frames) {
        cut = std::max(cut, bed_top(v, f) + rmax);
        for (std::size_t i = 0; i < v.grains; ++i)
            take(f.xy[2 * i], f.xy[2 * i + 1], v.radius[i]);
    }
    if (!all && std::isfinite(cut)) b.yhi = std::min(b.yhi, cut);
    if (!any || !(b.xhi > b.xlo)) b.xhi = b.xlo + 1;
    if (!(b.yhi > b.ylo)) b.yhi = b.ylo + 1;
    return b;
}

/// Grains of frame f drawn entirely above y.
std::size_t above(const RunView& v, const ViewFrame& f, double y) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < v.grains; ++i)
        if (f.xy[2 * i + 1] - v.radius[i] > y) ++n;
    return n;
}

/// A complete PNG ends with its IEND chunk (length 0, "IEND", CRC AE 42 60 82); a complete GIF
/// with its trailer byte 0x3B. gnuplot can exit 0 after a short write.
bool complete_picture(const std::string& path, bool gif) {
    if (gif ? !is_gif(path) : !is_png(path)) return false;
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = in.tellg();
    if (size < 12) return false;
    char tail[12] = {};
    in.seekg(size - 12);
    in.read(tail, 12);
    if (in.gcount() != 12) return false;
    if (gif) return tail[11] == 0x3B;
    const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    for (int k = 0; k < 12; ++k)
        if (static_cast<unsigned char>(tail[k]) != iend[k]) return false;
    return true;
}

const char* colour_label(Colour c) {
    switch (c) {
    case Colour::radius:
        return "radius (cm)";
    case Colour::speed:
        return "speed (cm/s)";
    case Colour::spin:
        return "spin (rad/s)";
    }
    return "";
}

void write_or_throw(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    if (!(f << text) || !f.flush()) throw InputError(p.string() + ": cannot write");
}

} // namespace

Colour colour_of(const std::string& name) {
    if (name == "radius") return Colour::radius;
    if (name == "speed") return Colour::speed;
    if (name == "spin") return Colour::spin;
    throw InputError("--colour: expected radius, speed or spin, got '" + name + "'");
}

bool gif_for(const std::string& out, bool movie) {
    std::string ext = fs::path(out).extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (movie) {
        std::error_code ec;
        const fs::file_status st = fs::status(out, ec);
        if (ext == ".gif" ||
            (ext.empty() && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st)))
            return true;
        throw InputError("-o " + out + ": --movie writes an animated GIF; give a .gif name (or " +
                         "leave out --movie for one frame as PNG)");
    }
    if (ext == ".png") return false;
    if (ext == ".gif") return true;
    // A device or FIFO without an extension (/dev/stdout): a PNG.
    std::error_code ec;
    const fs::file_status st = fs::status(out, ec);
    if (ext.empty() && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st))
        return false;
    throw InputError("-o " + out + ": expected a .png or .gif name (the picture's format), got '" +
                     ext + "'");
}

double bed_top(const RunView& v, const ViewFrame& f) {
    std::vector<double> tops;
    double rmax = 0;
    for (std::size_t i = 0; i < v.grains; ++i) {
        const double t = f.xy[2 * i + 1] + v.radius[i];
        if (std::isfinite(t) && std::isfinite(f.xy[2 * i])) {
            tops.push_back(t);
            rmax = std::max(rmax, v.radius[i]);
        }
    }
    if (tops.empty()) return -std::numeric_limits<double>::infinity();
    std::sort(tops.begin(), tops.end());
    for (std::size_t k = 1; k < tops.size(); ++k)
        if (tops[k] - tops[k - 1] > 4 * rmax) return tops[k - 1];
    return tops.back();
}

std::size_t nonfinite_grains(const RunView& v, const ViewFrame& f) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < v.grains; ++i)
        if (!std::isfinite(f.xy[2 * i]) || !std::isfinite(f.xy[2 * i + 1])) ++n;
    return n;
}

bool is_gif(const std::string& path, std::size_t min_bytes) {
    std::ifstream in(path, std::ios::binary);
    char sig[6] = {};
    in.read(sig, 6);
    if (in.gcount() != 6) return false;
    const std::string s(sig, 6);
    std::error_code ec;
    return (s == "GIF87a" || s == "GIF89a") && fs::file_size(path, ec) >= min_bytes;
}

std::string write_show_script(const std::vector<RunView>& runs,
                              const std::vector<std::string>& titles, const ShowOptions& o,
                              const std::string& work_dir, const std::string& out) {
    if (runs.empty()) throw InputError("nothing to draw");
    const bool movie = runs.size() == 1 && runs[0].frames.size() > 1;
    // Grains that are not finite (a diverged run) cannot be drawn: all of them is an error (the
    // picture would be an empty box), some a warning.
    for (const RunView& v : runs)
        for (const ViewFrame& f : v.frames) {
            const std::size_t bad = nonfinite_grains(v, f);
            if (bad == 0) continue;
            const std::string where = v.path + ": " +
                                      (v.final_state ? std::string("the final state")
                                                     : "frame " + std::to_string(f.index));
            if (bad == v.grains)
                throw InputError(where + ": all " + std::to_string(bad) +
                                 " grains have non-finite positions (NaN or inf): nothing to draw");
            std::fprintf(stderr,
                         "warning: %s: %zu of %zu grains have non-finite positions (NaN or inf) "
                         "and are not drawn\n",
                         where.c_str(), bad, v.grains);
        }
    // One colour scale for everything drawn: radius from its range, speed from 0 to the 99th
    // percentile (a few fast grains would wash out the rest), spin symmetric about 0.
    std::vector<double> values;
    for (const RunView& v : runs) {
        for (const ViewFrame& f : v.frames) {
            if (o.colour == Colour::spin && f.omega.empty())
                throw InputError(v.path + ": the file has no spin frames (" +
                                 std::string(L::kFrameOmegas) +
                                 "; run files written before it was recorded); use --colour "
                                 "radius or speed, or --final");
            for (std::size_t i = 0; i < v.grains; ++i)
                values.push_back(colour_value(v, f, i, o.colour));
        }
    }
    double cmin = 0, cmax = 1;
    if (o.colour == Colour::radius) {
        cmin = quantile(values, 0.0);
        cmax = quantile(values, 1.0);
    } else if (o.colour == Colour::speed) {
        cmax = quantile(values, 0.99);
    } else {
        for (double& x : values)
            x = std::abs(x);
        cmax = quantile(values, 0.99);
        cmin = -cmax;
    }
    if (!(cmax > cmin)) cmax = cmin + 1;

    const fs::path dir(work_dir);
    std::ostringstream s;
    // Panel geometry: every panel the size of the first run's box at o.width pixels wide.
    // On a sheet every panel gets the union of the runs' extents, so that the panels compare.
    Bounds b0 = bounds(runs[0], o.all);
    for (const RunView& v : runs) {
        const Bounds b = bounds(v, o.all);
        b0 = {std::min(b0.xlo, b.xlo), std::max(b0.xhi, b.xhi), std::min(b0.ylo, b.ylo),
              std::max(b0.yhi, b.yhi)};
    }
    const double aspect = (b0.yhi - b0.ylo) / (b0.xhi - b0.xlo);
    // The plot area is about 0.65 of the canvas width (the axis labels and the colour box take
    // the rest); the title's two lines and the x label about 120 pixels of height.
    const int panel_h =
        std::clamp(static_cast<int>(std::lround(0.65 * o.width * aspect)) + 120, 200, 6000);
    const std::size_t n = runs.size();
    const std::size_t cols = n == 1 ? 1 : static_cast<std::size_t>(std::ceil(std::sqrt(n)));
    const std::size_t rows = (n + cols - 1) / cols;
    const int w = o.width * static_cast<int>(cols), h = panel_h * static_cast<int>(rows);
    if (movie)
        s << "set terminal gif animate delay " << o.delay << " optimize size " << w << "," << h
          << " noenhanced font 'sans,10'\n";
    else if (o.gif)
        s << "set terminal gif size " << w << "," << h << " noenhanced font 'sans,10'\n";
    else
        s << "set terminal pngcairo size " << w << "," << h << " noenhanced font 'sans,10'\n";
    s << "set output " << quoted(out) << "\n"
      << "set size ratio -1\nunset key\nset xlabel 'x (cm)'\nset ylabel 'y (cm)'\n"
      << "set cblabel " << quoted(colour_label(o.colour)) << "\nset cbrange ["
      << text::format_significant(cmin, 9) << ":" << text::format_significant(cmax, 9) << "]\n";
    if (o.colour == Colour::spin)
        s << "set palette defined (0 '#2166ac', 0.5 '#f7f7f7', 1 '#b2182b')\n";
    else
        s << "set palette rgb 33,13,10\n";
    s << "set style fill solid 1.0 border lc rgb 'grey40'\n";
    if (n > 1) s << "set multiplot layout " << rows << "," << cols << "\n";

    for (std::size_t p = 0; p < n; ++p) {
        const RunView& v = runs[p];
        const Bounds& b = b0;
        const std::string walls = "walls_" + std::to_string(p) + ".dat";
        const std::string grains = "grains_" + std::to_string(p) + ".dat";
        const std::string field = "field_" + std::to_string(p) + ".dat";
        {
            std::ostringstream d;
            for (std::size_t j = 0; j < v.wx.size(); ++j)
                d << text::format_significant(v.wx[j], 9) << ' '
                  << text::format_significant(v.wy[j], 9) << ' '
                  << text::format_significant(v.wr[j], 9) << '\n';
            if (v.wx.empty()) d << "nan nan nan\n"; // gnuplot refuses an empty file
            write_or_throw(dir / walls, d.str());
        }
        {
            std::ostringstream d;
            for (std::size_t k = 0; k < v.frames.size(); ++k) {
                const ViewFrame& f = v.frames[k];
                if (k > 0) d << "\n\n";
                for (std::size_t i = 0; i < v.grains; ++i)
                    d << text::format_significant(f.xy[2 * i], 9) << ' '
                      << text::format_significant(f.xy[2 * i + 1], 9) << ' '
                      << text::format_significant(v.radius[i], 9) << ' '
                      << text::format_significant(colour_value(v, f, i, o.colour), 9) << '\n';
            }
            write_or_throw(dir / grains, d.str());
        }
        std::string arrows;
        if (o.field && v.nx > 0) {
            // Arrows from the cell centres: the mean displacement per snapshot interval, scaled
            // so that the longest is 0.9 of a cell.
            double umax = 0;
            for (std::size_t c = 0; c < v.ux.size(); ++c)
                if (std::isfinite(v.ux[c]) && std::isfinite(v.uy[c]))
                    umax = std::max(umax, std::hypot(v.ux[c], v.uy[c]));
            const double scale = umax > 0 ? 0.9 * v.cell / umax : 0;
            std::ostringstream d;
            for (std::size_t iy = 0; iy < v.ny; ++iy)
                for (std::size_t ix = 0; ix < v.nx; ++ix) {
                    const std::size_t c = iy * v.nx + ix;
                    if (!std::isfinite(v.ux[c]) || !std::isfinite(v.uy[c])) continue;
                    d << text::format_significant((static_cast<double>(ix) + 0.5) * v.cell, 9)
                      << ' '
                      << text::format_significant((static_cast<double>(iy) + 0.5) * v.cell, 9)
                      << ' ' << text::format_significant(scale * v.ux[c], 9) << ' '
                      << text::format_significant(scale * v.uy[c], 9) << '\n';
                }
            if (d.str().empty()) d << "nan nan nan nan\n";
            write_or_throw(dir / field, d.str());
            arrows = ", " + quoted(field) +
                     " using 1:2:3:4 with vectors head filled size screen 0.006,20 lw 1.2 "
                     "lc rgb 'black'";
        }
        s << "set xrange [" << text::format_significant(b.xlo, 9) << ":"
          << text::format_significant(b.xhi, 9) << "]\nset yrange ["
          << text::format_significant(b.ylo, 9) << ":" << text::format_significant(b.yhi, 9)
          << "]\n";
        const std::string base = "plot " + quoted(walls) +
                                 " using 1:2:3 with circles lc rgb 'grey60' fs solid 1.0 "
                                 "noborder, " +
                                 quoted(grains);
        const std::string tail = " using 1:2:3:4 with circles lc palette" + arrows + "\n";
        for (std::size_t k = 0; k < v.frames.size(); ++k) {
            const ViewFrame& f = v.frames[k];
            std::string t;
            if (!v.final_state) {
                char buf[120];
                std::snprintf(buf, sizeof buf, "frame %ld (0 to %zu), t = %.3f s", f.index,
                              v.recorded_frames - 1, f.time);
                t = buf;
            } else {
                t = "final state";
            }
            if (o.field && v.nx > 0) t += ", arrows: mean displacement";
            if (const std::size_t up = above(v, f, b.yhi); up > 0) {
                char buf[120];
                std::snprintf(buf, sizeof buf, ", %zu grain%s above y = %.4g cm not shown (--all)",
                              up, up == 1 ? "" : "s", b.yhi);
                t += buf;
            }
            s << "set title " << lines({titles.at(p), t}) << "\n" << base << " index " << k << tail;
        }
    }
    if (n > 1) s << "unset multiplot\n";
    s << "set output\n";
    const std::string script = "show.gp";
    write_or_throw(dir / script, s.str());
    return script;
}

std::vector<StudyPanel> study_panels(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir + ": no such folder");
    std::vector<StudyPanel> panels;
    const fs::path root(dir);
    const fs::path index = root / L::kIndexCsv;
    if (fs::exists(index, ec)) {
        std::ifstream in(index, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        const std::vector<std::vector<std::string>> rows = text::parse_csv(text.str());
        if (rows.empty()) throw InputError(index.string() + ": empty");
        const std::vector<std::string>& head = rows[0];
        // id, <keys...>, replica, seed, state, ... (docs/studies.md, "Results folder").
        const auto rep = std::find(head.begin(), head.end(), "replica");
        if (head.empty() || head[0] != "id" || rep == head.end())
            throw InputError(index.string() + ":1: expected the header 'id,<keys...>,replica,...'");
        const auto nkeys = static_cast<std::size_t>(rep - head.begin()) - 1;
        std::map<std::vector<std::string>, bool> seen;
        for (std::size_t r = 1; r < rows.size(); ++r) {
            const std::vector<std::string>& row = rows[r];
            if (row.size() < nkeys + 1) continue;
            const std::vector<std::string> key(
                row.begin() + 1, row.begin() + 1 + static_cast<std::ptrdiff_t>(nkeys));
            if (seen[key]) continue;
            const fs::path run = root / L::kRunsDir / row[0] / L::kRunFile;
            if (!fs::exists(run, ec)) continue;
            seen[key] = true;
            std::string title;
            for (std::size_t k = 0; k < nkeys; ++k)
                title.append(k ? "  " : "").append(head[k + 1]).append("=").append(key[k]);
            panels.push_back({run.string(), title.empty() ? row[0] : title});
        }
    } else if (fs::is_directory(root / L::kRunsDir, ec)) {
        std::vector<fs::path> runs;
        for (const auto& e : fs::directory_iterator(root / L::kRunsDir, ec))
            if (fs::exists(e.path() / L::kRunFile, ec)) runs.push_back(e.path());
        std::sort(runs.begin(), runs.end());
        for (const fs::path& p : runs)
            panels.push_back({(p / L::kRunFile).string(), p.filename().string()});
    }
    if (panels.empty())
        throw InputError(dir + ": no complete run (" + std::string(L::kRunsDir) + "/<id>/" +
                         L::kRunFile + ") to show");
    return panels;
}

void draw(const std::vector<RunView>& runs, const std::vector<std::string>& titles,
          const ShowOptions& o, const std::string& out) {
    const GnuplotCheck g = gnuplot_check();
    if (!g.ok) throw InputError("study show needs gnuplot with pngcairo: " + g.reason);
    std::string tmpl = (fs::temp_directory_path() / "gs_show_XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw InputError("cannot make a temporary folder");
    const fs::path work(tmpl);
    struct Cleanup {
        fs::path p;
        ~Cleanup() {
            std::error_code ec;
            fs::remove_all(p, ec);
        }
    } cleanup{work};
    // gnuplot draws into the temporary folder; the picture is checked there and only then
    // copied to out (checked writes), so a failure never leaves a partial file at out.
    const bool movie = runs.size() == 1 && runs[0].frames.size() > 1;
    if (movie && !o.gif) throw InputError(out + ": a movie is an animated GIF, not a PNG");
    const bool gif = o.gif;
    const std::string picture = (work / (gif ? "picture.gif" : "picture.png")).string();
    const std::string script = write_show_script(runs, titles, o, work.string(), picture);
    if (const std::string err = run_gnuplot(work.string(), script); !err.empty()) {
        // gnuplot's own messages (the last lines of its log that are not blank or a caret
        // marker), not just its exit status.
        std::ifstream log(work / (script + ".log"));
        std::vector<std::string> said;
        for (std::string l; std::getline(log, l);)
            if (l.find_first_not_of(" \t\r^") != std::string::npos) said.push_back(l);
        std::string text;
        for (std::size_t k = said.size() > 4 ? said.size() - 4 : 0; k < said.size(); ++k)
            text += (text.empty() ? "" : " | ") + said[k];
        const std::size_t at = err.find("exit status");
        const std::string status =
            at == std::string::npos ? err : err.substr(at, err.find(" |", at) - at);
        throw InputError(out + ": gnuplot failed (" + status + ")" +
                         (text.empty() ? std::string() : ": " + text));
    }
    if (!complete_picture(picture, gif))
        throw InputError(out + ": gnuplot did not write a complete " + (gif ? "GIF" : "PNG"));
    install_file(picture, out);
}

} // namespace gs::analysis
