// Accuracy and cost studies (see accuracy.hpp; README, "Accuracy and cost").
#include "analysis/accuracy/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "analysis/fields/surface.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "analysis/profiles/profiles.hpp"
#include "analysis/report/files.hpp"
#include "analysis/transitions/indicators.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace fs = std::filesystem;
using engine::io::RunFileReader;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) {
    return format_g(v, 6);
}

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
                           const std::string& fallback = "") {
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

/// The run folders of dir/runs, sorted.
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

/// Least-squares slope of ln y against ln x (points with y > floor only); NaN if < 3 points.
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

/// Renders the figures (script + data already written) if gnuplot is usable.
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

} // namespace

// ---------------------------------------------------------------------------------------------
// Collision level

bool is_collision_study(const std::string& dir) {
    const fs::path runs = fs::path(dir) / layout::kRunsDir;
    if (!fs::is_directory(runs)) return false;
    for (const fs::path& f : run_folders(dir)) {
        const fs::path rp = f / layout::kRunFile;
        if (!fs::exists(rp)) continue;
        try {
            RunFileReader r(rp.string());
            if (complete(r)) return r.has(layout::kCollision);
        } catch (const std::exception&) {
        }
    }
    return false;
}

CollisionStudy analyse_collisions(const std::string& dir) {
    CollisionStudy c;
    c.dir = dir;
    for (const fs::path& f : run_folders(dir)) {
        const fs::path rp = f / layout::kRunFile;
        if (!fs::exists(rp)) {
            c.left_out.push_back({f.string(), fs::exists(f / layout::kFailedRunFile)
                                                  ? "failed run (run.failed.h5)"
                                                  : "no run.h5 in the run folder"});
            continue;
        }
        try {
            RunFileReader r(rp.string());
            if (!complete(r)) {
                c.left_out.push_back({rp.string(), "not a result: /provenance complete != 1"});
                continue;
            }
            const std::string g = layout::kCollision;
            if (!r.has(g)) {
                c.left_out.push_back({rp.string(), "not a collision probe (no " + g + ")"});
                continue;
            }
            CollisionRow row;
            row.id = attr_string_or(r, layout::kProvenance, layout::kRunId, f.filename().string());
            row.integrator = attr_string_or(r, layout::kParameters, layout::kIntegrator);
            row.gamma_n = r.attr_double(layout::kParameters, layout::kGammaN);
            row.dt = r.attr_double(g, "dt");
            row.r1 = r.attr_double(g, "r1");
            row.r2 = r.attr_double(g, "r2");
            row.wall = r.attr_int(g, "wall") != 0;
            row.eps = r.attr_double(g, "eps");
            row.eps_exact = r.attr_double(g, "eps_exact");
            row.eps_error = r.attr_double(g, "eps_error");
            row.contact_time = r.attr_double(g, "contact_time");
            row.contact_time_exact = r.attr_double(g, "contact_time_exact");
            row.contact_time_error = r.attr_double(g, "contact_time_error");
            row.steps = r.attr_double(g, "steps");
            row.seconds_per_collision = r.attr_double(g, "seconds_per_collision");
            c.rows.push_back(row);
        } catch (const std::exception& e) {
            c.left_out.push_back({rp.string(), std::string("unreadable: ") + e.what()});
        }
    }
    if (c.rows.empty()) throw InputError(dir + ": no complete collision-probe run to analyse");
    std::sort(c.rows.begin(), c.rows.end(), [](const CollisionRow& a, const CollisionRow& b) {
        return std::tie(a.integrator, a.gamma_n, a.r1, a.r2, a.wall, a.dt) <
               std::tie(b.integrator, b.gamma_n, b.r1, b.r2, b.wall, b.dt);
    });

    // Orders per case.
    std::map<std::tuple<std::string, double, double, double, bool>,
             std::vector<const CollisionRow*>>
        cases;
    for (const CollisionRow& r : c.rows)
        cases[{r.integrator, r.gamma_n, r.r1, r.r2, r.wall}].push_back(&r);
    for (const auto& [key, rows] : cases) {
        std::vector<double> x, ye, yt;
        for (const CollisionRow* r : rows) {
            if (r->dt > c.fit_dt_max * (1 + 1e-9)) continue;
            x.push_back(r->dt);
            ye.push_back(std::abs(r->eps_error));
            yt.push_back(std::abs(r->contact_time_error));
        }
        OrderFit o;
        std::tie(o.integrator, o.gamma_n, o.r1, o.r2, o.wall) = key;
        int used_t = 0;
        o.order_eps = loglog_slope(x, ye, o.points);
        o.order_contact_time = loglog_slope(x, yt, used_t);
        c.fits.push_back(o);
    }

    // Worst case per (integrator, dt).
    std::map<std::pair<std::string, double>, std::vector<const CollisionRow*>> by_step;
    for (const CollisionRow& r : c.rows)
        by_step[{r.integrator, r.dt}].push_back(&r);
    for (const auto& [key, rows] : by_step) {
        StepSummary s;
        s.integrator = key.first;
        s.dt = key.second;
        s.cases = static_cast<int>(rows.size());
        std::vector<double> st, sec;
        for (const CollisionRow* r : rows) {
            if (std::abs(r->eps_error) > s.max_eps_error) {
                s.max_eps_error = std::abs(r->eps_error);
                s.worst = std::string(r->wall ? "wall" : "pair") + " R = " + num(r->r1) + "/" +
                          num(r->r2) + ", gamma_n = " + num(r->gamma_n);
            }
            s.max_contact_time_error =
                std::max(s.max_contact_time_error, std::abs(r->contact_time_error));
            st.push_back(r->steps);
            sec.push_back(r->seconds_per_collision);
        }
        s.median_steps = median(st);
        s.median_seconds = median(sec);
        c.steps.push_back(s);
    }
    return c;
}

