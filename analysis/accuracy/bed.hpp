// Bed-level accuracy and cost study (docs/validation.md, "Accuracy and cost"): the shaken scene at
// several integrators and time steps, seeds per point, joined with the collision study into the
// run-time-against-error (Pareto) picture and the choice of the default integrator and dt.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/accuracy/collisions.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/options/options.hpp"

namespace gs::analysis {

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
    double q_threshold =
        2.0; // field_ok: q_field below this (docs/validation.md, "Accuracy and cost")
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
