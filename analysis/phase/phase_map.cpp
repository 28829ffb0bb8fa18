// Phase maps (see phase_map.hpp).
#include "analysis/phase/phase_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <ostream>
#include <random>
#include <set>
#include <sstream>

#include <gsl/gsl_cdf.h>
#include <yaml-cpp/yaml.h>

#include "analysis/flow/indicators.hpp"
#include "analysis/flow/regimes.hpp"
#include "analysis/output/files.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "analysis/run/run_analysis.hpp"
#include "analysis/transitions/crossing.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace gs::analysis {

namespace layout = engine::layout;
namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// The numeric value of a scene key (the axes must be numbers).
double axis_value(const engine::Scene& s, const std::string& key, const std::string& where) {
    const std::string v = engine::canonical_value_of(s, key);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x))
        throw InputError(where + ": phase-map axis '" + key + "' is not a number ('" + v + "')");
    return x;
}

/// The sweep's varied keys, in file order: `vary:` axes, then `zip:` groups' first keys.
std::vector<std::string> varied_keys(const std::string& sweep_text, const std::string& source) {
    std::vector<std::string> out;
    if (sweep_text.empty()) return out;
    YAML::Node root;
    try {
        root = YAML::Load(sweep_text);
    } catch (const YAML::Exception& e) {
        throw InputError(source + ": cannot read YAML: " + e.what());
    }
    if (root["vary"] && root["vary"].IsMap())
        for (const auto& kv : root["vary"])
            out.push_back(kv.first.as<std::string>());
    if (root["zip"] && root["zip"].IsSequence())
        for (const auto& g : root["zip"])
            if (g.IsMap() && g.size() > 0) out.push_back(g.begin()->first.as<std::string>());
    return out;
}

bool log_axis(const std::vector<double>& v) {
    return !v.empty() && v.front() > 0 && v.back() / v.front() >= 4.0;
}

double scale(double x, bool log) {
    return log ? std::log(x) : x;
}
double unscale(double u, bool log) {
    return log ? std::exp(u) : u;
}

/// Zero of the line through (x0, w0), (x1, w1) (w0, w1 of opposite signs).
double zero_between(double x0, double w0, double x1, double w1) {
    return x0 + (x1 - x0) * w0 / (w0 - w1);
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return nan;
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto k = static_cast<std::size_t>(pos);
    if (k + 1 >= v.size()) return v.back();
    return v[k] + (pos - static_cast<double>(k)) * (v[k + 1] - v[k]);
}

} // namespace

double t_quantile(double level, int dof) {
    return gsl_cdf_tdist_Pinv(1.0 - 0.5 * (1.0 - level), static_cast<double>(dof));
}

std::string wall_flow_class(double W, double se, double t_crit) {
    if (!std::isfinite(W)) return "no data";
    if (!std::isfinite(se) || !std::isfinite(t_crit)) return "undetermined";
    if (W < -t_crit * se) return "down";
    if (W > t_crit * se) return "up";
    return "undetermined";
}