void write_collision_study(CollisionStudy& c, const std::string& out_dir, bool figures,
                           std::ostream* log) {
    c.out_dir = out_dir.empty() ? (fs::path(c.dir) / layout::kAnalysisDir).string() : out_dir;
    fs::create_directories(c.out_dir);
    const std::string head = "# grainshake " + std::string(engine::build::version) + " (" +
                             std::string(engine::build::git_revision) + "), " + utc_now() +
                             ", study " + c.dir + "\n";
    {
        std::ostringstream o;
        o << head
          << "# one head-on collision per run vs the exact ODE; eps_error = eps - eps_exact, "
             "contact_time_error relative; seconds: median of the timed repetitions\n"
          << "id,integrator,dt,gamma_n,r1,r2,wall,eps,eps_exact,eps_error,contact_time,"
             "contact_time_exact,contact_time_error,steps,seconds_per_collision\n";
        for (const CollisionRow& r : c.rows)
            o << r.id << "," << r.integrator << "," << num(r.dt) << "," << num(r.gamma_n) << ","
              << num(r.r1) << "," << num(r.r2) << "," << (r.wall ? 1 : 0) << "," << num(r.eps)
              << "," << num(r.eps_exact) << "," << sci(r.eps_error) << "," << num(r.contact_time)
              << "," << num(r.contact_time_exact) << "," << sci(r.contact_time_error) << ","
              << num(r.steps) << "," << sci(r.seconds_per_collision) << "\n";
        write_text(c.files, c.out_dir, "collisions.csv", o.str());
    }
    {
        std::ostringstream o;
        o << head << "# observed order: least-squares slope of ln|error| vs ln dt over dt <= "
          << num(c.fit_dt_max) << " s (points with |error| > 1e-12)\n"
          << "integrator,gamma_n,r1,r2,wall,order_eps,order_contact_time,points\n";
        for (const OrderFit& f : c.fits)
            o << f.integrator << "," << num(f.gamma_n) << "," << num(f.r1) << "," << num(f.r2)
              << "," << (f.wall ? 1 : 0) << "," << num(f.order_eps) << ","
              << num(f.order_contact_time) << "," << f.points << "\n";
        write_text(c.files, c.out_dir, "orders.csv", o.str());
    }
    {
        std::ostringstream o;
        o << head << "# worst case over all collision cases at each (integrator, dt)\n"
          << "integrator,dt,cases,max_abs_eps_error,max_abs_contact_time_error,worst_case,"
             "median_steps,median_seconds_per_collision\n";
        for (const StepSummary& s : c.steps)
            o << s.integrator << "," << num(s.dt) << "," << s.cases << "," << sci(s.max_eps_error)
              << "," << sci(s.max_contact_time_error) << ",\"" << s.worst << "\","
              << num(s.median_steps) << "," << sci(s.median_seconds) << "\n";
        write_text(c.files, c.out_dir, "steps.csv", o.str());
    }
    // Figure: worst-case errors against dt.
    {
        std::ostringstream d;
        d << "# per integrator block: dt max|eps error| max|contact time error| median steps\n";
        const char* integ[] = {"gear6", "verlet"};
        for (const char* name : integ) {
            d << "# " << name << "\n";
            for (const StepSummary& s : c.steps)
                if (s.integrator == name)
                    d << num(s.dt) << " " << sci(s.max_eps_error) << " "
                      << sci(s.max_contact_time_error) << " " << num(s.median_steps) << "\n";
            d << "\n\n";
        }
        write_text(c.files, c.out_dir, "fig_convergence.dat", d.str());
        std::ostringstream g;
        g << png_header("fig_convergence", 900, 650)
          << "set logscale xy\nset autoscale xfix\nset grid\nset key top left\n"
             "set format y '10^{%L}'\n"
             "set format x '10^{%L}'\nset xlabel 'dt (s)'\nset ylabel 'worst-case error'\n"
             "set title 'Head-on collisions vs the exact ODE (all gamma_n, radius pairs, "
             "pair/wall)'\n"
             "set arrow from graph 0, first 1e-3 to graph 1, first 1e-3 nohead dt 3 lc rgb "
             "'gray40'\n"
             "set label 'eps bound 1e-3' at graph 0.02, first 1.4e-3 tc rgb 'gray40'\n"
             "plot 'fig_convergence.dat' index 0 using 1:2 with linespoints lw 2 pt 7 lc 1 "
             "title 'Gear-6 |eps error|', '' index 1 using 1:2 with linespoints lw 2 pt 5 lc 2 "
             "title 'Verlet |eps error|', '' index 0 using 1:3 with linespoints dt 2 pt 6 lc 1 "
             "title 'Gear-6 |t_c error| (rel.)', '' index 1 using 1:3 with linespoints dt 2 pt 4 "
             "lc 2 title 'Verlet |t_c error| (rel.)', 1e4*x**1.5 with lines dt 4 lc rgb 'gray60' "
             "title 'dt^{1.5}'\n";
        write_text(c.files, c.out_dir, "fig_convergence.gp", g.str());
    }
    c.figures_note = render(c.out_dir, {"fig_convergence"}, figures, c.files, log);

    // Report.
    std::ostringstream r;
    r << "# Collision-level accuracy: " << c.dir << "\n\n"
      << "grainshake " << engine::build::version << " (" << engine::build::git_revision << "), "
      << utc_now() << ". " << c.rows.size() << " collision runs";
    if (!c.left_out.empty()) r << " (" << c.left_out.size() << " folders left out)";
    r << ". Each run is one head-on collision in the engine (no gravity, no friction) compared "
         "with the exact collision ODE (GSL rk8pd, 1e-12); cost is the median wall time of the "
         "timed repetitions.\n\n"
      << "## Worst case per (integrator, dt)\n\n"
      << "| integrator | dt (s) | cases | max abs eps error | max rel. contact-time error | "
         "worst case | steps/collision | us/collision |\n|---|---|---|---|---|---|---|---|\n";
    for (const StepSummary& s : c.steps)
        r << "| " << s.integrator << " | " << num(s.dt) << " | " << s.cases << " | "
          << sci(s.max_eps_error) << " | " << sci(s.max_contact_time_error) << " | " << s.worst
          << " | " << num(s.median_steps) << " | " << num(1e6 * s.median_seconds) << " |\n";
    r << "\n## Observed convergence order (dt <= " << num(c.fit_dt_max) << " s)\n\n"
      << "| integrator | cases | median order (eps) | range | median order (contact time) | "
         "range |\n|---|---|---|---|---|---|\n";
    for (const char* name : {"gear6", "verlet"}) {
        std::vector<double> oe, ot;
        for (const OrderFit& f : c.fits)
            if (f.integrator == name) {
                oe.push_back(f.order_eps);
                ot.push_back(f.order_contact_time);
            }
        if (oe.empty()) continue;
        auto range = [](std::vector<double> v) {
            v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
                    v.end());
            if (v.empty()) return std::string("-");
            const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
            return num(*lo) + " .. " + num(*hi);
        };
        r << "| " << name << " | " << oe.size() << " | " << num(median(oe)) << " | " << range(oe)
          << " | " << num(median(ot)) << " | " << range(ot) << " |\n";
    }
    r << "\nPer-case orders: `orders.csv`; every collision: `collisions.csv`; worst cases: "
         "`steps.csv`.\n\n"
      << "![convergence](fig_convergence.png)\n\n";
    if (!c.figures_note.empty()) r << "Figures: " << c.figures_note << "\n";
    write_text(c.files, c.out_dir, "report.md", r.str());
}

