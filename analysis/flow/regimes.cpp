// The topology classifier's inputs in the study analysis, and the disagreements (regimes.hpp).
#include "analysis/flow/regimes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "analysis/flow/stream.hpp"
#include "analysis/output/files.hpp"

namespace gs::analysis {

namespace {

/// The fallback without block errors of psi (no face fluxes): stream_pattern's fold at the cell
/// centres, its standard error from the flux errors.
TopologyInput cell_input(const Field& f, const std::vector<double>& surface, double bottom) {
    PatternSpec ps;
    ps.bottom = bottom;
    ps.smooth = false; // the classifier tests the values whose standard error it has
    const Pattern p = stream_pattern(f, 0.5 * f.grid.height(), ps);
    TopologyInput in;
    in.nx = p.half.nx;
    in.ny = p.half.ny;
    in.spacing = p.half.cell;
    in.x0 = in.y0 = 0.5 * p.half.cell;
    in.psi = p.psi_fold;
    in.se = p.psi_fold_se;
    in.surface.resize(static_cast<std::size_t>(in.nx));
    for (int ix = 0; ix < in.nx; ++ix) {
        const double l = surface[static_cast<std::size_t>(ix)];
        const double r = surface[static_cast<std::size_t>(f.grid.nx - 1 - ix)];
        in.surface[static_cast<std::size_t>(ix)] =
            std::isfinite(l) && std::isfinite(r) ? 0.5 * (l + r) : (std::isfinite(l) ? l : r);
    }
    std::vector<double> b;
    for (int iy = 0; iy < f.grid.ny; ++iy)
        for (int ix = 0; ix < f.grid.nx; ++ix) {
            const double y = f.grid.y(iy), hs = surface[static_cast<std::size_t>(ix)];
            if (y > bottom && y < hs && f.blocks[f.grid.at(ix, iy)] > 0)
                b.push_back(f.blocks[f.grid.at(ix, iy)]);
        }
    if (!b.empty()) {
        std::nth_element(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(b.size() / 2), b.end());
        in.dof = std::max(0.0, b[b.size() / 2] - 1);
    }
    return in;
}

/// Mean of the finite values of a and b (NaN if neither).
double mean_finite(double a, double b) {
    return std::isfinite(a) && std::isfinite(b) ? 0.5 * (a + b) : (std::isfinite(a) ? a : b);
}

} // namespace

TopologyInput topology_input(const Field& f, const std::vector<double>& surface, double bottom) {
    return topology_input(f, stream_of(f), surface, bottom);
}

TopologyInput topology_input(const Field& f, const StreamFunction& sf,
                             const std::vector<double>& surface, double bottom) {
    if (sf.se_blocks < 2) return cell_input(f, surface, bottom);
    // The closed psi at the grid nodes (i cell, j cell), folded: node i with its mirror nx - i;
    // the half keeps i = 0 .. nx / 2 (the mirror plane itself when nx is even, where the fold is
    // 0). The error of the fold from the blocks' folded values (stream.hpp psi_fold_se).
    const Grid& g = f.grid;
    TopologyInput in;
    in.nx = g.nx / 2 + 1;
    in.ny = g.ny + 1;
    in.spacing = g.cell;
    in.x0 = in.y0 = 0;
    in.psi.resize(static_cast<std::size_t>(in.nx) * static_cast<std::size_t>(in.ny));
    in.se.resize(in.psi.size());
    for (int j = 0; j < in.ny; ++j)
        for (int i = 0; i < in.nx; ++i) {
            const std::size_t l = sf.at(i, j), r = sf.at(g.nx - i, j);
            in.psi[in.at(i, j)] = 0.5 * (sf.psi[l] - sf.psi[r]);
            in.se[in.at(i, j)] = sf.psi_fold_se.size() == sf.psi.size()
                                     ? sf.psi_fold_se[l]
                                     : 0.5 * std::hypot(sf.psi_se[l], sf.psi_se[r]);
        }
    // The surface at a node: the mean of the two columns beside it, folded.
    auto col = [&](int ix) {
        return ix >= 0 && ix < g.nx ? surface[static_cast<std::size_t>(ix)]
                                    : std::numeric_limits<double>::quiet_NaN();
    };
    in.surface.resize(static_cast<std::size_t>(in.nx));
    for (int i = 0; i < in.nx; ++i)
        in.surface[static_cast<std::size_t>(i)] = mean_finite(
            mean_finite(col(i - 1), col(i)), mean_finite(col(g.nx - i - 1), col(g.nx - i)));
    in.dof = static_cast<double>(sf.se_blocks) - 1;
    return in;
}

TopologyInput pool_topology_inputs(const std::vector<const TopologyInput*>& runs, double& kappa) {
    if (runs.empty()) throw std::invalid_argument("pool_topology_inputs: no runs");
    kappa = std::numeric_limits<double>::quiet_NaN();
    const TopologyInput& a = *runs.front();
    if (runs.size() == 1) return a;
    for (const TopologyInput* r : runs)
        if (r->nx != a.nx || r->ny != a.ny || std::abs(r->spacing - a.spacing) > 1e-9 * a.spacing)
            throw std::invalid_argument("pool_topology_inputs: runs on different lattices");
    TopologyInput p = a;
    const std::size_t n = a.psi.size();
    const double k = static_cast<double>(runs.size());
    std::vector<const std::vector<double>*> psis;
    for (const TopologyInput* r : runs)
        psis.push_back(&r->psi);
    const std::vector<double> se_seeds = scatter_se(psis);
    double v_seeds = 0, v_blocks = 0;
    p.dof = 0;
    for (const TopologyInput* r : runs)
        p.dof += r->dof;
    for (std::size_t c = 0; c < n; ++c) {
        double s = 0, v = 0;
        bool ok = true;
        for (const TopologyInput* r : runs) {
            if (!std::isfinite(r->psi[c]) || !std::isfinite(r->se[c])) ok = false;
            s += r->psi[c];
            v += r->se[c] * r->se[c];
        }
        p.psi[c] = ok ? s / k : std::numeric_limits<double>::quiet_NaN();
        p.se[c] = ok ? std::sqrt(v) / k : std::numeric_limits<double>::quiet_NaN();
        if (ok && std::isfinite(se_seeds[c]) && p.se[c] > 0) {
            v_seeds += se_seeds[c] * se_seeds[c];
            v_blocks += p.se[c] * p.se[c];
        }
    }
    if (v_blocks > 0) kappa = std::sqrt(v_seeds / v_blocks);
    const double scale = std::isfinite(kappa) ? std::max(1.0, kappa) : 1.0;
    for (double& s : p.se)
        s *= scale;
    for (std::size_t ix = 0; ix < p.surface.size(); ++ix) {
        double s = 0;
        for (const TopologyInput* r : runs)
            s += r->surface[ix];
        p.surface[ix] = s / k;
    }
    return p;
}

std::string column_presence(Presence p) {
    return p == Presence::present ? "present" : (p == Presence::absent ? "absent" : "undetermined");
}

std::string regime_disagreement(const ColumnIndicators& ind, const Topology& t,
                                const AnalysisOptions& o) {
    auto same = [](const std::string& col, const std::string& topo) {
        return col == topo || (col == "unclear" && topo == "undetermined");
    };
    if (same(ind.regime, t.regime)) return "";
    if (t.regime == "undetermined") return "topology undetermined: " + t.reason;
    if (ind.regime == "unclear")
        return "column indicators unclear (S = " + format_g(ind.S, 3) + " ± " +
               format_g(ind.S_se, 3) + " without a significant return flow, or no standard errors)";
    std::vector<std::string> why;
    const std::string cs = column_presence(ind.surface), cb = column_presence(ind.bulk);
    const double xs = o.surface_x, xb = o.bulk_x, w = 0.5 * o.column_width;
    // A cell's region covers a column if its extent reaches the column's strip.
    auto reaches = [&](const std::string& kind, double x) {
        bool any = false;
        for (const RollCell& c : t.cells)
            if (c.kind == kind && c.x_min <= x + w && c.x_max >= x - w) any = true;
        return any;
    };
    if (t.surface == "present" && cs != "present") {
        if (!reaches("surface", xs)) {
            double reach = 0;
            for (const RollCell& c : t.cells)
                if (c.kind == "surface") reach = std::max(reach, c.x_max);
            why.push_back("the surface cell does not reach the column x = " + format_g(xs, 3) +
                          " (it ends at x = " + format_g(reach, 3) + ")");
        } else {
            why.push_back("a surface cell covers x = " + format_g(xs, 3) +
                          " but S = " + format_g(ind.S, 3) + " ± " + format_g(ind.S_se, 3) +
                          " over the top " + format_g(o.surface_band, 3) +
                          " cm is not significant with a return flow there");
        }
    }
    if (cs == "present" && t.surface != "present")
        why.push_back("the column's S is significant (" + format_g(ind.S, 3) + " ± " +
                      format_g(ind.S_se, 3) + " at " + format_g(o.significance, 3) +
                      " se) but no clockwise cell at the surface is at the field-wide level "
                      "(strongest |z| = " +
                      format_g(t.z_surface, 3) + ", needed " + format_g(t.z_present, 3) + ")");
    if (t.bulk == "present" && cb != "present") {
        if (!reaches("bulk", xb))
            why.push_back("the bulk cell does not reach the column x = " + format_g(xb, 3));
        else
            why.push_back("a bulk cell covers x = " + format_g(xb, 3) +
                          " but D = " + format_g(ind.D, 3) + " ± " + format_g(ind.D_se, 3) +
                          " is not significantly negative there");
    }
    if (cb == "present" && t.bulk != "present")
        why.push_back("the column's D is significant (" + format_g(ind.D, 3) + " ± " +
                      format_g(ind.D_se, 3) +
                      ") but no counter-clockwise cell is at the field-wide level (strongest "
                      "|z| = " +
                      format_g(t.z_bulk, 3) + ", needed " + format_g(t.z_present, 3) + ")");
    if (why.empty()) why.push_back("columns '" + ind.regime + "', topology '" + t.regime + "'");
    std::string s;
    for (const std::string& x : why)
        s += (s.empty() ? "" : "; ") + x;
    return s;
}

} // namespace gs::analysis
