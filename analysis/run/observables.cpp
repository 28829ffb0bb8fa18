// The table of named per-run observables (see observables.hpp).
#include "analysis/run/observables.hpp"

#include <cmath>
#include <limits>

#include "analysis/output/files.hpp"
#include "engine/core/errors.hpp"

namespace gs::analysis {

namespace {

using T = Observable::Type;
using Src = Observable::Source;
using A = RunAnalysis;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The stream-function observables need a bed: NaN (or "") when the run has no surface.
double with_bed(const A& a, double v) {
    return std::isfinite(a.h) ? v : kNaN;
}
std::string with_bed(const A& a, const std::string& v) {
    return std::isfinite(a.h) ? v : std::string();
}

} // namespace

const std::vector<Observable>& observables() {
    // The first fifteen in the order `study analyze --kind sensitivity-global` has always
    // listed them; new ones are appended.
    static const std::vector<Observable> t = {
        {"S", T::number, "surface-roll indicator: mean u_x over the top band, cm per interval",
         [](const A& a) { return a.ind.S; }},
        {"R", T::number, "return flow of a surface roll (mean u_x over its lobe), cm per interval",
         [](const A& a) { return a.ind.R; }},
        {"D", T::number, "bulk-roll indicator with its noise floor, cm per interval",
         [](const A& a) { return a.ind.D; }},
        {"D_raw", T::number, "(1/H) int min(u_y, 0) dy of the wall column, cm per interval",
         [](const A& a) { return a.ind.D_raw; }},
        {"uy_wall", T::number,
         "mean u_y of the wall column over (bottom, h - band), cm per interval",
         [](const A& a) { return a.uy_wall; }},
        {"surface", T::number, "median free-surface height h, cm", [](const A& a) { return a.h; }},
        {"regime", T::category, "column regime from the per-run presence tests", nullptr,
         [](const A& a) { return a.ind.regime; }},
        {"regime_pattern", T::category, "regime of the stream-function pattern", nullptr,
         [](const A& a) { return with_bed(a, a.pattern.regime); }},
        {"regime_topology", T::category, "regime of the closed stream function's topology", nullptr,
         [](const A& a) { return with_bed(a, a.topo.regime); }},
        {"dominance", T::number, "Q = (G_s - G_b) / (G_s + G_b) of the topology, -1 .. 1",
         [](const A& a) { return with_bed(a, a.topo.dominance); }},
        {"G_bulk", T::number,
         "G_b: strongest counter-clockwise extremum of the folded psi, g per interval",
         [](const A& a) { return with_bed(a, a.topo.gamma_bulk); }},
        {"G_surface", T::number,
         "G_s: strongest clockwise extremum reaching the surface, g per interval",
         [](const A& a) { return with_bed(a, a.topo.gamma_surface); }},
        {"diss_normal", T::number, "normal dissipation rate over the averaged cycles, erg/s",
         [](const A& a) { return a.ledger.diss_normal; }, nullptr, Src::ledger},
        {"diss_tangential", T::number,
         "tangential dissipation rate over the averaged cycles, erg/s",
         [](const A& a) { return a.ledger.diss_tangential; }, nullptr, Src::ledger},
        {"wall_power", T::number, "power the walls put in over the averaged cycles, erg/s",
         [](const A& a) { return a.ledger.wall_power; }, nullptr, Src::ledger},
        {"W", T::number, "wall flow: mean u_y of the wall column over (bottom, h), cm per interval",
         [](const A& a) { return a.W; }},
        {"W_se", T::number, "standard error of W from the field's blocks, cm per interval",
         [](const A& a) { return a.W_se; }},
        {"uy_wall_se", T::number, "standard error of uy_wall, cm per interval",
         [](const A& a) { return a.uy_wall_se; }},
        {"S_se", T::number, "standard error of S, cm per interval",
         [](const A& a) { return a.ind.S_se; }},
        {"D_ho", T::number, "cross-fitted signed bulk-roll indicator, cm per interval",
         [](const A& a) { return a.ind.D_ho; }},
        {"D_ho_se", T::number, "standard error of D_ho, cm per interval",
         [](const A& a) { return a.ind.D_ho_se; }},
        {"G_bulk_se", T::number, "standard error of G_bulk, g per interval",
         [](const A& a) { return with_bed(a, a.topo.gamma_bulk_se); }},
        {"G_surface_se", T::number, "standard error of G_surface, g per interval",
         [](const A& a) { return with_bed(a, a.topo.gamma_surface_se); }},
        {"area_bulk", T::number, "area of the significant bulk cells, cm^2",
         [](const A& a) { return with_bed(a, a.topo.area_bulk); }},
        {"area_surface", T::number, "area of the significant surface cells, cm^2",
         [](const A& a) { return with_bed(a, a.topo.area_surface); }},
        {"surface_depth", T::number, "depth the significant surface cells reach, cm",
         [](const A& a) { return with_bed(a, a.topo.boundary_depth); }},
        {"ledger_residual", T::number, "max |ledger residual| / |wall work at the end|",
         [](const A& a) { return a.ledger.residual; }, nullptr, Src::ledger},
        {"seconds_per_cycle", T::number, "wall-clock seconds per drive cycle",
         [](const A& a) { return a.seconds_per_cycle; }, nullptr, Src::file},
    };
    return t;
}

const Observable* find_observable(std::string_view name) {
    for (const Observable& o : observables())
        if (o.name == name) return &o;
    return nullptr;
}

std::string observable_names() {
    std::string s;
    for (const Observable& o : observables())
        s += (s.empty() ? "" : ", ") + o.name;
    return s;
}

double observable_number(const RunAnalysis& a, std::string_view name) {
    const Observable* o = find_observable(name);
    if (!o || o->type != T::number)
        throw InputError("observable '" + std::string(name) + "': expected a numeric one of " +
                         observable_names());
    return o->number(a);
}

std::string observable_cell(const Observable& obs, const RunAnalysis& a) {
    if (obs.type == T::category) return obs.category(a);
    return format_roundtrip(obs.number(a), "");
}

} // namespace gs::analysis
