// The history-matching pictures' data and scripts (figures.hpp).
#include "analysis/emulate/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "engine/text/number.hpp"

namespace gs::analysis {

namespace {

/// 10 significant digits: the emulator-against-run data, whose differences are checked.
std::string num10(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

/// A name for a CSV cell and a gnuplot string: commas and quotes replaced.
std::string plain(std::string s) {
    for (char& c : s)
        if (c == ',' || c == '\'' || c == '"') c = ';';
    return s;
}

int cell(double v, const CalibrationFactor& f, int n) {
    const double t = (v - f.lo) / (f.hi - f.lo);
    return std::clamp(static_cast<int>(std::floor(t * n)), 0, n - 1);
}

double centre(const CalibrationFactor& f, int i, int n) {
    return f.lo + (i + 0.5) * (f.hi - f.lo) / n;
}

} // namespace

std::vector<double> constraint_scores(const std::vector<std::vector<double>>& candidates,
                                      const std::vector<double>& implausibility,
                                      const std::vector<CalibrationFactor>& factors, double cut,
                                      int bins) {
    const double cap = 2 * cut;
    std::vector<double> out;
    for (std::size_t j = 0; j < factors.size(); ++j) {
        std::vector<double> lowest(static_cast<std::size_t>(bins), cap);
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            const auto b = static_cast<std::size_t>(cell(candidates[i][j], factors[j], bins));
            lowest[b] = std::min(lowest[b], std::min(implausibility[i], cap));
        }
        out.push_back(std::accumulate(lowest.begin(), lowest.end(), 0.0) / bins);
    }
    return out;
}

JudgedCandidates judge_candidates(const HistoryMatch& hm,
                                  const std::vector<CalibrationFactor>& factors,
                                  const HistoryMatchSpec& spec, int wave, int level) {
    JudgedCandidates j;
    j.wave = wave;
    j.level = level;
    j.cut = hm.cut;
    j.points = nroy_candidates(factors, spec, wave, level);
    j.target_implausibility.reserve(j.points.size());
    j.implausibility.reserve(j.points.size());
    for (const auto& c : j.points) {
        j.target_implausibility.push_back(hm.target_implausibility(level, c, wave));
        j.implausibility.push_back(largest_implausibility(j.target_implausibility.back()));
    }
    return j;
}

ImplausibilityMap implausibility_map(const HistoryMatch& hm,
                                     const std::vector<CalibrationFactor>& factors,
                                     const HistoryMatchSpec& spec, int wave, int level, int bins) {
    return implausibility_map(judge_candidates(hm, factors, spec, wave, level), factors, bins);
}

ImplausibilityMap implausibility_map(const JudgedCandidates& judged,
                                     const std::vector<CalibrationFactor>& factors, int bins) {
    ImplausibilityMap m;
    m.wave = judged.wave;
    m.level = judged.level;
    const std::vector<std::vector<double>>& cand = judged.points;
    const std::vector<double>& I = judged.implausibility;
    const double cut = judged.cut;
    m.scores = constraint_scores(cand, I, factors, cut);
    std::vector<std::size_t> order(factors.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return m.scores[a] > m.scores[b]; });
    m.fx = order[0];
    m.fy = order.size() > 1 ? order[1] : order[0];
    m.nx = bins;
    m.ny = m.fy == m.fx ? 1 : bins;
    const auto cells = static_cast<std::size_t>(m.nx * m.ny);
    m.count.assign(cells, 0);
    m.min_implausibility.assign(cells, std::numeric_limits<double>::infinity());
    std::vector<int> kept(cells, 0);
    for (std::size_t i = 0; i < cand.size(); ++i) {
        const int ix = cell(cand[i][m.fx], factors[m.fx], m.nx);
        const int iy = m.ny == 1 ? 0 : cell(cand[i][m.fy], factors[m.fy], m.ny);
        const auto k = static_cast<std::size_t>(ix * m.ny + iy);
        ++m.count[k];
        m.min_implausibility[k] = std::min(m.min_implausibility[k], I[i]);
        const bool in = I[i] <= cut;
        kept[k] += in;
        m.kept += in;
    }
    m.candidates = static_cast<int>(cand.size());
    m.depth.assign(cells, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < cells; ++k) {
        if (m.count[k] == 0)
            m.min_implausibility[k] = std::numeric_limits<double>::quiet_NaN();
        else
            m.depth[k] = static_cast<double>(kept[k]) / m.count[k];
    }
    return m;
}