PhaseMap analyse_phase_map(const std::string& dir, AnalysisOptions o, std::ostream* log) {
    PhaseMap m;
    m.dir = dir;
    m.out_dir = o.out.empty() ? (fs::path(dir) / layout::kAnalysisDir).string() : o.out;
    m.level = o.phase_level;
    const Discovery d = discover_runs(dir, o.sweep, engine::scene_key_list());
    m.left_out = d.left_out;
    if (d.used.empty()) throw InputError(dir + ": no complete run to analyse");
    std::vector<std::string> axes = o.axes;
    if (axes.empty()) axes = varied_keys(d.sweep_text, dir + "/sweep.yaml");
    if (axes.size() != 2)
        throw InputError(dir + ": a phase map needs two axes (analysis option 'axes: [key, key]'" +
                         " or two varied keys in sweep.yaml), got " + std::to_string(axes.size()));
    for (const std::string& k : axes)
        if (!engine::is_scene_key(k))
            throw InputError(dir + ": phase-map axis '" + k + "' is not a scene key");
    m.key_a = axes[0];
    m.key_b = axes[1];

    // Every point must be one scene up to the seed: keys other than the axes may vary only with
    // them (a zipped partner such as drive.amplitude beside drive.frequency).
    std::map<std::pair<double, double>, std::string> scene_at;
    std::vector<TopologyInput> inputs; // per run, as m.run_values
    std::set<double> as, bs;
    for (const RunRecord& rec : d.used) {
        PhaseRun r;
        r.id = rec.id;
        r.a = axis_value(rec.scene, m.key_a, rec.path);
        r.b = axis_value(rec.scene, m.key_b, rec.path);
        const std::string text = engine::canonical_yaml_without(rec.scene, {"seed"});
        const auto [it, fresh] = scene_at.try_emplace({r.a, r.b}, text);
        if (!fresh && it->second != text)
            throw InputError(rec.path + ": runs at " + m.key_a + " = " + format_g(r.a, 4) + ", " +
                             m.key_b + " = " + format_g(r.b, 4) +
                             " differ in keys other than the seed; a phase map needs one scene "
                             "per grid point (analyse them with kind: sensitivity)");
        // Columns at the same fractions of each run's own width.
        AnalysisOptions ro = o;
        resolve_options(ro, rec.scene);
        RunAnalysis ra = analyse_run(rec, ro);
        r.W = ra.uy_wall;
        r.W_se = ra.uy_wall_se;
        r.S = ra.ind.S;
        r.D = ra.ind.D;
        r.h = ra.h;
        r.width = rec.scene.container.width;
        r.speed = 2 * std::numbers::pi * rec.scene.drive.frequency * rec.scene.drive.amplitude /
                  std::sqrt(r.width * rec.scene.gravity);
        r.regime = ra.ind.regime;
        r.topology = ra.topo.regime;
        r.dominance = ra.topo.dominance;
        inputs.push_back(std::move(ra.topo_in));
        as.insert(r.a);
        bs.insert(r.b);
        m.run_values.push_back(r);
    }
    // Failed runs (stopped by the guard) are counted at their points.
    std::map<std::pair<double, double>, std::pair<int, std::string>> failures;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / layout::kRunsDir)) {
        const fs::path fp = e.path() / layout::kFailedRunFile;
        if (!fs::exists(fp) || fs::exists(e.path() / layout::kRunFile)) continue;
        try {
            engine::io::RunFileReader r(fp.string());
            const engine::Scene s =
                engine::parse_scene(r.read_string(layout::kSceneDataset), fp.string());
            const double a = axis_value(s, m.key_a, fp.string());
            const double b = axis_value(s, m.key_b, fp.string());
            as.insert(a);
            bs.insert(b);
            auto& [n, msg] = failures[{a, b}];
            if (n++ == 0 && r.has_attr(layout::kProvenance, layout::kError))
                msg = r.attr_string(layout::kProvenance, layout::kError);
        } catch (const std::exception&) {
        }
    }
    m.a_values.assign(as.begin(), as.end());
    m.b_values.assign(bs.begin(), bs.end());
    const double z_one = gsl_cdf_ugaussian_Pinv(1.0 - 0.5 * (1.0 - m.level));
    for (const double b : m.b_values)
        for (const double a : m.a_values) {
            PhasePoint p;
            p.a = a;
            p.b = b;
            std::vector<double> W, hl, sp;
            std::map<std::string, int> regimes;
            double single_se = nan;
            std::vector<const TopologyInput*> ins;
            for (std::size_t k = 0; k < m.run_values.size(); ++k) {
                const PhaseRun& r = m.run_values[k];
                if (r.a != a || r.b != b) continue;
                ++p.runs;
                if (ins.empty() ||
                    (inputs[k].nx == ins.front()->nx && inputs[k].ny == ins.front()->ny))
                    ins.push_back(&inputs[k]);
                W.push_back(r.W);
                hl.push_back(r.h / r.width);
                sp.push_back(r.speed);
                ++regimes[r.regime];
                single_se = r.W_se;
            }
            if (const auto it = failures.find({a, b}); it != failures.end()) {
                p.failed = it->second.first;
                p.failure = it->second.second;
            }
            std::tie(p.W, p.W_se) = mean_and_se(W);
            if (p.runs >= 2) {
                p.t_crit = t_quantile(m.level, p.runs - 1);
            } else if (p.runs == 1) { // one seed: its block error and the normal quantile
                p.W_se = single_se;
                p.t_crit = z_one;
            } else {
                p.t_crit = nan;
            }
            p.t = p.W / p.W_se;
            p.wall_flow = wall_flow_class(p.W, p.W_se, p.t_crit);
            if (!ins.empty()) {
                const Topology t =
                    classify_topology(pool_topology_inputs(ins, p.kappa), TopologySpec{});
                p.topology = t.regime;
                p.dominance = t.dominance;
            } else {
                p.kappa = nan;
                p.dominance = nan;
            }
            p.h_over_L = mean_and_se(hl).first;
            p.speed = mean_and_se(sp).first;
            for (const auto& [name, n] : regimes)
                p.regimes += (p.regimes.empty() ? "" : ", ") + name +
                             (regimes.size() > 1 ? " (" + std::to_string(n) + ")" : "");
            m.points.push_back(p);
        }
    m.boundaries = phase_boundaries(m, o.bootstrap, o.bootstrap_seed);
    if (log)
        *log << "phase map: " << m.run_values.size() << " runs on " << m.a_values.size() << " x "
             << m.b_values.size() << " points (" << m.key_a << " x " << m.key_b << "), "
             << m.boundaries.size() << " boundaries\n";
    return m;
}

