// Bed-level accuracy study (see bed.hpp; docs/validation.md, "Accuracy and cost").
#include "analysis/accuracy/bed.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "analysis/accuracy/common.hpp"
#include "analysis/output/files.hpp"
#include "analysis/run/run_analysis.hpp"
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
using namespace accuracy;

namespace {

struct RunData {
    RunRecord rec;
    Field field;
    double S = nan, D = nan, h = nan;
    double residual = nan, seconds_per_cycle = nan;
};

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

    std::map<std::pair<int, double>, std::vector<RunData>> groups; // (scheme, dt)
    for (const RunRecord& rec : d.used) {
        RunData rd;
        rd.rec = rec;
        RunAnalysis a = analyse_run(rec, o);
        rd.h = a.h;
        rd.S = a.ind.S;
        rd.D = a.ind.D;
        rd.residual = a.ledger.residual;
        rd.seconds_per_cycle = a.seconds_per_cycle;
        rd.field = std::move(a.field);
        groups[{static_cast<int>(rec.scene.integrator.kind), a.dt}].push_back(std::move(rd));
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
        b.choice = best->integrator + " at dt = " + format_g(best->dt, 6) + " s (" +
                   format_g(best->seconds_per_cycle, 6) + " s per cycle, restitution error " +
                   sci(best->restitution_error) + ", field q = " + format_g(best->q_field, 6) +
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
            o << p.integrator << "," << format_g(p.dt, 6) << "," << p.runs << "," << p.failed << ","
              << sci(p.residual) << "," << format_g(p.seconds_per_cycle, 6) << ","
              << format_g(p.surface, 6) << "," << format_g(p.S, 6) << "," << format_g(p.S_se, 6)
              << "," << format_g(p.D, 6) << "," << format_g(p.D_se, 6) << ","
              << format_g(p.q_field, 6) << "," << p.cells << "," << format_g(p.S_z, 6) << ","
              << format_g(p.D_z, 6) << ","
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
                    d << sci(p.restitution_error) << " " << format_g(p.seconds_per_cycle, 6) << " "
                      << format_g(p.dt, 6) << " " << format_g(p.q_field, 6) << "\n";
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
            d << sci(p->restitution_error) << " " << format_g(p->seconds_per_cycle, 6) << " "
              << format_g(p->dt, 6) << " " << format_g(p->q_field, 6) << "\n";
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
          << format_g(b.eps_threshold, 6) << ", graph 0 to first " << format_g(b.eps_threshold, 6)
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
                    d << format_g(p.dt, 6) << " " << format_g(p.q_field, 6) << " "
                      << format_g(std::abs(p.S_z), 6) << " " << format_g(std::abs(p.D_z), 6)
                      << "\n";
            d << "\n\n";
        }
        write_text(b.files, b.out_dir, "fig_field_error.dat", d.str());
        std::ostringstream g;
        g << png_header("fig_field_error", 900, 600)
          << "set logscale x\nset grid\nset key top left\nset format x '10^{%L}'\n"
             "set xlabel 'dt (s)'\nset ylabel 'q = field difference^2 / seed noise^2'\n"
             "set title 'Averaged displacement field against the reference, in seed noise'\n"
             "set arrow from graph 0, first "
          << format_g(b.q_threshold, 6) << " to graph 1, first " << format_g(b.q_threshold, 6)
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
      << "Reference: " << ref.integrator << " at dt = " << format_g(ref.dt, 6) << " s (" << ref.runs
      << " seeds). Criteria: stable (no guard stop), worst restitution error < "
      << format_g(b.eps_threshold, 6) << " (collision study"
      << (b.collisions_dir.empty() ? ": none" : " " + b.collisions_dir) << "), field q < "
      << format_g(b.q_threshold, 6) << " and both indicators within " << format_g(b.z_threshold, 6)
      << " combined standard errors of the reference, ledger residual < "
      << format_g(b.residual_threshold, 6) << "; among those the cheapest.\n\n"
      << "| integrator | dt (s) | runs | failed | ledger residual | s / cycle | surface (cm) | S | "
         "D | q field | S_z | D_z | restitution error | front | default |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BedPoint& p : b.points)
        r << "| " << p.integrator << " | " << format_g(p.dt, 6) << (p.reference ? " (ref)" : "")
          << " | " << p.runs << " | " << p.failed << " | " << sci(p.residual) << " | "
          << format_g(p.seconds_per_cycle, 6) << " | " << format_g(p.surface, 6) << " | "
          << format_g(p.S, 6) << " ± " << format_g(p.S_se, 6) << " | " << format_g(p.D, 6) << " ± "
          << format_g(p.D_se, 6) << " | " << format_g(p.q_field, 6) << " | " << format_g(p.S_z, 6)
          << " | " << format_g(p.D_z, 6) << " | "
          << (p.restitution_error < 0 ? "?" : sci(p.restitution_error)) << " | "
          << (p.on_front ? "yes" : "") << " | " << (p.chosen ? "**yes**" : "") << " |\n";
    bool any_failed = false;
    for (const BedPoint& p : b.points)
        if (p.failed > 0) {
            if (!any_failed) r << "\nGuard stops:\n\n";
            any_failed = true;
            r << "- " << p.integrator << " dt = " << format_g(p.dt, 6) << ": " << p.failed
              << " run(s); first: " << p.failure << "\n";
        }
    r << "\nq is the squared difference of the seed-mean displacement field to the reference, "
         "summed over the cells inside the bed (area fraction >= 0.3, above the bottom layer), "
         "divided by its expectation from the seed-to-seed variance (pooled per cell): q ~ 1 "
         "means the difference is seed noise. The bound "
      << format_g(b.q_threshold, 6)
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
