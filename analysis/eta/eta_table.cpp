// eta side by side: paper formula, exact ODE, Pade, engine collision (see eta_table.hpp).
#include "analysis/eta/eta_table.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "analysis/output/csv_table.hpp"
#include "engine/run/probes.hpp"
#include "engine/run/setup.hpp"
#include "theory/restitution.hpp"

namespace gs::analysis {

EtaSetup eta_setup(const engine::Scene& s) {
    EtaSetup e;
    e.y_eff = s.material.y_eff;
    e.density = s.grains.density;
    e.v = 2.0 * std::numbers::pi * s.drive.frequency * s.drive.amplitude;
    e.clamp = s.material.clamp == engine::ClampPolicy::zero;
    e.integrator = s.integrator.kind;
    e.dt = engine::resolved_dt(s);
    return e;
}

EtaRow eta_row(const EtaSetup& st, double gamma_n, double r1, double r2, bool wall) {
    EtaRow r;
    r.gamma_n = gamma_n;
    r.kind = wall ? "wall" : "pair";
    r.r1 = r1;
    r.r2 = r2;
    r.v = st.v;
    const theory::Contact c =
        theory::sphere_pair(st.y_eff, gamma_n, st.density, r1, r2, wall, st.clamp);
    r.vstar = theory::vstar(c, st.v);
    r.eta_paper = gamma_n > 0 ? theory::paper_eta(c, st.v) : 0.0;
    const double ep = theory::pade_restitution(r.vstar);
    r.eta_pade = 1.0 - ep * ep;
    const theory::CollisionResult ex = theory::exact_collision(c, st.v);
    r.eps_exact = ex.eps;
    r.eta_exact = 1.0 - ex.eps * ex.eps;
    r.contact_time_exact = ex.contact_time;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.eps_engine = r.eta_engine = r.contact_time_engine = nan;
    if (st.engine) {
        engine::CollideSpec cs;
        cs.r1 = r1;
        cs.r2 = r2;
        cs.v = st.v;
        cs.gamma_n = gamma_n;
        cs.y_eff = st.y_eff;
        cs.density = st.density;
        cs.wall = wall;
        cs.clamp = st.clamp;
        cs.integrator = st.integrator;
        cs.dt = st.dt;
        const engine::CollideResult er = engine::collide(cs);
        r.eps_engine = er.eps;
        r.eta_engine = 1.0 - er.eps * er.eps;
        r.contact_time_engine = er.contact_time;
    }
    return r;
}

std::vector<EtaRow> eta_table(const EtaSetup& st, const std::vector<double>& gammas,
                              const std::vector<double>& radii) {
    std::vector<EtaRow> rows;
    for (double g : gammas)
        for (double r : radii)
            for (bool wall : {false, true})
                rows.push_back(eta_row(st, g, r, r, wall));
    return rows;
}

namespace {

/// One number with a printf format.
std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

/// A column of one number of the row, printed with format f.
CsvTable<EtaRow>::Column number(const char* name, double EtaRow::*field, const char* f) {
    return {name, [field, f](const EtaRow& r) { return fmt(f, r.*field); }};
}

const CsvTable<EtaRow>& eta_columns() {
    static const CsvTable<EtaRow> t{
        {"point", [](const EtaRow& r) { return r.point; }},
        number("gamma_n", &EtaRow::gamma_n, "%.8g"),
        {"kind", [](const EtaRow& r) { return r.kind; }},
        number("r1", &EtaRow::r1, "%.6g"),
        number("r2", &EtaRow::r2, "%.6g"),
        number("v", &EtaRow::v, "%.8g"),
        number("vstar", &EtaRow::vstar, "%.8g"),
        number("eta_paper", &EtaRow::eta_paper, "%.8g"),
        number("eta_pade", &EtaRow::eta_pade, "%.8g"),
        number("eta_exact", &EtaRow::eta_exact, "%.8g"),
        number("eta_engine", &EtaRow::eta_engine, "%.8g"),
        number("eps_exact", &EtaRow::eps_exact, "%.10g"),
        number("eps_engine", &EtaRow::eps_engine, "%.10g"),
        number("contact_time_exact", &EtaRow::contact_time_exact, "%.8g"),
        number("contact_time_engine", &EtaRow::contact_time_engine, "%.8g"),
    };
    return t;
}

} // namespace

std::string eta_csv_header() {
    return eta_columns().header();
}

std::string eta_csv_row(const EtaRow& r) {
    return eta_columns().row(r);
}

} // namespace gs::analysis