std::vector<PhaseBoundary> phase_boundaries(const PhaseMap& m, int bootstrap, std::uint64_t seed) {
    std::vector<PhaseBoundary> out;
    std::mt19937_64 rng(seed);
    // Runs' W at a point.
    auto seeds_at = [&](double a, double b) {
        std::vector<double> v;
        for (const PhaseRun& r : m.run_values)
            if (r.a == a && r.b == b && std::isfinite(r.W)) v.push_back(r.W);
        return v;
    };
    auto resampled_mean = [&](const std::vector<double>& v) {
        std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
        double s = 0;
        for (std::size_t k = 0; k < v.size(); ++k)
            s += v[pick(rng)];
        return s / static_cast<double>(v.size());
    };
    for (int along = 0; along < 2; ++along) {
        const std::vector<double>& xs = along == 0 ? m.a_values : m.b_values;
        const std::vector<double>& ys = along == 0 ? m.b_values : m.a_values;
        const bool lg = log_axis(xs);
        for (std::size_t iy = 0; iy < ys.size(); ++iy) {
            // The points of this line that have data, ascending along the axis.
            std::vector<const PhasePoint*> line;
            for (std::size_t ix = 0; ix < xs.size(); ++ix) {
                const PhasePoint* p = along == 0 ? m.at(ix, iy) : m.at(iy, ix);
                if (std::isfinite(p->W)) line.push_back(p);
            }
            for (std::size_t k = 0; k + 1 < line.size(); ++k) {
                const PhasePoint &p0 = *line[k], &p1 = *line[k + 1];
                if (!(p0.W * p1.W < 0)) continue; // no sign change of the seed mean
                PhaseBoundary bd;
                bd.along = along == 0 ? m.key_a : m.key_b;
                bd.at_key = along == 0 ? m.key_b : m.key_a;
                bd.at = ys[iy];
                bd.lo = along == 0 ? p0.a : p0.b;
                bd.hi = along == 0 ? p1.a : p1.b;
                bd.from = p0.wall_flow;
                bd.to = p1.wall_flow;
                bd.decided = bd.from != "undetermined" && bd.to != "undetermined" &&
                             bd.from != "no data" && bd.to != "no data";
                const double u0 = scale(bd.lo, lg), u1 = scale(bd.hi, lg);
                bd.estimate = unscale(zero_between(u0, p0.W, u1, p1.W), lg);
                const std::vector<double> s0 = seeds_at(p0.a, p0.b), s1 = seeds_at(p1.a, p1.b);
                std::vector<double> found;
                if (!s0.empty() && !s1.empty() && bootstrap > 0) {
                    for (int r = 0; r < bootstrap; ++r) {
                        const double w0 = resampled_mean(s0), w1 = resampled_mean(s1);
                        if (w0 * w1 < 0) found.push_back(zero_between(u0, w0, u1, w1));
                    }
                }
                bd.located_fraction =
                    bootstrap > 0 ? static_cast<double>(found.size()) / bootstrap : 0.0;
                bd.q16 = found.empty() ? nan : unscale(quantile(found, 0.16), lg);
                bd.q84 = found.empty() ? nan : unscale(quantile(found, 0.84), lg);
                out.push_back(bd);
            }
        }
    }
    return out;
}

