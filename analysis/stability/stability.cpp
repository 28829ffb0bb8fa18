// Numerical-stability studies (see stability.hpp).
#include "analysis/stability/stability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <ostream>
#include <sstream>

#include "analysis/output/files.hpp"
#include "engine/core/clock.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/layout.hpp"
#include "engine/run/setup.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/number.hpp"
#include "theory/restitution.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace fs = std::filesystem;

namespace {

/// CSV/Markdown-safe text: no line breaks, double quotes doubled (CSV) or pipes escaped (md).
std::string csv_text(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '"')
            o += "\"\"";
        else if (c == '\n')
            o += ' ';
        else
            o += c;
    }
    return "\"" + o + "\"";
}
std::string md_text(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '|')
            o += "\\|";
        else if (c == '\n')
            o += ' ';
        else
            o += c;
    }
    return o;
}

/// Where the field's datasets may hold NaN by design (no data): the mask of allowed cells.
std::vector<bool> allowed_nan(const engine::io::RunFileReader& r, const std::string& name,
                              std::size_t n) {
    const std::string g = std::string(layout::kDisplacement) + "/";
    auto where = [&](const char* count, double below) {
        std::vector<bool> m(n, false);
        if (!r.has(g + count)) return m;
        const std::vector<double> c = r.read_doubles(g + count);
        for (std::size_t k = 0; k < n && k < c.size(); ++k)
            m[k] = c[k] < below;
        return m;
    };
    auto all_if = [&](const char* attr) {
        const bool none = r.has_attr(layout::kDisplacement, attr) &&
                          r.attr_double(layout::kDisplacement, attr) == 0;
        return std::vector<bool>(n, none);
    };
    if (name == g + layout::kFieldUx || name == g + layout::kFieldUy)
        return where(layout::kFieldSamples, 1);
    if (name == g + layout::kFieldUxSe || name == g + layout::kFieldUySe)
        return where(layout::kFieldBlocks, 2);
    if (name == g + layout::kFieldAreaFraction) return all_if(layout::kFieldSnapshots);
    if (name == g + layout::kFieldJx || name == g + layout::kFieldJy ||
        name == g + layout::kFieldFluxX || name == g + layout::kFieldFluxY)
        return all_if(layout::kFieldIntervals);
    if (name == g + layout::kFieldMassMean || name == g + layout::kFieldMassStart ||
        name == g + layout::kFieldMassEnd)
        return all_if(layout::kFieldSnapshots);
    // Block means of ux, uy: NaN where the block had no samples in the cell.
    const std::string b = std::string(layout::kBlockMeans) + "/";
    if (name == b + layout::kBlockUx || name == b + layout::kBlockUy) {
        std::vector<bool> m(n, false);
        if (!r.has(b + layout::kBlockSamples)) return m;
        const std::vector<double> c = r.read_doubles(b + layout::kBlockSamples);
        for (std::size_t k = 0; k < n && k < c.size(); ++k)
            m[k] = c[k] < 1;
        return m;
    }
    return std::vector<bool>(n, false);
}

void scan(const engine::io::RunFileReader& r, const std::string& group, FiniteCheck& out) {
    for (const std::string& m : r.list(group)) {
        const std::string path = (group == "/" ? "" : group) + "/" + m;
        if (r.is_group(path)) {
            scan(r, path, out);
            continue;
        }
        std::vector<double> v;
        try {
            v = r.read_doubles(path);
        } catch (const std::exception&) {
            continue; // a string dataset (/parameters/scene)
        }
        ++out.datasets;
        const std::vector<bool> ok = allowed_nan(r, path, v.size());
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (std::isfinite(v[k]) || (std::isnan(v[k]) && ok[k])) continue;
            if (out.bad_values++ == 0)
                out.first_bad =
                    path + " [" + std::to_string(k) + "] = " + text::format_significant(v[k], 3);
        }
    }
}