std::string map_csv(const ImplausibilityMap& m, const std::vector<CalibrationFactor>& factors,
                    const std::vector<std::string>& labels) {
    std::ostringstream s;
    s << "# wave " << m.wave << ", level " << m.level + 1 << ": " << m.candidates << " candidates, "
      << m.kept << " non-implausible; the two most constraining factors x = " << plain(labels[m.fx])
      << ", y = " << plain(labels[m.fy]) << " (scores";
    for (std::size_t j = 0; j < factors.size(); ++j)
        s << (j ? "; " : " ") << plain(labels[j]) << " "
          << text::format_significant(m.scores[j], 6, "NaN");
    s << ")\n";
    s << "x,y,candidates,min_implausibility,optical_depth\n";
    for (int ix = 0; ix < m.nx; ++ix)
        for (int iy = 0; iy < m.ny; ++iy) {
            const auto k = static_cast<std::size_t>(ix * m.ny + iy);
            s << text::format_significant(centre(factors[m.fx], ix, m.nx), 6, "NaN") << ","
              << (m.ny == 1 ? "0"
                            : text::format_significant(centre(factors[m.fy], iy, m.ny), 6, "NaN"))
              << "," << m.count[k] << ","
              << text::format_significant(m.min_implausibility[k], 6, "NaN") << ","
              << text::format_significant(m.depth[k], 6, "NaN") << "\n";
        }
    return s.str();
}

std::string map_gnuplot(const ImplausibilityMap& m, const std::vector<CalibrationFactor>& factors,
                        const std::vector<std::string>& labels, double cut, const std::string& csv,
                        const std::string& png, const std::string& title) {
    const CalibrationFactor& fx = factors[m.fx];
    const CalibrationFactor& fy = factors[m.fy];
    const std::string cap = text::format_significant(2 * cut, 6, "NaN");
    std::ostringstream g;
    g << "set terminal pngcairo size 1200,520 font 'sans,10' noenhanced\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\nset key autotitle columnhead\n"
      << "set multiplot layout 1,2 title '" << plain(title) << "'\n"
      << "set xlabel '" << plain(labels[m.fx]) << "'\n"
      << "set xrange [" << text::format_significant(fx.lo, 6, "NaN") << ":"
      << text::format_significant(fx.hi, 6, "NaN") << "]\n";
    if (m.ny == 1) { // one factor: the profiles
        g << "set yrange [0:" << cap << "]\nset ylabel 'minimum implausibility'\n"
          << "set title 'minimum implausibility (cut " << text::format_significant(cut, 6, "NaN")
          << ")'\n"
          << "plot '" << csv << "' using 1:($4>" << cap << "?" << cap
          << ":$4) with histeps notitle, " << text::format_significant(cut, 6, "NaN")
          << " with lines dt 2 notitle\n"
          << "set yrange [0:1.05]\nset ylabel 'optical depth'\n"
          << "set title 'optical depth: share of candidates with I <= "
          << text::format_significant(cut, 6, "NaN") << "'\n"
          << "plot '" << csv << "' using 1:5 with histeps notitle\n";
    } else {
        g << "set ylabel '" << plain(labels[m.fy]) << "'\n"
          << "set yrange [" << text::format_significant(fy.lo, 6, "NaN") << ":"
          << text::format_significant(fy.hi, 6, "NaN") << "]\n"
          << "set cbrange [0:" << cap
          << "]\n"
          // Green below the cut, red above it; the cut is the scale's middle.
          << "set palette defined (0 '#1a9850', 0.5 '#ffffbf', 1 '#d73027')\n"
          << "set title 'minimum implausibility (cut " << text::format_significant(cut, 6, "NaN")
          << " at mid-scale; white: no "
          << "candidate)'\n"
          << "plot '" << csv << "' using 1:2:($4>" << cap << "?" << cap
          << ":$4) with image notitle\n"
          << "set cbrange [0:1]\nset palette defined (0 'white', 1 '#08306b')\n"
          << "set title 'optical depth: share of candidates with I <= "
          << text::format_significant(cut, 6, "NaN") << "'\n"
          << "plot '" << csv << "' using 1:2:5 with image notitle\n";
    }
    g << "unset multiplot\n";
    return g.str();
}

