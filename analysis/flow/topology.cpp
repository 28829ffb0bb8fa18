// Roll cells and regime from the topology of the folded stream function (see topology.hpp).
#include "analysis/flow/topology.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace gs::analysis {

double critical_z(int m, double alpha, double dof) {
    if (m < 1) return std::numeric_limits<double>::infinity();
    const double p = alpha / (2.0 * m); // each tail of each point
    return dof > 0 ? gsl_cdf_tdist_Qinv(p, dof) : gsl_cdf_ugaussian_Qinv(p);
}

std::vector<double> scatter_se(const std::vector<const std::vector<double>*>& fields) {
    if (fields.empty()) return {};
    const std::size_t n = fields.front()->size();
    for (const auto* f : fields)
        if (f->size() != n) throw std::invalid_argument("scatter_se: fields of different sizes");
    std::vector<double> se(n, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < n; ++i) {
        double s = 0, s2 = 0;
        int k = 0;
        for (const auto* f : fields) {
            const double v = (*f)[i];
            if (!std::isfinite(v)) continue;
            s += v;
            s2 += v * v;
            ++k;
        }
        if (k < 2) continue;
        const double mean = s / k;
        const double var = std::max(0.0, (s2 - k * mean * mean) / (k - 1));
        se[i] = std::sqrt(var / k);
    }
    return se;
}

PooledSe pooled_se(const TopologyInput& in, const std::vector<char>& mask, double radius) {
    const std::size_t n = static_cast<std::size_t>(in.nx) * static_cast<std::size_t>(in.ny);
    PooledSe out;
    out.se.assign(n, std::numeric_limits<double>::quiet_NaN());
    out.dof = in.dof;
    auto ok = [&](int ix, int iy) {
        if (ix < 0 || ix >= in.nx || iy < 0 || iy >= in.ny) return false;
        const std::size_t c = in.at(ix, iy);
        return mask[c] != 0 && std::isfinite(in.se[c]) && in.se[c] > 0;
    };
    // The correlation of neighbouring variance estimates, per direction: with v = se^2, sum of
    // (v_i - v_j)^2 over the pairs against 2 Var(v) (1 - r), Var(v) = 2 sigma^4 / nu and
    // sigma^4 from the pairs' mean: E ((v_i + v_j) / 2)^2 = sigma^4 (1 + (1 + r) / nu).
    const double nu = in.dof;
    double rdir[2] = {1, 1};
    for (int dir = 0; dir < 2; ++dir) {
        double sd = 0, sm = 0;
        int pairs = 0;
        for (int iy = 0; iy < in.ny; ++iy)
            for (int ix = 0; ix < in.nx; ++ix) {
                const int jx = ix + (dir == 0), jy = iy + (dir == 1);
                if (!ok(ix, iy) || !ok(jx, jy)) continue;
                const double a = in.se[in.at(ix, iy)] * in.se[in.at(ix, iy)];
                const double b = in.se[in.at(jx, jy)] * in.se[in.at(jx, jy)];
                sd += (a - b) * (a - b);
                sm += 0.25 * (a + b) * (a + b);
                ++pairs;
            }
        double rd = 1;
        if (pairs >= 10 && nu > 0 && sm > 0) {
            rd = 0.5;
            for (int it = 0; it < 50; ++it) { // fixed point of r = 1 - sd / (4 sigma^4 / nu)
                const double sigma4 = sm / (1 + (1 + rd) / nu);
                rd = std::clamp(1 - sd / (4 * sigma4 / nu), 0.0, 1.0);
            }
        }
        rdir[dir] = rd;
    }
    out.r_x = rdir[0];
    out.r_y = rdir[1];
    const int reach = static_cast<int>(std::floor(radius + 1e-9));
    std::vector<int> sizes;
    for (int iy = 0; iy < in.ny; ++iy)
        for (int ix = 0; ix < in.nx; ++ix) {
            if (!ok(ix, iy)) continue;
            double v = 0;
            int k = 0;
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    if (dx * dx + dy * dy > radius * radius + 1e-9 || !ok(ix + dx, iy + dy))
                        continue;
                    const double s = in.se[in.at(ix + dx, iy + dy)];
                    v += s * s;
                    ++k;
                }
            out.se[in.at(ix, iy)] = std::sqrt(v / k);
            sizes.push_back(k);
        }
    if (sizes.empty() || !(nu > 0)) return out;
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2),
                     sizes.end());
    out.k = sizes[sizes.size() / 2];
    // A mean of k variance estimates of nu dof each with pairwise correlations r_ij has the
    // variance of k^2 / sum_ij r_ij independent ones: over the full disc, scaled to the median
    // pool (edge pools are smaller).
    std::vector<std::pair<int, int>> disc;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
            if (dx * dx + dy * dy <= radius * radius + 1e-9) disc.emplace_back(dx, dy);
    double sum = 0;
    for (const auto& [ax, ay] : disc)
        for (const auto& [bx, by] : disc)
            sum += std::pow(out.r_x, std::abs(ax - bx)) * std::pow(out.r_y, std::abs(ay - by));
    const double kd = static_cast<double>(disc.size());
    out.k_eff = std::max(1.0, kd * kd / sum * out.k / kd);
    out.dof = nu * out.k_eff;
    return out;
}