// ---------------------------------------------------------------------------------------------
// Bed level

namespace {

struct RunData {
    RunRecord rec;
    Field field;
    double S = nan, D = nan, h = nan;
    double residual = nan, seconds_per_cycle = nan;
};

/// max_t |residual| / |final wall work| from /observables/energy (NaN without a ledger).
double ledger_residual(const RunFileReader& r) {
    if (!r.has(layout::member(layout::kEnergy, layout::kEnergyResidual))) return nan;
    const std::vector<double> res =
        r.read_doubles(layout::member(layout::kEnergy, layout::kEnergyResidual));
    const std::vector<double> work =
        r.read_doubles(layout::member(layout::kEnergy, layout::kEnergyWallWork));
    if (res.empty() || work.empty() || work.back() == 0) return nan;
    double m = 0;
    for (double v : res)
        m = std::max(m, std::abs(v));
    return m / std::abs(work.back());
}

} // namespace

BedStudy analyse_bed_accuracy(const std::string& dir, const std::string& collisions_dir,
                              AnalysisOptions o, std::ostream* log) {
    BedStudy b;
    b.dir = dir;
    b.collisions_dir = collisions_dir;
    b.out_dir = o.out.empty() ? (fs::path(dir) / layout::kAnalysisDir).string() : o.out;
    const Discovery d = discover_runs(dir, o.sweep, {"integrator.scheme", "integrator.dt"});
    b.left_out = d.left_out;
    if (d.used.empty()) throw InputError(dir + ": no complete run to analyse");
    resolve_options(o, d.used.front().scene);
    const SurfaceSpec ss{o.surface_fraction, o.bottom};
    const IndicatorSpec is{o.bottom, o.surface_band, o.significance};

    std::map<std::pair<int, double>, std::vector<RunData>> groups; // (scheme, dt)
    for (const RunRecord& rec : d.used) {
        RunData rd;
        rd.rec = rec;
        rd.field = load_binned_field(rec);
        const std::vector<double> surf = surface_heights(rd.field, ss);
        rd.h = median_surface(surf);
        const FoldedColumn sc =
            folded_column(rd.field, surf, o.surface_x, o.column_width, Component::ux);
        const FoldedColumn bc =
            folded_column(rd.field, surf, o.bulk_x, o.column_width, Component::uy);
        const ColumnIndicators ind = column_indicators(sc, bc, rd.field.grid.cell, is);
        rd.S = ind.S;
        rd.D = ind.D;
        RunFileReader r(rec.path);
        rd.residual = ledger_residual(r);
        const double wall = r.attr_double(layout::kProvenance, layout::kWallSeconds);
        const double settle = r.attr_double(layout::kSettle, layout::kSettleTime);
        const double period = 1.0 / rec.scene.drive.frequency;
        const double cycles =
            rec.scene.schedule.transient_cycles + rec.scene.schedule.averaged_cycles;
        rd.seconds_per_cycle = wall * period / (settle + cycles * period);
        const double dt = r.attr_double(layout::kParameters, layout::kDt);
        groups[{static_cast<int>(rec.scene.integrator.kind), dt}].push_back(std::move(rd));
    }
    // Failed runs, by (scheme, dt).
    std::map<std::pair<int, double>, std::pair<int, std::string>> failures;
    for (const fs::path& f : run_folders(dir)) {
        const fs::path fp = f / layout::kFailedRunFile;
        if (!fs::exists(fp) || fs::exists(f / layout::kRunFile)) continue;
        try {
            RunFileReader r(fp.string());
            const engine::Scene s =
                engine::parse_scene(r.read_string(layout::kSceneDataset), fp.string());
            const auto key = std::make_pair(static_cast<int>(s.integrator.kind),
                                            r.attr_double(layout::kParameters, layout::kDt));
            auto& [n, msg] = failures[key];
            if (n++ == 0) msg = attr_string_or(r, layout::kProvenance, layout::kError);
            groups.try_emplace(key);
        } catch (const std::exception&) {
        }
    }

    std::vector<StepSummary> coll;
    if (!collisions_dir.empty()) coll = analyse_collisions(collisions_dir).steps;

    for (auto& [key, runs] : groups) {
        BedPoint p;
        p.integrator =
            key.first == static_cast<int>(engine::IntegratorKind::gear6) ? "gear6" : "verlet";
        p.dt = key.second;
        p.runs = static_cast<int>(runs.size());
        if (failures.count(key)) {
            p.failed = failures[key].first;
            p.failure = failures[key].second;
        }
        std::vector<double> res, spc, hs;
        for (const RunData& r : runs) {
            res.push_back(r.residual);
            spc.push_back(r.seconds_per_cycle);
            hs.push_back(r.h);
        }
        p.residual = median(res);
        p.seconds_per_cycle = median(spc);
        p.surface = median(hs);
        auto mean_se = [&](double RunData::*m, double& mean, double& se) {
            double s = 0, s2 = 0;
            int n = 0;
            for (const RunData& r : runs)
                if (std::isfinite(r.*m)) {
                    s += r.*m;
                    ++n;
                }
            mean = n ? s / n : nan;
            for (const RunData& r : runs)
                if (std::isfinite(r.*m)) s2 += (r.*m - mean) * (r.*m - mean);
            se = n > 1 ? std::sqrt(s2 / (n - 1) / n) : nan;
        };
        mean_se(&RunData::S, p.S, p.S_se);
        mean_se(&RunData::D, p.D, p.D_se);
        for (const StepSummary& s : coll)
            if (s.integrator == p.integrator && same_dt(s.dt, p.dt)) {
                p.restitution_error = s.max_eps_error;
                p.contact_time_error = s.max_contact_time_error;
            }
        b.points.push_back(p);
    }
    std::sort(b.points.begin(), b.points.end(), [](const BedPoint& a, const BedPoint& c) {
        return std::tie(a.integrator, a.dt) < std::tie(c.integrator, c.dt);
    });

    // Reference: the finest Gear-6 step with >= 2 complete runs, else the finest such step.
    auto key_of = [](const BedPoint& p) {
        return std::make_pair(static_cast<int>(p.integrator == "gear6"
                                                   ? engine::IntegratorKind::gear6
                                                   : engine::IntegratorKind::verlet),
                              p.dt);
    };
    for (int pass = 0; pass < 2 && b.reference < 0; ++pass)
        for (std::size_t k = 0; k < b.points.size(); ++k) {
            const BedPoint& p = b.points[k];
            if (p.runs < 2 || (pass == 0 && p.integrator != "gear6")) continue;
            if (b.reference < 0 || p.dt < b.points[static_cast<std::size_t>(b.reference)].dt)
                b.reference = static_cast<int>(k);
        }
    if (b.reference < 0)
        throw InputError(dir + ": no (integrator, dt) point with two complete runs to serve as "
                               "the reference");
    BedPoint& ref = b.points[static_cast<std::size_t>(b.reference)];
    ref.reference = true;
    const std::vector<RunData>& rr = groups[key_of(ref)];
    const Grid& grid = rr.front().field.grid;

    // Per-cell seed mean and variance of one group.
    struct Moments {
        std::vector<double> mx, my, vx, vy, phi;
        int n = 0;
    };
    auto moments = [&](const std::vector<RunData>& runs) {
        Moments m;
        const std::size_t nc = grid.size();
        m.n = static_cast<int>(runs.size());
        m.mx.assign(nc, 0);
        m.my.assign(nc, 0);
        m.vx.assign(nc, 0);
        m.vy.assign(nc, 0);
        m.phi.assign(nc, 0);
        for (const RunData& r : runs)
            for (std::size_t c = 0; c < nc; ++c) {
                m.mx[c] += r.field.ux[c] / m.n;
                m.my[c] += r.field.uy[c] / m.n;
                m.phi[c] += r.field.phi[c] / m.n;
            }
        for (const RunData& r : runs)
            for (std::size_t c = 0; c < nc; ++c) {
                m.vx[c] +=
                    (r.field.ux[c] - m.mx[c]) * (r.field.ux[c] - m.mx[c]) / std::max(1, m.n - 1);
                m.vy[c] +=
                    (r.field.uy[c] - m.my[c]) * (r.field.uy[c] - m.my[c]) / std::max(1, m.n - 1);
            }
        return m;
    };
    const Moments mr = moments(rr);
    for (BedPoint& p : b.points) {
        const std::vector<RunData>& runs = groups[key_of(p)];
        if (p.reference) {
            p.field_ok = true;
            p.q_field = nan;
            continue;
        }
        if (runs.empty()) continue;
        if (!(runs.front().field.grid.nx == grid.nx && runs.front().field.grid.ny == grid.ny)) {
            p.q_field = nan;
            continue;
        }
        const Moments m = moments(runs);
        const int dof = (m.n - 1) + (mr.n - 1);
        double num_sum = 0, den_sum = 0;
        int cells = 0;
        for (int iy = 0; iy < grid.ny; ++iy) {
            if (grid.y(iy) < o.bottom) continue;
            for (int ix = 0; ix < grid.nx; ++ix) {
                const std::size_t c = grid.at(ix, iy);
                if (!(mr.phi[c] >= 0.3)) continue; // inside the bed
                const double dx = m.mx[c] - mr.mx[c], dy = m.my[c] - mr.my[c];
                const double vx = ((m.n - 1) * m.vx[c] + (mr.n - 1) * mr.vx[c]) / dof;
                const double vy = ((m.n - 1) * m.vy[c] + (mr.n - 1) * mr.vy[c]) / dof;
                if (!std::isfinite(dx) || !std::isfinite(dy) || !std::isfinite(vx) ||
                    !std::isfinite(vy))
                    continue;
                num_sum += dx * dx + dy * dy;
                den_sum += (vx + vy) * (1.0 / m.n + 1.0 / mr.n);
                ++cells;
            }
        }
        p.cells = cells;
        p.q_field = den_sum > 0 ? num_sum / den_sum : nan;
        p.S_z = (p.S - ref.S) / std::hypot(p.S_se, ref.S_se);
        p.D_z = (p.D - ref.D) / std::hypot(p.D_se, ref.D_se);
        p.field_ok = std::isfinite(p.q_field) && p.q_field < b.q_threshold &&
                     std::abs(p.S_z) < b.z_threshold && std::abs(p.D_z) < b.z_threshold;
    }

    // Admissible points: stable, field and indicators within seed noise of the reference, a
    // closing ledger, a known restitution error. The Pareto front is taken over them (wall time
    // per cycle against worst restitution error); the default is the cheapest admissible point
    // whose restitution error is below the bound, and so lies on that front.
    auto admissible = [&](const BedPoint& p) {
        return p.runs > 0 && p.failed == 0 && p.field_ok && p.restitution_error >= 0 &&
               std::isfinite(p.residual) && p.residual < b.residual_threshold;
    };
    for (BedPoint& p : b.points) {
        if (!admissible(p)) continue;
        p.on_front = std::none_of(b.points.begin(), b.points.end(), [&](const BedPoint& q) {
            if (&q == &p || !admissible(q)) return false;
            return q.restitution_error <= p.restitution_error &&
                   q.seconds_per_cycle <= p.seconds_per_cycle &&
                   (q.restitution_error < p.restitution_error ||
                    q.seconds_per_cycle < p.seconds_per_cycle);
        });
    }
    BedPoint* best = nullptr;
    for (BedPoint& p : b.points) {
        if (!admissible(p) || !(p.restitution_error < b.eps_threshold)) continue;
        if (!best || p.seconds_per_cycle < best->seconds_per_cycle) best = &p;
    }
    if (best) {
        best->chosen = true;
        b.choice = best->integrator + " at dt = " + num(best->dt) + " s (" +
                   num(best->seconds_per_cycle) + " s per cycle, restitution error " +
                   sci(best->restitution_error) + ", field q = " + num(best->q_field) +
                   ", ledger residual " + sci(best->residual) + ")";
    } else {
        b.choice = collisions_dir.empty()
                       ? "none: no collision study given (analysis key `collisions`), so the "
                         "restitution errors are unknown"
                       : "none: no stable point meets every criterion";
    }
    if (log)
        *log << "analysed " << d.used.size() << " runs in " << b.points.size()
             << " (integrator, dt) points; default: " << b.choice << "\n";
    return b;
}