/// A canonical value for a label: numbers to 4 digits (%.17g is unreadable in a table).
std::string short_value(const std::string& v) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size()) return v;
    char b[40];
    std::snprintf(b, sizeof b, "%.4g", x);
    return b;
}

double drive_speed(const engine::Scene& s) {
    return std::max(2.0 * std::numbers::pi * s.drive.frequency * s.drive.amplitude, 10.0);
}

} // namespace

StepLimits step_limits(const engine::Scene& s) {
    StepLimits L;
    const double v = drive_speed(s), y = s.material.y_eff;
    const double r = s.grains.radii.min, rw = s.container.min_wall_radius();
    const double m = engine::grain_mass(s.grains, r);
    // F = (2/3) y sqrt(R_eff) xi^{3/2}: k_lin = dF/dxi = y sqrt(R_eff xi) at the impact overlap.
    auto omega = [&](double reff, double meff) {
        const double xi = theory::hertz_max_overlap(y, reff, meff, v);
        return std::sqrt(y * std::sqrt(reff * xi) / meff);
    };
    auto consider = [&](double w, const char* what) {
        if (w > L.omega) {
            L.omega = w;
            L.contact = what;
        }
    };
    consider(omega(0.5 * r, 0.5 * m), "grain pair");
    consider(omega(r * rw / (r + rw), m), "grain on wall particle");
    if (s.container.flat_backing) consider(omega(r, m), "grain on flat wall");
    if (s.container.bottom == engine::BottomKind::flat)
        consider(omega(r, m), "grain on flat floor");
    const bool gear = s.integrator.kind == engine::IntegratorKind::gear6;
    L.dt_oscillation = (gear ? kGearOscillationLimit : kVerletOscillationLimit) / L.omega;
    L.lambda = engine::damping_rate(s);
    L.dt_damping = L.lambda > 0
                       ? (gear ? engine::kGearDampingLimit : engine::kVerletDampingLimit) / L.lambda
                       : HUGE_VAL;
    L.dt_stable = std::min(L.dt_oscillation, L.dt_damping);
    return L;
}

FiniteCheck check_finite(const engine::io::RunFileReader& r) {
    FiniteCheck c;
    scan(r, "/", c);
    return c;
}

LedgerCheck check_ledger(const engine::io::RunFileReader& r) {
    LedgerCheck c;
    const std::string g = std::string(layout::kEnergy) + "/";
    if (!r.has(g + "residual")) return c;
    c.present = true;
    auto col = [&](const char* n) { return r.read_doubles(g + n); };
    const std::vector<double> t = col(layout::kEnergyTime), kt = col(layout::kEnergyKinTrans),
                              kr = col(layout::kEnergyKinRot), pot = col(layout::kEnergyPotential),
                              el = col(layout::kEnergyElastic), w = col(layout::kEnergyWallWork),
                              dn = col(layout::kEnergyDissNormal),
                              dt = col(layout::kEnergyDissTangential),
                              res = col(layout::kEnergyResidual);
    const double e0 = r.attr_double(layout::kEnergy, layout::kE0);
    c.rows = static_cast<long>(res.size());
    for (std::size_t k = 0; k < res.size(); ++k) {
        const double e = kt[k] + kr[k] + pot[k] + el[k];
        const double parts[] = {t[k], kt[k], kr[k], pot[k], el[k], w[k], dn[k], dt[k], res[k]};
        for (double x : parts)
            c.finite = c.finite && std::isfinite(x);
        const double scale =
            std::abs(e) + std::abs(w[k]) + std::abs(dn[k]) + std::abs(dt[k]) + std::abs(e0);
        if (scale > 0)
            c.max_consistency = std::max(
                c.max_consistency, std::abs(res[k] - (e - (e0 + w[k] - dn[k] - dt[k]))) / scale);
        if (w[k] == 0) continue;
        ++c.rows_with_work;
        const double rel = std::abs(res[k]) / std::abs(w[k]);
        if (!(rel <= c.max_relative)) {
            c.max_relative = rel; // NaN sticks
            c.at_time = t[k];
        }
        c.last_relative = rel;
    }
    return c;
}

