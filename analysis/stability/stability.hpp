// Numerical-stability studies (docs/validation.md, "Numerical stability"; analysis kind:
// stability): runs pushed past the stable time step, to stiff damping, violent drives, small grains
// and overlapping starts. Per run: whether the stability guard stopped it (when, where, why) or it
// completed with a closed energy ledger, and whether any output holds a non-finite value or a
// runaway energy. The stable-step estimate is docs/model.md §3 (Hertz stiffness at the impact
// overlap) and §4 (the integrators' stability intervals).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/fields/runs.hpp"
#include "analysis/options/options.hpp"
#include "engine/io/h5file.hpp"
#include "engine/scene/scene.hpp"

namespace gs::analysis {

/// Undamped oscillator x'' = -omega^2 x: velocity Verlet is stable for omega dt < 2 (exact);
/// Gear-6 (as implemented) has no sharp limit but an amplitude growth per period that rises
/// steeply, 0.94 % at omega dt = 0.6 and 1.71 % at 0.66; its limit here is the step at which the
/// growth reaches 1 % per period (tests/unit/analysis/test_stability.cpp measures both).
inline constexpr double kVerletOscillationLimit = 2.0;
inline constexpr double kGearOscillationLimit = 0.6;

/// A scene's stable step for its integrator: the smaller of the oscillation limit over the
/// stiffest contact (omega^2 = k_lin / m_eff, k_lin = dF/dxi of the Hertz force at the elastic
/// impact overlap for the drive speed max(2 pi f A, 10 cm/s); smallest grain pair, smallest grain
/// on the smallest wall particle, and on a flat wall) and the damping limit over the largest
/// damping rate (engine::damping_rate and the limits of engine/run/setup.hpp).
struct StepLimits {
    double omega = 0;          // 1/s, stiffest contact
    std::string contact;       // "grain pair", "grain on wall particle", "grain on flat wall"
    double lambda = 0;         // 1/s, engine::damping_rate
    double dt_oscillation = 0; // s, oscillation limit / omega
    double dt_damping = 0;     // s, damping limit / lambda (HUGE_VAL if lambda = 0)
    double dt_stable = 0;      // s, the smaller
};
StepLimits step_limits(const engine::Scene& s);

/// Non-finite values in a run file's numeric datasets. NaN is the stated "no data" value of the
/// field's means where a cell has no samples (ux, uy, jx, jy, area_fraction) and of its standard
/// errors where it has fewer than 2 blocks (ux_se, uy_se): those are not counted; any other
/// NaN or infinity is.
struct FiniteCheck {
    long datasets = 0;     // numeric datasets read
    long bad_values = 0;   // non-finite values outside the allowed places
    std::string first_bad; // "<dataset> [index] = value" of the first one
};
FiniteCheck check_finite(const engine::io::RunFileReader& r);

/// The energy ledger rows of a run file (/observables/energy).
struct LedgerCheck {
    bool present = false;
    long rows = 0;
    long rows_with_work = 0;    // rows with wall work != 0 (the ratio below is defined)
    double max_relative = 0;    // max over rows with wall work != 0 of |residual| / |wall work|
    double at_time = 0;         // s from the drive start, of that row
    double last_relative = 0;   // the last row's |residual| / |wall work|
    double max_consistency = 0; // max |stored residual - recomputed| / (|E| + |W| + |D| + e0)
    bool finite = true;         // every row's parts are finite
};
LedgerCheck check_ledger(const engine::io::RunFileReader& r);

/// One run of the study.
struct StabilityCase {
    std::string folder; // run folder name (the run id)
    std::string file;   // run.h5 or run.failed.h5
    std::string group;  // "key=value, ..." where the case departs from the study's base ("base")
    std::string label;  // "<scheme> dt=<dt or auto>, <group>"
    engine::Scene scene;
    bool dt_auto = false;
    double dt = 0; // s, as run (/parameters@dt)
    StepLimits limits;
    std::string outcome;  // "stopped by guard", "failed (not the guard)", "completed"
    std::string phase;    // where a stop happened: "settle" or "shake" ("" if completed)
    double stop_time = 0; // s since the run's start (settling included)
    long stop_step = 0;
    std::string message; // the diagnosis (provenance error)
    LedgerCheck ledger;
    FiniteCheck finite;
    double ledger_bound = 0;           // the run's guard.max_ledger_residual
    bool ledger_closed = false;        // completed and every row within ledger_bound, consistent
    std::vector<std::string> problems; // why this case violates the study's contract (empty: ok)
};

struct StabilityStudy {
    std::string dir, out_dir;
    std::vector<std::string> varied; // the keys in which the runs differ (seed excluded)
    std::vector<StabilityCase> cases;
    std::vector<LeftOut> left_out;
    int stopped = 0, failed_other = 0, completed_closed = 0, violations = 0;
    int auto_runs = 0, auto_ok = 0;
    std::vector<std::string> files;
};

/// Classifies one run file (complete or failed); problems are filled by analyse_stability.
StabilityCase read_case(const std::string& path);

/// The study's contract for one case: no non-finite value and no ledger row beyond the guard's
/// bound in any output; a completed run's ledger closed (rows consistent to 1e-9); a dt: auto run
/// completed with its step at or below the stable limit. Returns the violations found.
std::vector<std::string> contract_problems(const StabilityCase& c);

/// Reads every run folder of dir/runs (run.h5, else run.failed.h5); throws gs::InputError if
/// dir/runs does not exist or holds no run file.
StabilityStudy analyse_stability(const std::string& dir, const AnalysisOptions& options,
                                 std::ostream* log);

/// Writes stability.csv and report.md into s.out_dir.
void write_stability(StabilityStudy& s);

} // namespace gs::analysis
