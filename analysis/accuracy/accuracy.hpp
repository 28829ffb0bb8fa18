// Accuracy and cost studies (README, "Accuracy and cost"): the collision level (one head-on
// collision per run, scene probe.kind = collision, against the exact ODE) and the bed level
// (the shaken scene at several integrators and time steps, seeds per point), joined into the
// run-time-against-error (Pareto) picture and the choice of the default integrator and dt.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/cli/options.hpp"
#include "analysis/fields/runs.hpp"

namespace gs::analysis {

/// One collision probe run.
struct CollisionRow {
    std::string id, integrator;
    double dt = 0, gamma_n = 0, r1 = 0, r2 = 0;
    bool wall = false;
    double eps = 0, eps_exact = 0, eps_error = 0;    // eps_error = eps - eps_exact
    double contact_time = 0, contact_time_exact = 0; // s
    double contact_time_error = 0;                   // relative
    double steps = 0, seconds_per_collision = 0;     // per collision (median of repeats)
};

/// Observed convergence order of one collision case: least-squares slope of ln|error| against
/// ln dt over the steps dt <= fit_dt_max.
struct OrderFit {
    std::string integrator;
    double gamma_n = 0, r1 = 0, r2 = 0;
    bool wall = false;
    double order_eps = 0, order_contact_time = 0;
    int points = 0;
};

/// Worst case over all collision cases at one (integrator, dt).
struct StepSummary {
    std::string integrator;
    double dt = 0;
    int cases = 0;
    double max_eps_error = 0, max_contact_time_error = 0; // absolute / relative, worst case
    std::string worst;                                    // the case with the largest eps error
    double median_steps = 0, median_seconds = 0;          // per collision
};

struct CollisionStudy {
    std::string dir, out_dir;
    std::vector<CollisionRow> rows;
    std::vector<OrderFit> fits;
    std::vector<StepSummary> steps;
    std::vector<LeftOut> left_out;
    double fit_dt_max = 2e-5; // s
    std::vector<std::string> files;
    std::string figures_note;
};

/// True if dir/runs holds at least one complete collision-probe run file.
bool is_collision_study(const std::string& dir);

/// Reads every complete probe run of dir/runs; throws gs::InputError if there is none.
CollisionStudy analyse_collisions(const std::string& dir);

/// Writes collisions.csv, orders.csv, steps.csv, fig_convergence (.png/.gp/.dat) and report.md
/// into out_dir (default dir/analysis).
void write_collision_study(CollisionStudy& c, const std::string& out_dir, bool figures,
                           std::ostream* log);

/// One (integrator, dt) point of a bed-level accuracy study.
struct BedPoint {
    std::string integrator;
    double dt = 0;
    int runs = 0, failed = 0;      // complete runs used; failed runs (guard stops)
    std::string failure;           // first failure's message
    double residual = 0;           // median over seeds of max_t |ledger residual| / |wall work|
    double seconds_per_cycle = 0;  // median wall seconds per simulated drive cycle
    double surface = 0;            // median surface height (cm), seed mean
    double S = 0, S_se = 0;        // surface-roll indicator, seed mean and its standard error
    double D = 0, D_se = 0;        // bulk-roll indicator (debiased D)
    double q_field = 0;            // field difference to the reference / its seed-noise value
    int cells = 0;                 // cells in the comparison
    double S_z = 0, D_z = 0;       // indicator differences to the reference in combined se
    double restitution_error = -1; // worst |eps error| at this (integrator, dt); < 0: unknown
    double contact_time_error = -1;
    bool reference = false, field_ok = false, on_front = false, chosen = false;
};

struct BedStudy {
    std::string dir, out_dir, collisions_dir;
    std::vector<BedPoint> points; // gear6 first, then verlet; dt ascending
    std::vector<LeftOut> left_out;
    int reference = -1;
    double q_threshold = 2.0; // field_ok: q_field below this (see README)
    double z_threshold = 3.0; // and both indicators within this many combined se
    double eps_threshold = 1e-3;
    double residual_threshold = 1e-3;
    std::string choice; // the chosen default, or why none could be chosen
    std::vector<std::string> files;
    std::string figures_note;
};

/// Bed-level study of dir (runs differing in integrator.scheme, integrator.dt and seed). If
/// collisions_dir is not empty its collision study supplies the restitution errors. Field and
/// indicators are computed with the options (columns, surface) as in `study analyze`.
BedStudy analyse_bed_accuracy(const std::string& dir, const std::string& collisions_dir,
                              AnalysisOptions options, std::ostream* log);

/// Writes accuracy.csv, fig_pareto and fig_field_error (.png/.gp/.dat) and report.md.
void write_bed_study(BedStudy& b, bool figures, std::ostream* log);

} // namespace gs::analysis