StabilityCase read_case(const std::string& path) {
    StabilityCase c;
    c.file = fs::path(path).filename().string();
    c.folder = fs::path(path).parent_path().filename().string();
    const engine::io::RunFileReader r(path);
    c.scene =
        engine::parse_scene(r.read_string(layout::kSceneDataset), path + ":/parameters/scene");
    c.dt_auto = c.scene.integrator.dt_auto;
    c.dt = r.attr_double(layout::kParameters, layout::kDt);
    c.limits = step_limits(c.scene);
    c.ledger_bound = c.scene.guard.max_ledger_residual;
    c.ledger = check_ledger(r);
    c.finite = check_finite(r);
    const std::string status = r.has_attr(layout::kProvenance, layout::kStatus)
                                   ? r.attr_string(layout::kProvenance, layout::kStatus)
                                   : "";
    const bool complete = r.has_attr(layout::kProvenance, layout::kComplete) &&
                          r.attr_int(layout::kProvenance, layout::kComplete) == 1;
    c.message = r.has_attr(layout::kProvenance, layout::kError)
                    ? r.attr_string(layout::kProvenance, layout::kError)
                    : "";
    c.stop_step = r.has_attr(layout::kProvenance, layout::kSteps)
                      ? r.attr_int(layout::kProvenance, layout::kSteps)
                      : 0;
    if (complete && status == "complete") {
        c.outcome = "completed";
        c.ledger_closed = c.ledger.present && c.ledger.finite &&
                          c.ledger.max_relative <= c.ledger_bound &&
                          c.ledger.max_consistency <= 1e-9;
        c.stop_step = 0;
        return c;
    }
    // A guard stop: the diagnosis starts with the guard's name (engine/run/engine.cpp,
    // simulation.cpp); anything else (settling that never reached rest, ...) is another failure.
    const bool guard =
        c.message.rfind("stability guard", 0) == 0 || c.message.rfind("energy guard", 0) == 0;
    c.outcome = guard ? "stopped by guard" : "failed (not the guard)";
    if (r.has_attr(layout::kProvenance, layout::kStopTime))
        c.stop_time = r.attr_double(layout::kProvenance, layout::kStopTime);
    if (r.has_attr(layout::kProvenance, layout::kStopPhase))
        c.phase = r.attr_string(layout::kProvenance, layout::kStopPhase);
    return c;
}

std::vector<std::string> contract_problems(const StabilityCase& c) {
    std::vector<std::string> p;
    if (c.finite.bad_values > 0)
        p.push_back("non-finite value in " + c.file + ": " + std::to_string(c.finite.bad_values) +
                    " value(s), first " + c.finite.first_bad);
    if (c.ledger.present && !c.ledger.finite) p.push_back("non-finite energy ledger row");
    if (c.ledger.present && !(c.ledger.max_relative <= c.ledger_bound))
        p.push_back(
            "runaway energy in " + c.file + ": ledger residual " +
            text::format_significant(c.ledger.max_relative, 3) +
            " of the wall work at t = " + text::format_significant(c.ledger.at_time, 3) +
            " s, above guard.max_ledger_residual = " + text::format_significant(c.ledger_bound, 3));
    if (c.outcome == "completed" && !c.ledger_closed) {
        if (!c.ledger.present)
            p.push_back("completed without an energy ledger (output.ledger: false): unchecked");
        else if (!(c.ledger.max_consistency <= 1e-9))
            p.push_back("ledger rows inconsistent: stored residual differs from its parts by " +
                        text::format_significant(c.ledger.max_consistency, 3));
    }
    if (c.dt_auto) {
        if (c.outcome != "completed")
            p.push_back("dt: auto run did not complete (" + c.outcome + ")");
        if (!(c.dt <= c.limits.dt_stable * (1 + 1e-12))) // dt: auto rounds down to the limit
            p.push_back("dt: auto chose dt = " + text::format_significant(c.dt, 3) +
                        " s above the stable limit " +
                        text::format_significant(c.limits.dt_stable, 3) + " s");
    }
    return p;
}