void write_bed_study(BedStudy& b, bool figures, std::ostream* log) {
    fs::create_directories(b.out_dir);
    const std::string head = "# grainshake " + std::string(engine::build::version) + " (" +
                             std::string(engine::build::git_revision) + "), " + utc_now() +
                             ", study " + b.dir + "\n";
    {
        std::ostringstream o;
        o << head
          << "# per (integrator, dt): runs, failures, median ledger residual, median wall s per "
             "cycle, indicators (seed mean, se), field difference q to the reference, indicator "
             "differences in combined se, worst restitution error from the collision study\n"
          << "integrator,dt,runs,failed,residual,seconds_per_cycle,surface,S,S_se,D,D_se,q_field,"
             "cells,S_z,D_z,restitution_error,contact_time_error,reference,field_ok,on_front,"
             "chosen,failure\n";
        for (const BedPoint& p : b.points)
            o << p.integrator << "," << num(p.dt) << "," << p.runs << "," << p.failed << ","
              << sci(p.residual) << "," << num(p.seconds_per_cycle) << "," << num(p.surface) << ","
              << num(p.S) << "," << num(p.S_se) << "," << num(p.D) << "," << num(p.D_se) << ","
              << num(p.q_field) << "," << p.cells << "," << num(p.S_z) << "," << num(p.D_z) << ","
              << (p.restitution_error < 0 ? "nan" : sci(p.restitution_error)) << ","
              << (p.contact_time_error < 0 ? "nan" : sci(p.contact_time_error)) << ","
              << p.reference << "," << p.field_ok << "," << p.on_front << "," << p.chosen << ",\""
              << p.failure << "\"\n";
        write_text(b.files, b.out_dir, "accuracy.csv", o.str());
    }
    {
        std::ostringstream d;
        d << "# blocks: gear6, verlet, front, chosen: restitution_error seconds_per_cycle dt "
             "q_field\n";
        auto block = [&](auto pred) {
            for (const BedPoint& p : b.points)
                if (pred(p))
                    d << sci(p.restitution_error) << " " << num(p.seconds_per_cycle) << " "
                      << num(p.dt) << " " << num(p.q_field) << "\n";
            d << "\n\n";
        };
        auto known = [](const BedPoint& p) { return p.runs > 0 && p.restitution_error >= 0; };
        block([&](const BedPoint& p) { return known(p) && p.integrator == "gear6"; });
        block([&](const BedPoint& p) { return known(p) && p.integrator == "verlet"; });
        std::vector<const BedPoint*> front;
        for (const BedPoint& p : b.points)
            if (p.on_front) front.push_back(&p);
        std::sort(front.begin(), front.end(), [](const BedPoint* a, const BedPoint* c) {
            return a->restitution_error < c->restitution_error;
        });
        for (const BedPoint* p : front)
            d << sci(p->restitution_error) << " " << num(p->seconds_per_cycle) << " " << num(p->dt)
              << " " << num(p->q_field) << "\n";
        d << "\n\n";
        block([](const BedPoint& p) { return p.chosen; });
        // Points that fail a criterion other than the restitution bound (crossed out).
        block([&](const BedPoint& p) {
            return known(p) && !p.on_front && !p.chosen &&
                   (p.failed > 0 || !p.field_ok || !(p.residual < b.residual_threshold));
        });
        write_text(b.files, b.out_dir, "fig_pareto.dat", d.str());
        std::ostringstream g;
        g << png_header("fig_pareto", 900, 650)
          << "set logscale xy\nset grid\nset key top right\nset format x '10^{%L}'\n"
             "set xlabel 'worst restitution error |eps - eps_{exact}| (collision study)'\n"
             "set ylabel 'wall time per drive cycle (s), paper scene'\n"
             "set title 'Run time against error; labels: dt (s); line: front of the admissible "
             "points'\n"
             "set arrow from first "
          << num(b.eps_threshold) << ", graph 0 to first " << num(b.eps_threshold)
          << ", graph 1 nohead dt 3 lc rgb 'gray40'\n"
             "plot 'fig_pareto.dat' index 2 using 1:2 with lines lw 2 lc rgb 'gray50' title "
             "'front', '' index 0 using 1:2 with points pt 7 ps 1.3 lc 1 title 'Gear-6', '' "
             "index 1 using 1:2 with points pt 5 ps 1.3 lc 2 title 'Verlet', '' index 0 using "
             "1:2:(sprintf('%.2g', $3)) with labels offset 1.5,0.8 font ',8' notitle, '' index 1 "
             "using 1:2:(sprintf('%.2g', $3)) with labels offset 1.5,-0.8 font ',8' notitle, '' "
             "index 3 using 1:2 with points pt 6 ps 3 lw 2 lc rgb 'black' title 'default', '' "
             "index 4 using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb 'red' title 'fails field, "
             "ledger or stability'\n";
        write_text(b.files, b.out_dir, "fig_pareto.gp", g.str());
    }
    {
        std::ostringstream d;
        d << "# blocks: gear6, verlet: dt q_field |S_z| |D_z|\n";
        for (const char* name : {"gear6", "verlet"}) {
            for (const BedPoint& p : b.points)
                if (p.integrator == name && std::isfinite(p.q_field))
                    d << num(p.dt) << " " << num(p.q_field) << " " << num(std::abs(p.S_z)) << " "
                      << num(std::abs(p.D_z)) << "\n";
            d << "\n\n";
        }
        write_text(b.files, b.out_dir, "fig_field_error.dat", d.str());
        std::ostringstream g;
        g << png_header("fig_field_error", 900, 600)
          << "set logscale x\nset grid\nset key top left\nset format x '10^{%L}'\n"
             "set xlabel 'dt (s)'\nset ylabel 'q = field difference^2 / seed noise^2'\n"
             "set title 'Averaged displacement field against the reference, in seed noise'\n"
             "set arrow from graph 0, first "
          << num(b.q_threshold) << " to graph 1, first " << num(b.q_threshold)
          << " nohead dt 3 lc rgb 'gray40'\n"
             "set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb 'gray70'\n"
             "plot 'fig_field_error.dat' index 0 using 1:2 with linespoints lw 2 pt 7 lc 1 title "
             "'Gear-6', '' index 1 using 1:2 with linespoints lw 2 pt 5 lc 2 title 'Verlet'\n";
        write_text(b.files, b.out_dir, "fig_field_error.gp", g.str());
    }
    b.figures_note = render(b.out_dir, {"fig_pareto", "fig_field_error"}, figures, b.files, log);

    const BedPoint& ref = b.points[static_cast<std::size_t>(b.reference)];
    std::ostringstream r;
    r << "# Bed-level accuracy: " << b.dir << "\n\n"
      << "grainshake " << engine::build::version << " (" << engine::build::git_revision << "), "
      << utc_now() << ".\n\n**Default chosen from the data: " << b.choice << ".**\n\n"
      << "Reference: " << ref.integrator << " at dt = " << num(ref.dt) << " s (" << ref.runs
      << " seeds). Criteria: stable (no guard stop), worst restitution error < "
      << num(b.eps_threshold) << " (collision study"
      << (b.collisions_dir.empty() ? ": none" : " " + b.collisions_dir) << "), field q < "
      << num(b.q_threshold) << " and both indicators within " << num(b.z_threshold)
      << " combined standard errors of the reference, ledger residual < "
      << num(b.residual_threshold) << "; among those the cheapest.\n\n"
      << "| integrator | dt (s) | runs | failed | ledger residual | s / cycle | surface (cm) | S | "
         "D | q field | S_z | D_z | restitution error | front | default |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BedPoint& p : b.points)
        r << "| " << p.integrator << " | " << num(p.dt) << (p.reference ? " (ref)" : "") << " | "
          << p.runs << " | " << p.failed << " | " << sci(p.residual) << " | "
          << num(p.seconds_per_cycle) << " | " << num(p.surface) << " | " << num(p.S) << " ± "
          << num(p.S_se) << " | " << num(p.D) << " ± " << num(p.D_se) << " | " << num(p.q_field)
          << " | " << num(p.S_z) << " | " << num(p.D_z) << " | "
          << (p.restitution_error < 0 ? "?" : sci(p.restitution_error)) << " | "
          << (p.on_front ? "yes" : "") << " | " << (p.chosen ? "**yes**" : "") << " |\n";
    bool any_failed = false;
    for (const BedPoint& p : b.points)
        if (p.failed > 0) {
            if (!any_failed) r << "\nGuard stops:\n\n";
            any_failed = true;
            r << "- " << p.integrator << " dt = " << num(p.dt) << ": " << p.failed
              << " run(s); first: " << p.failure << "\n";
        }
    r << "\nq is the squared difference of the seed-mean displacement field to the reference, "
         "summed over the cells inside the bed (area fraction >= 0.3, above the bottom layer), "
         "divided by its expectation from the seed-to-seed variance (pooled per cell): q ~ 1 "
         "means the difference is seed noise. The bound "
      << num(b.q_threshold)
      << " allows for the correlation of neighbouring cells (about 20 independent roll-sized "
         "patches give a 3-sigma band of 1 +- 0.9). Wall time per cycle includes the settling, "
         "spread over the cycles. Per-point data: `accuracy.csv`.\n\n"
      << "![Pareto](fig_pareto.png)\n\n![field error](fig_field_error.png)\n\n";
    if (!b.figures_note.empty()) r << "Figures: " << b.figures_note << "\n";
    if (!b.left_out.empty()) {
        r << "\nLeft out:\n\n";
        for (const LeftOut& l : b.left_out)
            r << "- " << l.path << ": " << l.reason << "\n";
    }
    write_text(b.files, b.out_dir, "report.md", r.str());
}

} // namespace gs::analysis