void write_phase_map(PhaseMap& m, bool figures, std::ostream* log) {
    fs::create_directories(m.out_dir);
    auto put = [&](const std::string& name, const std::string& text) {
        write_text(m.files, m.out_dir, name, text);
    };
    const std::string head = analysis_stamp();
    std::ostringstream c;
    c << "# " << head << ", study " << m.dir << "\n"
      << "# per grid point: W = seed mean of u_y at the folded wall column over the bed (cm per "
         "snapshot interval, < 0 down along the walls), its seed standard error (one run: its "
         "block error), t = W / se, the two-sided t quantile at level "
      << format_g(m.level, 4)
      << " and the class; h_over_L, speed = A 2 pi f / sqrt(L g) seed means\n"
      << m.key_a << "," << m.key_b
      << ",runs,failed,W,W_se,t,t_crit,wall_flow,h_over_L,speed,regimes,topology,dominance,"
         "kappa\n";
    for (const PhasePoint& p : m.points)
        c << format_g(p.a, 4) << "," << format_g(p.b, 4) << "," << p.runs << "," << p.failed << ","
          << format_g(p.W, 4) << "," << format_g(p.W_se, 4) << "," << format_g(p.t, 4) << ","
          << format_g(p.t_crit, 4) << "," << p.wall_flow << "," << format_g(p.h_over_L, 4) << ","
          << format_g(p.speed, 4) << ",\"" << p.regimes << "\"," << p.topology << ","
          << format_g(p.dominance, 4) << "," << format_g(p.kappa, 4) << "\n";
    put("phase.csv", c.str());

    std::ostringstream r;
    r << "# " << head << ", study " << m.dir << "\n"
      << "run," << m.key_a << "," << m.key_b
      << ",W,W_se,S,D,surface,width,speed,regime,topology,dominance\n";
    for (const PhaseRun& v : m.run_values)
        r << v.id << "," << format_g(v.a, 4) << "," << format_g(v.b, 4) << "," << format_g(v.W, 4)
          << "," << format_g(v.W_se, 4) << "," << format_g(v.S, 4) << "," << format_g(v.D, 4) << ","
          << format_g(v.h, 4) << "," << format_g(v.width, 4) << "," << format_g(v.speed, 4) << ",\""
          << v.regime << "\"," << v.topology << "," << format_g(v.dominance, 4) << "\n";
    put("phase_runs.csv", r.str());

    std::ostringstream b;
    b << "# " << head << ", study " << m.dir << "\n"
      << "# boundaries: a sign change of the seed-mean W between neighbours along one axis, "
         "located linearly in the axis' log (linear for an axis spanning less than a factor 4); "
         "q16, q84 from a bootstrap over seeds, counting only the resamples that still change "
         "sign (located_fraction)\n"
      << "along,at_key,at,lo,hi,estimate,q16,q84,located_fraction,from,to,decided\n";
    for (const PhaseBoundary& x : m.boundaries)
        b << x.along << "," << x.at_key << "," << format_g(x.at, 4) << "," << format_g(x.lo, 4)
          << "," << format_g(x.hi, 4) << "," << format_g(x.estimate, 4) << "," << format_g(x.q16, 4)
          << "," << format_g(x.q84, 4) << "," << format_g(x.located_fraction, 4) << "," << x.from
          << "," << x.to << "," << (x.decided ? 1 : 0) << "\n";
    put("phase_boundaries.csv", b.str());

    // The figure: classes on the grid, boundaries along the first axis with their intervals.
    m.figures_note.clear();
    if (figures) {
        const GnuplotCheck g = gnuplot_check();
        if (!g.ok) {
            m.figures_note = "figures skipped: " + g.reason;
        } else {
            std::ostringstream dat;
            for (const PhasePoint& p : m.points) {
                const int cls = p.wall_flow == "down" ? 0 : p.wall_flow == "up" ? 1 : 2;
                if (p.runs > 0) dat << p.a << " " << p.b << " " << cls << "\n";
            }
            put("phase_map.dat", dat.str());
            std::ostringstream bd;
            for (const PhaseBoundary& x : m.boundaries) {
                if (x.along != m.key_a) continue;
                bd << x.estimate << " " << x.at << " "
                   << (std::isfinite(x.q16) ? x.q16 : x.estimate) << " "
                   << (std::isfinite(x.q84) ? x.q84 : x.estimate) << "\n";
            }
            put("phase_boundaries.dat", bd.str() + "\n");
            const bool lga = log_axis(m.a_values), lgb = log_axis(m.b_values);
            // Ranges a little beyond the grid (a factor on a log axis, a fraction otherwise), and
            // each row's mean h/L and drive speed written beside it.
            auto range = [](const std::vector<double>& v, bool lg) {
                const double lo = v.front(), hi = v.back();
                const double pad = lg ? 0 : 0.08 * (hi - lo > 0 ? hi - lo : std::abs(lo) + 1);
                std::ostringstream r;
                r << "[" << (lg ? lo / 1.4 : lo - pad) << ":" << (lg ? hi * 1.4 : hi + pad) << "]";
                return r.str();
            };
            // A log axis spanning less than a decade gets at most one automatic tick label:
            // label the grid values instead.
            auto grid_tics = [](const char* axis, const std::vector<double>& v, bool lg) {
                std::ostringstream t;
                if (!lg || v.size() < 2 || v.back() >= 10 * v.front()) return t.str();
                t << "set " << axis << "tics (";
                for (std::size_t k = 0; k < v.size(); ++k)
                    t << (k ? ", " : "") << "'" << format_g(v[k], 4) << "' " << v[k];
                t << ")\n";
                return t.str();
            };
            std::ostringstream gp;
            gp << "set terminal pngcairo size 900,640 font 'sans,11' noenhanced\n"
               << "set output 'phase_map.png'\n"
               << (lga ? "set logscale x\n" : "") << (lgb ? "set logscale y\n" : "")
               << "set xrange " << range(m.a_values, lga) << "\nset yrange "
               << range(m.b_values, lgb) << "\n"
               << grid_tics("x", m.a_values, lga) << grid_tics("y", m.b_values, lgb)
               << "set xlabel '" << m.key_a << "'\nset ylabel '" << m.key_b << "'\n"
               << "set rmargin 28\n";
            for (std::size_t ib = 0; ib < m.b_values.size(); ++ib) {
                double hl = 0, sp = 0;
                int n = 0;
                for (std::size_t ia = 0; ia < m.a_values.size(); ++ia) {
                    const PhasePoint& p = *m.at(ia, ib);
                    if (!std::isfinite(p.h_over_L)) continue;
                    hl += p.h_over_L;
                    sp += p.speed;
                    ++n;
                }
                if (n > 0)
                    gp << "set label " << ib + 1 << " sprintf('h/L %.2f, v* %.2f', " << hl / n
                       << ", " << sp / n << ") at graph 1.02, first " << m.b_values[ib]
                       << " left\n";
            }
            gp << "set title 'wall flow at the column x = 0.1 L (" << format_g(100 * m.level, 4)
               << " % t-test over seeds)'\n"
               << "set key below horizontal\n"
               << "plot 'phase_map.dat' using 1:($3==0?$2:1/0) with points pt 7 ps 2.2 lc rgb "
                  "'#2166ac' title 'down (bulk rolls)', \\\n"
               << "     'phase_map.dat' using 1:($3==1?$2:1/0) with points pt 7 ps 2.2 lc rgb "
                  "'#b2182b' title 'up (surface-type rolls)', \\\n"
               << "     'phase_map.dat' using 1:($3==2?$2:1/0) with points pt 6 ps 2.2 lc rgb "
                  "'#777777' title 'undetermined', \\\n"
               << "     'phase_boundaries.dat' using 1:2:3:4 with xerrorbars pt 2 ps 1.5 lc "
                  "rgb 'black' title 'boundary (16-84 %)'\n";
            put("phase_map.gp", gp.str());
            const std::string err = run_gnuplot(m.out_dir, "phase_map.gp");
            if (!err.empty())
                m.figures_note = "phase_map.png: " + err;
            else if (is_png((fs::path(m.out_dir) / "phase_map.png").string()))
                m.files.push_back((fs::path(m.out_dir) / "phase_map.png").string());
        }
    }

    std::ostringstream md;
    md << "# Phase map: " << m.dir << "\n\n"
       << head << ". Axes `" << m.key_a << "` (columns) and `" << m.key_b << "` (rows); "
       << m.run_values.size() << " complete runs.\n\n"
       << "Class of each point: the seed mean W of u_y at the folded wall column (x = 0.1 L, "
          "from the bottom layer to the top band) is 'down' (the paper's high-damping bulk "
          "rolls) or 'up' (grains rising at the walls, the low-damping pattern) when |W| exceeds "
          "t se, with se the seed standard error and t the two-sided Student quantile at level "
       << format_g(m.level, 4)
       << " for n - 1 degrees of freedom (one seed: its block error and the normal quantile); "
          "'undetermined' otherwise. Each cell: class, W ± se, h/L; then the roll regime from "
          "the topology of the seed-pooled stream function (docs/analysis.md, \"Roll cells and "
          "regime\"). The seeds' column regimes and the dominance Q are in `phase.csv`.\n\n| "
       << m.key_b << " \\ " << m.key_a << " |";
    for (const double a : m.a_values)
        md << " " << format_g(a, 4) << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < m.a_values.size(); ++k)
        md << "---|";
    md << "\n";
    for (std::size_t ib = 0; ib < m.b_values.size(); ++ib) {
        md << "| " << format_g(m.b_values[ib], 4) << " |";
        for (std::size_t ia = 0; ia < m.a_values.size(); ++ia) {
            const PhasePoint& p = *m.at(ia, ib);
            if (p.runs == 0) {
                md << " (" << p.failed << " failed) |";
                continue;
            }
            md << " " << p.wall_flow << " " << format_g(p.W, 4) << " ± " << format_g(p.W_se, 4)
               << ", h/L " << format_g(p.h_over_L, 2) << "; " << p.topology
               << (p.failed ? " (+failed)" : "") << " |";
        }
        md << "\n";
    }
    md << "\n## Boundaries\n\nA sign change of W between neighbours, located linearly in the "
          "log of the axis, with the 16-84 % range of a bootstrap over seeds (the fraction of "
          "resamples that still change sign beside it). 'decided': both neighbours' classes are "
          "decided.\n\n| along | at | bracket | estimate | 16-84 % | located | from → to | "
          "decided |\n|---|---|---|---|---|---|---|---|\n";
    for (const PhaseBoundary& x : m.boundaries)
        md << "| " << x.along << " | " << x.at_key << " = " << format_g(x.at, 4) << " | "
           << format_g(x.lo, 4) << " – " << format_g(x.hi, 4) << " | " << format_g(x.estimate, 4)
           << " | " << format_g(x.q16, 4) << " – " << format_g(x.q84, 4) << " | "
           << format_g(100 * x.located_fraction, 3) << " % | " << x.from << " → " << x.to << " | "
           << (x.decided ? "yes" : "no") << " |\n";
    if (m.boundaries.empty()) md << "| none | | | | | | | |\n";
    bool any = false;
    for (const PhasePoint& p : m.points)
        if (p.failed > 0) {
            if (!any) md << "\nGuard stops:\n\n";
            any = true;
            md << "- " << m.key_a << " = " << format_g(p.a, 4) << ", " << m.key_b << " = "
               << format_g(p.b, 4) << ": " << p.failed << " run(s); first: " << p.failure << "\n";
        }
    if (!m.left_out.empty()) {
        md << "\nLeft out:\n\n";
        for (const LeftOut& l : m.left_out)
            md << "- " << l.path << ": " << l.reason << "\n";
    }
    if (!m.figures_note.empty()) md << "\n" << m.figures_note << "\n";
    put("report.md", md.str());
    if (log) *log << "phase map written to " << m.out_dir << "\n";
}

} // namespace gs::analysis
