// Relative energy loss eta = 1 - eps^2 of a head-on collision, three ways side by side
// (docs/model.md §2): the paper's lowest-order formula (§2.3), the exact two-body ODE integrated
// with GSL odeiv2 (§2.1, §2.5) with the [MP11] Pade for reference (§2.2), and the engine's own
// collision (engine::collide, what `study collide` runs, §2.5(c)).
#pragma once

#include <string>
#include <vector>

#include "engine/scene/scene.hpp"

namespace gs::analysis {

/// Material and numerics shared by the rows.
struct EtaSetup {
    double y_eff = 1e8;   // dyn/cm^2
    double density = 2.0; // g/cm^3
    double v = 251.327;   // cm/s, approach speed (the drive's peak velocity 2 pi f A)
    bool clamp = true;
    engine::IntegratorKind integrator = engine::IntegratorKind::gear6;
    double dt = 2e-5;   // s, engine collision step
    bool engine = true; // run the engine collision
};

/// The study's values: y_eff, density, v = 2 pi f A, clamp, integrator and resolved dt.
EtaSetup eta_setup(const engine::Scene& s);

struct EtaRow {
    std::string point = "grid"; // "grid", or the transition it belongs to
    double gamma_n = 0;
    std::string kind; // "pair" (two free spheres) or "wall" (sphere vs immovable wall particle)
    double r1 = 0, r2 = 0, v = 0;
    double vstar = 0;
    double eta_paper = 0, eta_pade = 0, eta_exact = 0, eta_engine = 0;
    double eps_exact = 0, eps_engine = 0;
    double contact_time_exact = 0, contact_time_engine = 0; // s
};

/// One row; eta_engine and eps_engine are NaN when setup.engine is false.
EtaRow eta_row(const EtaSetup& setup, double gamma_n, double r1, double r2, bool wall);

/// Rows for every gamma_n, radius (r1 = r2 = R) and both kinds.
std::vector<EtaRow> eta_table(const EtaSetup& setup, const std::vector<double>& gammas,
                              const std::vector<double>& radii);

/// The eta.csv header line and one row (comma-separated, no newline), from one column list.
std::string eta_csv_header();
std::string eta_csv_row(const EtaRow& r);

} // namespace gs::analysis
