// Collision-level accuracy study (see collisions.hpp; docs/validation.md, "Accuracy and cost").
#include "analysis/accuracy/collisions.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "analysis/accuracy/common.hpp"
#include "analysis/output/files.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"

namespace gs::analysis {

namespace layout = engine::layout;
namespace fs = std::filesystem;
using engine::io::RunFileReader;
using namespace accuracy;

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
                s.worst = std::string(r->wall ? "wall" : "pair") + " R = " + format_g(r->r1, 6) +
                          "/" + format_g(r->r2, 6) + ", gamma_n = " + format_g(r->gamma_n, 6);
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
            o << r.id << "," << r.integrator << "," << format_g(r.dt, 6) << ","
              << format_g(r.gamma_n, 6) << "," << format_g(r.r1, 6) << "," << format_g(r.r2, 6)
              << "," << (r.wall ? 1 : 0) << "," << format_g(r.eps, 6) << ","
              << format_g(r.eps_exact, 6) << "," << sci(r.eps_error) << ","
              << format_g(r.contact_time, 6) << "," << format_g(r.contact_time_exact, 6) << ","
              << sci(r.contact_time_error) << "," << format_g(r.steps, 6) << ","
              << sci(r.seconds_per_collision) << "\n";
        write_text(c.files, c.out_dir, "collisions.csv", o.str());
    }
    {
        std::ostringstream o;
        o << head << "# observed order: least-squares slope of ln|error| vs ln dt over dt <= "
          << format_g(c.fit_dt_max, 6) << " s (points with |error| > 1e-12)\n"
          << "integrator,gamma_n,r1,r2,wall,order_eps,order_contact_time,points\n";
        for (const OrderFit& f : c.fits)
            o << f.integrator << "," << format_g(f.gamma_n, 6) << "," << format_g(f.r1, 6) << ","
              << format_g(f.r2, 6) << "," << (f.wall ? 1 : 0) << "," << format_g(f.order_eps, 6)
              << "," << format_g(f.order_contact_time, 6) << "," << f.points << "\n";
        write_text(c.files, c.out_dir, "orders.csv", o.str());
    }
    {
        std::ostringstream o;
        o << head << "# worst case over all collision cases at each (integrator, dt)\n"
          << "integrator,dt,cases,max_abs_eps_error,max_abs_contact_time_error,worst_case,"
             "median_steps,median_seconds_per_collision\n";
        for (const StepSummary& s : c.steps)
            o << s.integrator << "," << format_g(s.dt, 6) << "," << s.cases << ","
              << sci(s.max_eps_error) << "," << sci(s.max_contact_time_error) << ",\"" << s.worst
              << "\"," << format_g(s.median_steps, 6) << "," << sci(s.median_seconds) << "\n";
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
                    d << format_g(s.dt, 6) << " " << sci(s.max_eps_error) << " "
                      << sci(s.max_contact_time_error) << " " << format_g(s.median_steps, 6)
                      << "\n";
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
        r << "| " << s.integrator << " | " << format_g(s.dt, 6) << " | " << s.cases << " | "
          << sci(s.max_eps_error) << " | " << sci(s.max_contact_time_error) << " | " << s.worst
          << " | " << format_g(s.median_steps, 6) << " | " << format_g(1e6 * s.median_seconds, 6)
          << " |\n";
    r << "\n## Observed convergence order (dt <= " << format_g(c.fit_dt_max, 6) << " s)\n\n"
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
            return format_g(*lo, 6) + " .. " + format_g(*hi, 6);
        };
        r << "| " << name << " | " << oe.size() << " | " << format_g(median(oe), 6) << " | "
          << range(oe) << " | " << format_g(median(ot), 6) << " | " << range(ot) << " |\n";
    }
    r << "\nPer-case orders: `orders.csv`; every collision: `collisions.csv`; worst cases: "
         "`steps.csv`.\n\n"
      << "![convergence](fig_convergence.png)\n\n";
    if (!c.figures_note.empty()) r << "Figures: " << c.figures_note << "\n";
    write_text(c.files, c.out_dir, "report.md", r.str());
}

} // namespace gs::analysis