StabilityStudy analyse_stability(const std::string& dir, const AnalysisOptions& o,
                                 std::ostream* log) {
    StabilityStudy st;
    st.dir = dir;
    st.out_dir = o.out.empty() ? (fs::path(dir) / layout::kAnalysisDir).string() : o.out;
    const fs::path runs = fs::path(dir) / layout::kRunsDir;
    if (!fs::is_directory(runs)) throw InputError(dir + ": no runs/ folder (run the sweep first)");
    std::vector<fs::path> folders;
    for (const auto& e : fs::directory_iterator(runs))
        if (e.is_directory()) folders.push_back(e.path());
    std::sort(folders.begin(), folders.end());
    for (const fs::path& f : folders) {
        const fs::path done = f / layout::kRunFile, failed = f / layout::kFailedRunFile;
        const fs::path file = fs::exists(done) ? done : failed;
        if (!fs::exists(file)) {
            st.left_out.push_back({f.string(), fs::exists(f / "run.h5.tmp")
                                                   ? "partial: temporary file"
                                                   : "no run.h5 or run.failed.h5"});
            continue;
        }
        try {
            st.cases.push_back(read_case(file.string()));
        } catch (const std::exception& e) {
            st.left_out.push_back({file.string(), std::string("unreadable: ") + e.what()});
        }
    }
    if (st.cases.empty()) throw InputError(dir + ": no run file to analyse in runs/");

    // The keys in which the runs differ label each case (the seed is the same or irrelevant).
    for (const std::string& k : engine::scene_key_list()) {
        if (k == "seed") continue;
        const std::string first = engine::canonical_value_of(st.cases.front().scene, k);
        if (std::any_of(st.cases.begin(), st.cases.end(), [&](const StabilityCase& c) {
                return engine::canonical_value_of(c.scene, k) != first;
            }))
            st.varied.push_back(k);
    }
    // A case is labelled by its scheme and step and by the other keys in which it departs from
    // the study's most common value (the base scene): "gear6 dt=1e-05, material.gamma_n=1e+06".
    std::map<std::string, std::string> mode;
    for (const std::string& k : st.varied) {
        std::map<std::string, int> count;
        for (const StabilityCase& c : st.cases)
            ++count[engine::canonical_value_of(c.scene, k)];
        mode[k] = std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) {
                      return a.second < b.second;
                  })->first;
    }
    for (StabilityCase& c : st.cases) {
        c.group.clear();
        for (const std::string& k : st.varied) {
            if (k == "integrator.scheme" || k == "integrator.dt") continue;
            const std::string v = engine::canonical_value_of(c.scene, k);
            if (v != mode[k]) c.group += (c.group.empty() ? "" : ", ") + k + "=" + short_value(v);
        }
        if (c.group.empty()) c.group = "base";
        c.label =
            std::string(c.scene.integrator.kind == engine::IntegratorKind::gear6 ? "gear6"
                                                                                 : "verlet") +
            " dt=" +
            (c.dt_auto ? std::string("auto") : short_value(text::format_significant(c.dt, 3))) +
            ", " + c.group;
        c.problems = contract_problems(c);
        st.stopped += c.outcome == "stopped by guard";
        st.failed_other += c.outcome == "failed (not the guard)";
        st.completed_closed += c.outcome == "completed" && c.ledger_closed;
        st.violations += !c.problems.empty();
        if (c.dt_auto) {
            ++st.auto_runs;
            st.auto_ok += c.problems.empty();
        }
    }
    // Case order: by group (base first), scheme, then dt rising with auto last.
    std::stable_sort(st.cases.begin(), st.cases.end(),
                     [](const StabilityCase& a, const StabilityCase& b) {
                         const bool ab = a.group == "base", bb = b.group == "base";
                         if (ab != bb) return ab;
                         if (a.group != b.group) return a.group < b.group;
                         if (a.scene.integrator.kind != b.scene.integrator.kind)
                             return a.scene.integrator.kind < b.scene.integrator.kind;
                         if (a.dt_auto != b.dt_auto) return b.dt_auto;
                         return a.dt < b.dt;
                     });
    if (log)
        *log << "analysed " << st.cases.size() << " runs: " << st.stopped
             << " stopped by the guard, " << st.completed_closed
             << " completed with a closed ledger, " << st.failed_other << " other failures, "
             << st.violations << " violation(s)\n";
    return st;
}