namespace {

/// The wave's fitted emulators' (level, target) pairs, in level-major order.
std::vector<std::pair<std::size_t, std::size_t>> panels(const HistoryMatch& hm, int wave) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    if (wave < 1 || wave > static_cast<int>(hm.waves.size())) return out;
    const WaveReport& r = hm.waves[static_cast<std::size_t>(wave - 1)];
    for (std::size_t l = 0; l < r.validation.size(); ++l)
        for (std::size_t t = 0; t < r.validation[l].size(); ++t)
            if (!r.validation[l][t].y.empty()) out.emplace_back(l, t);
    return out;
}

} // namespace

std::string loo_csv(const HistoryMatch& hm, int wave, const std::vector<std::string>& level_names,
                    const std::vector<std::string>& target_names) {
    std::ostringstream s;
    s << "# wave " << wave
      << ": each fitted emulator's leave-one-out prediction of its training points (a "
         "transition target's: every gamma_n of a design point left out together); loo_sd is "
         "the emulator's, noise_sd the run's; z = (run - loo_mean) / sqrt(loo_sd^2 + "
         "noise_sd^2)\n";
    s << "panel,level,target,point,run,loo_mean,loo_sd,noise_sd,z,passed\n";
    const auto ps = panels(hm, wave);
    for (std::size_t p = 0; p < ps.size(); ++p) {
        const auto [l, t] = ps[p];
        const WaveReport& r = hm.waves[static_cast<std::size_t>(wave - 1)];
        const LooDiagnostics& d = r.validation[l][t];
        for (std::size_t i = 0; i < d.y.size(); ++i)
            s << p + 1 << "," << plain(level_names[l]) << "," << plain(target_names[t]) << ","
              << i + 1 << "," << num10(d.y[i]) << "," << num10(d.mean[i]) << "," << num10(d.sd[i])
              << "," << num10(d.noise_sd[i]) << "," << num10(d.z[i]) << ","
              << (r.used[l][t] ? 1 : 0) << "\n";
    }
    return s.str();
}

std::string loo_gnuplot(const HistoryMatch& hm, int wave,
                        const std::vector<std::string>& level_names,
                        const std::vector<std::string>& target_names, const std::string& csv,
                        const std::string& png) {
    const auto ps = panels(hm, wave);
    if (ps.empty()) return "";
    const int n = static_cast<int>(ps.size());
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const int rows = (n + cols - 1) / cols;
    std::ostringstream g;
    g << "set terminal pngcairo size " << 420 * cols << "," << 380 * rows
      << " font 'sans,9' noenhanced\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\nset key autotitle columnhead\n"
      << "set multiplot layout " << rows << "," << cols << " title 'wave " << wave
      << ": emulator (leave-one-out, +- 2 sd) against the runs'\n"
      << "set xlabel 'run value'\nset ylabel 'emulator'\nset size ratio -1\n";
    const WaveReport& r = hm.waves[static_cast<std::size_t>(wave - 1)];
    for (int p = 0; p < n; ++p) {
        const auto [l, t] = ps[static_cast<std::size_t>(p)];
        const std::string sel = "($1==" + std::to_string(p + 1) + "?";
        g << "set title '" << plain(level_names[l]) << ": " << plain(target_names[t])
          << (r.used[l][t] ? " (valid)" : " (not valid)") << "'\n"
          << "plot '" << csv << "' using " << sel << "$5:1/0):" << sel
          << "$6:1/0):(2*sqrt($7**2+$8**2)) with yerrorbars pt 7 ps 0.5 notitle, x with lines "
             "lc 'grey' notitle\n";
    }
    g << "unset multiplot\n";
    return g.str();
}

TargetCompatibility target_compatibility(const HistoryMatch& hm,
                                         const std::vector<CalibrationFactor>& factors,
                                         const HistoryMatchSpec& spec, int wave, int level) {
    return target_compatibility(judge_candidates(hm, factors, spec, wave, level));
}

