// Collision-level accuracy study (docs/validation.md, "Accuracy and cost"): one head-on collision
// per run (scene probe.kind = collision) against the exact ODE; worst cases per (integrator, dt)
// and the observed convergence orders.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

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

} // namespace gs::analysis