void write_stability(StabilityStudy& st) {
    fs::create_directories(st.out_dir);
    auto put = [&](const std::string& name, const std::string& text) {
        write_text(st.files, st.out_dir, name, text);
    };
    const std::string head = analysis_stamp();
    auto problems = [](const StabilityCase& c) {
        std::string s;
        for (const std::string& p : c.problems)
            s += (s.empty() ? "" : "; ") + p;
        return s;
    };
    // No row with wall work yet (a stop in settling or the first cycle): nothing to show.
    auto residual = [](const StabilityCase& c) {
        return c.ledger.rows_with_work > 0 ? text::format_significant(c.ledger.max_relative, 3)
                                           : std::string("—");
    };
    auto scheme = [](const StabilityCase& c) {
        return c.scene.integrator.kind == engine::IntegratorKind::gear6 ? "gear6" : "verlet";
    };
    std::ostringstream csv;
    csv << "# " << head << ", study " << st.dir << "\n"
        << "# dt_stable: min(oscillation limit / omega of the stiffest contact, damping limit / "
           "lambda) (docs/validation.md, \"Numerical stability\"); stop_time: s since the run's "
           "start\n"
        << "run,label,scheme,dt_auto,dt,dt_stable,dt_ratio,dt_oscillation,dt_damping,omega,"
           "lambda,outcome,phase,stop_time,stop_step,ledger_rows,max_residual,ledger_bound,"
           "ledger_closed,nonfinite_values,violation,message,problems\n";
    for (const StabilityCase& c : st.cases)
        csv << c.folder << "," << csv_text(c.label) << "," << scheme(c) << ","
            << (c.dt_auto ? 1 : 0) << "," << text::format_significant(c.dt, 3) << ","
            << text::format_significant(c.limits.dt_stable, 3) << ","
            << text::format_significant(c.dt / c.limits.dt_stable, 3) << ","
            << text::format_significant(c.limits.dt_oscillation, 3) << ","
            << text::format_significant(c.limits.dt_damping, 3) << ","
            << text::format_significant(c.limits.omega, 3) << ","
            << text::format_significant(c.limits.lambda, 3) << "," << c.outcome << "," << c.phase
            << "," << (c.outcome == "completed" ? "" : text::format_significant(c.stop_time, 3))
            << "," << (c.outcome == "completed" ? "" : std::to_string(c.stop_step)) << ","
            << c.ledger.rows << ","
            << (c.ledger.rows_with_work > 0 ? text::format_significant(c.ledger.max_relative, 3)
                                            : "")
            << "," << text::format_significant(c.ledger_bound, 3) << ","
            << (c.ledger_closed ? 1 : 0) << "," << c.finite.bad_values << ","
            << (c.problems.empty() ? 0 : 1) << "," << csv_text(c.message) << ","
            << csv_text(problems(c)) << "\n";
    put("stability.csv", csv.str());

    std::ostringstream m;
    m << "# Numerical stability: " << st.dir << "\n\n"
      << head << ". " << st.cases.size() << " runs: **" << st.stopped
      << " stopped by the guard**, **" << st.completed_closed
      << " completed with a closed ledger**, " << st.failed_other << " failed otherwise; **"
      << st.violations << " violation(s)**";
    m << (st.violations == 0 ? " — every unstable run was stopped before a non-finite value or "
                               "a runaway energy reached its output.\n"
                             : ".\n");
    if (st.violations > 0) {
        m << "\n## VIOLATIONS\n\n";
        for (const StabilityCase& c : st.cases)
            if (!c.problems.empty())
                m << "- **" << md_text(c.label) << "** (" << c.folder
                  << "): " << md_text(problems(c)) << "\n";
    }
    m << "\n## dt: auto\n\n"
      << st.auto_ok << " of " << st.auto_runs
      << " `dt: auto` runs completed with a closed ledger at a step at or below the stable "
         "limit.\n\n| case | scheme | chosen dt (s) | stable limit (s) | dt / limit | outcome | "
         "max \\|residual\\| / wall work |\n|---|---|---|---|---|---|---|\n";
    for (const StabilityCase& c : st.cases)
        if (c.dt_auto)
            m << "| " << md_text(c.label) << " | " << scheme(c) << " | "
              << text::format_significant(c.dt, 3) << " | "
              << text::format_significant(c.limits.dt_stable, 3) << " | "
              << text::format_significant(c.dt / c.limits.dt_stable, 3) << " | " << c.outcome
              << (c.problems.empty() ? "" : " — **VIOLATION**") << " | " << residual(c) << " |\n";
    m << "\n## Cases\n\nVaried keys: ";
    for (std::size_t k = 0; k < st.varied.size(); ++k)
        m << (k ? ", " : "") << "`" << st.varied[k] << "`";
    m << ".\n\n| case | dt / stable limit | outcome | detected (phase, t in s, step) | max "
         "\\|residual\\| / wall work | non-finite values | message "
         "|\n|---|---|---|---|---|---|---|\n";
    for (const StabilityCase& c : st.cases) {
        std::string outcome = c.outcome;
        if (c.outcome == "completed")
            outcome += c.ledger_closed ? ", ledger closed" : ", ledger VIOLATION";
        if (!c.problems.empty()) outcome += " — **VIOLATION**";
        m << "| " << md_text(c.label) << " | "
          << text::format_significant(c.dt / c.limits.dt_stable, 3) << " | " << outcome << " | "
          << (c.outcome == "completed" ? std::string("—")
                                       : c.phase + ", " + text::format_significant(c.stop_time, 3) +
                                             ", " + std::to_string(c.stop_step))
          << " | " << residual(c) << " | " << c.finite.bad_values << " | "
          << md_text(c.message.empty() ? "—" : c.message) << " |\n";
    }
    m << "\nThe stable limit is min(c_osc / omega, c_damp / lambda): omega = sqrt(k_lin / m_eff) "
         "of the stiffest contact at its Hertz impact overlap for the drive speed, c_osc = 2 "
         "(Verlet) or 0.6 (Gear-6: 1 % amplitude growth per period), lambda the largest damping "
         "rate of `dt: auto`, c_damp = 1.0 (Verlet) or 0.163 (Gear-6). A violation is a "
         "non-finite value in any dataset of a run's file (the field's documented no-data NaNs "
         "excepted), a ledger row beyond guard.max_ledger_residual in any output, a completed "
         "run whose ledger does not close, or a `dt: auto` run that did not complete or chose "
         "a step above the limit. Per-case data: `stability.csv`.\n";
    if (!st.left_out.empty()) {
        m << "\nLeft out:\n\n";
        for (const LeftOut& l : st.left_out)
            m << "- " << l.path << ": " << l.reason << "\n";
    }
    put("report.md", m.str());
}

} // namespace gs::analysis