TargetCompatibility target_compatibility(const JudgedCandidates& judged) {
    TargetCompatibility tc;
    tc.wave = judged.wave;
    tc.level = judged.level;
    const std::size_t T =
        judged.target_implausibility.empty() ? 0 : judged.target_implausibility.front().size();
    tc.judged.assign(T, false);
    tc.kept.assign(T, std::vector<double>(T, 0.0));
    tc.stops.assign(T, 0.0);
    tc.candidates = static_cast<int>(judged.points.size());
    if (judged.points.empty()) return tc;
    std::vector<std::vector<int>> kept(T, std::vector<int>(T, 0));
    std::vector<int> stops(T, 0);
    int all = 0;
    std::vector<bool> in(T);
    for (const std::vector<double>& I : judged.target_implausibility) {
        std::size_t worst = T;
        for (std::size_t t = 0; t < T; ++t) {
            tc.judged[t] = tc.judged[t] || !std::isnan(I[t]);
            in[t] = std::isnan(I[t]) || I[t] <= judged.cut;
            if (!std::isnan(I[t]) && (worst == T || I[t] > I[worst])) worst = t;
        }
        bool every = true;
        for (std::size_t a = 0; a < T; ++a) {
            every = every && in[a];
            for (std::size_t b = a; b < T; ++b)
                kept[a][b] += in[a] && in[b];
        }
        all += every;
        if (!every) ++stops[worst];
    }
    const auto n = static_cast<double>(judged.points.size());
    for (std::size_t a = 0; a < T; ++a) {
        for (std::size_t b = a; b < T; ++b)
            tc.kept[a][b] = tc.kept[b][a] = kept[a][b] / n;
        tc.stops[a] = stops[a] / n;
    }
    tc.kept_all = all / n;
    return tc;
}

std::string compatibility_csv(const std::vector<TargetCompatibility>& levels,
                              const std::vector<std::string>& level_names,
                              const std::vector<std::string>& target_names) {
    const auto n6 = [](double v) { return text::format_significant(v, 6, "NaN"); };
    std::ostringstream s;
    s << "# which target rules out which part of each level's box, and which pairs cannot be met "
         "together (docs/calibration.md, \"Figures\"): shares of the wave's whole-box candidates "
         "kept by each target alone and by each pair; stops_a: the share ruled out with target "
         "a's implausibility the largest\n";
    s << "wave,level,target_a,target_b,judged_a,judged_b,kept_a,kept_b,kept_both,independent,"
         "stops_a,kept_all\n";
    for (const TargetCompatibility& tc : levels) {
        const std::size_t T = tc.judged.size();
        for (std::size_t a = 0; a < T; ++a)
            for (std::size_t b = a; b < T; ++b)
                s << tc.wave << "," << plain(level_names[static_cast<std::size_t>(tc.level)]) << ","
                  << plain(target_names[a]) << "," << plain(target_names[b]) << ","
                  << (tc.judged[a] ? 1 : 0) << "," << (tc.judged[b] ? 1 : 0) << ","
                  << n6(tc.kept[a][a]) << "," << n6(tc.kept[b][b]) << "," << n6(tc.kept[a][b])
                  << "," << n6(tc.kept[a][a] * tc.kept[b][b]) << "," << n6(tc.stops[a]) << ","
                  << n6(tc.kept_all) << "\n";
    }
    return s.str();
}

std::string nroy_csv(const HistoryMatch& hm, const std::vector<std::string>& level_names) {
    std::ostringstream s;
    s << "# the share of the space not ruled out yet after each wave, pooled and per level\n";
    s << "wave,nroy";
    for (const std::string& l : level_names)
        s << ",nroy_" << plain(l);
    s << "\n";
    for (const WaveReport& r : hm.waves) {
        s << r.wave << "," << text::format_significant(r.fraction, 6, "NaN");
        for (double f : r.level_fraction)
            s << "," << text::format_significant(f, 6, "NaN");
        s << "\n";
    }
    return s.str();
}

std::string nroy_gnuplot(const std::vector<std::string>& level_names, int waves,
                         const std::string& csv, const std::string& png) {
    std::ostringstream g;
    g << "set terminal pngcairo size 700,480 font 'sans,10' noenhanced\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\nset key autotitle columnhead\n"
      << "set xlabel 'wave'\nset ylabel 'share of the space not ruled out yet'\n"
      << "set yrange [0:1.05]\nset xtics 1\nset key top right\n"
      << "set xrange [0.5:" << waves << ".5]\n"
      << "plot '" << csv << "' using 1:2 with linespoints lw 2 pt 7 title 'all levels'";
    if (level_names.size() > 1)
        for (std::size_t l = 0; l < level_names.size(); ++l)
            g << ", '' using 1:" << l + 3 << " with linespoints pt 6 title '"
              << plain(level_names[l]) << "'";
    g << "\n";
    return g.str();
}

} // namespace gs::analysis