namespace {

struct Component {
    std::size_t peak = 0;
    double value = 0; // sign * psi at the peak (> 0)
    double se = 0;
    double saddle = 0; // highest separating saddle (sign * psi)
};

std::size_t find(std::vector<std::size_t>& parent, std::size_t i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

} // namespace

Topology classify_topology(const TopologyInput& in, const TopologySpec& spec) {
    const std::size_t n = static_cast<std::size_t>(in.nx) * static_cast<std::size_t>(in.ny);
    if (in.psi.size() != n || in.se.size() != n ||
        in.surface.size() != static_cast<std::size_t>(in.nx))
        throw std::invalid_argument("classify_topology: psi, se or surface of the wrong size");
    Topology t;
    // The searched points: inside the bed, with a usable standard error.
    std::vector<char> mask(n, 0);
    int first_col = in.nx;
    for (int iy = 0; iy < in.ny; ++iy)
        for (int ix = 0; ix < in.nx; ++ix) {
            const std::size_t c = in.at(ix, iy);
            const double h = in.surface[static_cast<std::size_t>(ix)];
            if (!(in.x(ix) >= in.wall) || !(in.y(iy) > in.bottom) || !(in.y(iy) < h)) continue;
            if (!std::isfinite(in.psi[c]) || !std::isfinite(in.se[c]) || !(in.se[c] > 0)) continue;
            mask[c] = 1;
            ++t.tests;
            first_col = std::min(first_col, ix);
        }
    const double a1 = in.spacing * in.spacing;
    t.bed_area = t.tests * a1;
    // The standard errors the tests use: each point's own, or pooled over its neighbours.
    std::vector<double> se_pooled;
    t.dof = in.dof;
    if (spec.pool_radius > 0 && in.dof > 0 && t.tests > 0) {
        PooledSe p = pooled_se(in, mask, spec.pool_radius);
        se_pooled = std::move(p.se);
        t.dof = p.dof;
        t.pool_rx = p.r_x;
        t.pool_ry = p.r_y;
        t.pool_k_eff = p.k_eff;
    }
    const std::vector<double>& se = se_pooled.empty() ? in.se : se_pooled;
    t.z_detect = critical_z(t.tests, spec.alpha, t.dof);
    t.z_present = std::max(t.z_detect, critical_z(t.tests, spec.alpha_present, t.dof));
    if (t.tests == 0) {
        t.regime = "undetermined";
        t.reason = "no point of the bed has a standard error";
        t.bulk = t.surface = "undetermined";
        return t;
    }

    // Watershed of sign * psi from the extrema down, per sign: a point joins the component of its
    // processed neighbours; where two components meet (a saddle), the weaker joins the stronger
    // unless its extremum lies significantly (z_present) above the saddle.
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    std::vector<Component> comp(n);
    std::vector<char> done(n, 0);
    std::vector<std::size_t> order;
    for (std::size_t c = 0; c < n; ++c)
        if (mask[c] && std::abs(in.psi[c]) > spec.region_z * se[c]) order.push_back(c);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(in.psi[a]) > std::abs(in.psi[b]);
    });
    for (std::size_t c : order) {
        const int ix = static_cast<int>(c % static_cast<std::size_t>(in.nx));
        const int iy = static_cast<int>(c / static_cast<std::size_t>(in.nx));
        const double s = in.psi[c] > 0 ? 1.0 : -1.0;
        const double v = s * in.psi[c];
        std::vector<std::size_t> roots;
        const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& d : nb) {
            const int jx = ix + d[0], jy = iy + d[1];
            if (jx < 0 || jx >= in.nx || jy < 0 || jy >= in.ny) continue;
            const std::size_t q = in.at(jx, jy);
            if (!done[q] || s * in.psi[q] <= 0) continue;
            const std::size_t r = find(parent, q);
            if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
        }
        done[c] = 1;
        if (roots.empty()) {
            comp[c] = Component{c, v, se[c], 0};
            continue;
        }
        std::sort(roots.begin(), roots.end(),
                  [&](std::size_t a, std::size_t b) { return comp[a].value > comp[b].value; });
        const std::size_t top = roots.front();
        parent[c] = top;
        for (std::size_t k = 1; k < roots.size(); ++k) {
            Component& w = comp[roots[k]];
            const double dz = (w.value - v) / std::hypot(w.se, se[c]);
            if (dz < t.z_present) {
                parent[roots[k]] = top;
                comp[top].saddle = std::max(comp[top].saddle, w.saddle);
            } else {
                w.saddle = std::max(w.saddle, v);
                comp[top].saddle = std::max(comp[top].saddle, v);
            }
        }
    }

    // Regions of the components: the points above region_level of the extremum (a superlevel
    // set of the basin, connected since every point joined through higher ones).
    struct Acc {
        int points = 0;
        double sx = 0, sy = 0, x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
        double d_wall = 1e300, d_surface = 1e300, d_bottom = 1e300, d_centre = 1e300; // gaps
    };
    std::vector<Acc> acc(n);
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::vector<std::size_t> member(n, kNone); // root of the region a point belongs to
    const double x_first = in.x(first_col), x_last = in.x(in.nx - 1);
    for (std::size_t c : order) {
        const std::size_t r = find(parent, c);
        if (std::abs(in.psi[c]) < spec.region_level * comp[r].value) continue;
        member[c] = r;
        const int ix = static_cast<int>(c % static_cast<std::size_t>(in.nx));
        const int iy = static_cast<int>(c / static_cast<std::size_t>(in.nx));
        const double x = in.x(ix), y = in.y(iy), h = in.surface[static_cast<std::size_t>(ix)];
        Acc& a = acc[r];
        ++a.points;
        a.sx += x;
        a.sy += y;
        a.x_min = std::min(a.x_min, x);
        a.x_max = std::max(a.x_max, x);
        a.y_min = std::min(a.y_min, y);
        a.y_max = std::max(a.y_max, y);
        a.d_wall = std::min(a.d_wall, x - x_first);
        a.d_surface = std::min(a.d_surface, h - y);
        a.d_bottom = std::min(a.d_bottom, y - in.bottom);
        a.d_centre = std::min(a.d_centre, x_last - x);
    }
    // A region touches a boundary when its gap to it is at most touch_band spacings plus the
    // strip where psi, closing linearly from the extremum (distance D) to zero at the boundary,
    // stays below the region's level: D max(region_level, region_z / z).
    auto touches = [&](double gap, double dist, double z) {
        const double strip = dist * std::max(spec.region_level, spec.region_z / z);
        return gap <= spec.touch_band * in.spacing + strip + 1e-9 * in.spacing;
    };

    std::vector<RollCell> all; // every component, significant or not
    for (std::size_t c : order) {
        if (find(parent, c) != c) continue;
        const Component& k = comp[c];
        const Acc& a = acc[c];
        RollCell cell;
        cell.sense = in.psi[k.peak] > 0 ? 1 : -1;
        cell.wall_flow = -cell.sense;
        const int px = static_cast<int>(k.peak % static_cast<std::size_t>(in.nx));
        const int py = static_cast<int>(k.peak / static_cast<std::size_t>(in.nx));
        const double z = k.value / k.se, xp = in.x(px), yp = in.y(py);
        const double hp = in.surface[static_cast<std::size_t>(px)];
        cell.touches_wall = touches(a.d_wall, xp - x_first, z);
        cell.touches_surface = touches(a.d_surface, hp - yp, z);
        cell.touches_bottom = touches(a.d_bottom, yp - in.bottom, z);
        cell.touches_centre = touches(a.d_centre, x_last - xp, z);
        cell.kind = cell.sense > 0 ? "bulk" : (cell.touches_surface ? "surface" : "buried");
        cell.extremum = in.psi[k.peak];
        cell.extremum_se = k.se;
        cell.z = z;
        cell.saddle = k.saddle;
        cell.x = xp;
        cell.y = yp;
        cell.points = a.points;
        cell.cx = a.sx / a.points;
        cell.cy = a.sy / a.points;
        cell.x_min = a.x_min;
        cell.x_max = a.x_max;
        cell.y_min = a.y_min;
        cell.y_max = a.y_max;
        cell.area = a.points * a1;
        cell.circulation = k.value;
        // Depth below the surface along the extremum's column, down the region's contiguous
        // points (a noise streak elsewhere in the region does not deepen it).
        int iy = py;
        while (iy > 0 && member[in.at(px, iy - 1)] == c)
            --iy;
        cell.depth = hp - in.y(iy);
        all.push_back(cell);
    }
    std::sort(all.begin(), all.end(),
              [](const RollCell& a, const RollCell& b) { return a.z > b.z; });

    // Presence per kind, and the order parameters.
    bool any_b = false, any_s = false, undet_b = false, undet_s = false, buried = false;
    bool undet_buried = false;
    bool first_b = true, first_s = true;
    for (const RollCell& c : all) {
        const bool is_b = c.kind == "bulk", is_s = c.kind == "surface";
        if (is_b && (first_b || c.circulation > t.gamma_bulk)) {
            first_b = false;
            t.gamma_bulk = c.circulation;
            t.gamma_bulk_se = c.extremum_se;
            t.z_bulk = c.z;
        }
        if (is_s && (first_s || c.circulation > t.gamma_surface)) {
            first_s = false;
            t.gamma_surface = c.circulation;
            t.gamma_surface_se = c.extremum_se;
            t.z_surface = c.z;
        }
        if (c.z > t.z_present) {
            t.cells.push_back(c);
            if (is_b) {
                any_b = true;
                t.area_bulk += c.area;
            } else if (is_s) {
                any_s = true;
                t.area_surface += c.area;
                t.boundary_depth = std::max(t.boundary_depth, c.depth);
            } else {
                buried = true;
            }
        } else if (c.z > t.z_detect) {
            undet_b = undet_b || is_b;
            undet_s = undet_s || is_s;
            undet_buried = undet_buried || (!is_b && !is_s);
        }
    }
    const double sum = t.gamma_bulk + t.gamma_surface;
    t.dominance = sum > 0 ? (t.gamma_surface - t.gamma_bulk) / sum : 0.0;
    t.bulk = any_b ? "present" : (undet_b ? "undetermined" : "absent");
    t.surface = any_s ? "present" : (undet_s ? "undetermined" : "absent");
    if (t.bulk == "undetermined" || t.surface == "undetermined") {
        t.regime = "undetermined";
        t.reason = std::string("a ")
                       .append(t.bulk == "undetermined" ? "bulk" : "surface")
                       .append(" cell is significant at the detection level but not at the "
                               "level that decides presence");
    } else if (any_b && any_s) {
        t.regime = "coexisting";
    } else if (any_b) {
        t.regime = "bulk rolls only";
    } else if (any_s) {
        t.regime = "surface rolls only";
    } else if (buried || undet_buried) {
        t.regime = "undetermined";
        t.reason = buried ? "the only significant cell is clockwise but does not reach the surface"
                          : "a clockwise cell that does not reach the surface is significant at "
                            "the detection level";
    } else {
        t.regime = "none";
    }
    return t;
}

} // namespace gs::analysis
