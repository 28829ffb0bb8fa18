// Column profiles, mirror folding and seed averages (see profiles.hpp).
#include "analysis/profiles/profiles.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "analysis/fields/surface.hpp"

namespace gs::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Profile empty_profile(const Grid& g) {
    Profile p;
    const auto n = static_cast<std::size_t>(g.ny);
    for (auto* v : {&p.u, &p.se, &p.phi})
        v->assign(n, nan);
    p.samples.assign(n, 0.0);
    p.y.resize(n);
    for (int iy = 0; iy < g.ny; ++iy)
        p.y[static_cast<std::size_t>(iy)] = g.y(iy);
    return p;
}
} // namespace

Profile column_profile(const Field& f, double x, double width, Component c, double sign) {
    const Grid& g = f.grid;
    Profile p = empty_profile(g);
    const auto cells = column_weights(g, x, width);
    const std::vector<double>& u = c == Component::ux ? f.ux : f.uy;
    const std::vector<double>& se = c == Component::ux ? f.ux_se : f.uy_se;
    for (int iy = 0; iy < g.ny; ++iy) {
        double w = 0, s = 0, v = 0, ph = 0, a = 0, n = 0, wse = 0;
        for (const auto& [ix, ov] : cells) {
            const std::size_t k = g.at(ix, iy);
            if (std::isfinite(f.phi[k])) {
                ph += ov * f.phi[k];
                a += ov;
            }
            const double nk = f.samples[k];
            if (!(nk > 0) || !std::isfinite(u[k])) continue;
            const double wk = ov * nk;
            w += wk;
            s += wk * u[k];
            n += ov / g.cell * nk;
            if (std::isfinite(se[k])) {
                v += wk * wk * se[k] * se[k];
                wse += wk;
            }
        }
        const auto r = static_cast<std::size_t>(iy);
        p.samples[r] = n;
        if (a > 0) p.phi[r] = ph / a;
        if (w > 0) {
            p.u[r] = sign * s / w;
            if (wse > 0) p.se[r] = std::sqrt(v) / wse;
        }
    }
    return p;
}

FoldedColumn folded_column(const Field& f, const std::vector<double>& surface, double x,
                           double width, Component c) {
    const Grid& g = f.grid;
    FoldedColumn fc;
    fc.x = x;
    fc.x_mirror = g.width() - x;
    const double sign = c == Component::ux ? -1.0 : 1.0;
    fc.left = column_profile(f, x, width, c);
    fc.h_left = column_surface(g, surface, x, width);
    const bool centre = std::abs(fc.x_mirror - x) < 1e-9 * g.width();
    if (centre) {
        fc.right = fc.left;
        fc.folded = fc.left;
        fc.h_right = fc.h = fc.h_left;
        return fc;
    }
    fc.right = column_profile(f, fc.x_mirror, width, c, sign);
    fc.h_right = column_surface(g, surface, fc.x_mirror, width);
    fc.h = std::isfinite(fc.h_left) && std::isfinite(fc.h_right) ? 0.5 * (fc.h_left + fc.h_right)
           : std::isfinite(fc.h_left)                            ? fc.h_left
                                                                 : fc.h_right;
    fc.folded = empty_profile(g);
    for (std::size_t r = 0; r < fc.folded.y.size(); ++r) {
        const double nl = std::isfinite(fc.left.u[r]) ? fc.left.samples[r] : 0.0;
        const double nr = std::isfinite(fc.right.u[r]) ? fc.right.samples[r] : 0.0;
        fc.folded.samples[r] = nl + nr;
        const double pl = fc.left.phi[r], pr = fc.right.phi[r];
        fc.folded.phi[r] = std::isfinite(pl) && std::isfinite(pr) ? 0.5 * (pl + pr)
                           : std::isfinite(pl)                    ? pl
                                                                  : pr;
        if (!(nl + nr > 0)) continue;
        double s = 0, v = 0, nse = 0;
        const std::array<std::array<double, 3>, 2> sides = {
            {{nl, fc.left.u[r], fc.left.se[r]}, {nr, fc.right.u[r], fc.right.se[r]}}};
        for (const auto& [n, u, e] : sides) {
            if (!(n > 0)) continue;
            s += n * u;
            if (std::isfinite(e)) {
                v += n * n * e * e;
                nse += n;
            }
        }
        fc.folded.u[r] = s / (nl + nr);
        if (nse > 0) fc.folded.se[r] = std::sqrt(v) / nse;
    }
    return fc;
}

MeanProfile mean_profile(const std::vector<const Profile*>& seeds) {
    MeanProfile m;
    if (seeds.empty()) return m;
    const std::size_t ny = seeds.front()->y.size();
    m.y = seeds.front()->y;
    m.mean.assign(ny, nan);
    m.se_seeds.assign(ny, nan);
    m.se_within.assign(ny, nan);
    m.n.assign(ny, 0);
    for (std::size_t r = 0; r < ny; ++r) {
        double s = 0, s2 = 0, v = 0;
        int n = 0, nse = 0;
        for (const Profile* p : seeds) {
            if (r >= p->u.size() || !std::isfinite(p->u[r])) continue;
            s += p->u[r];
            s2 += p->u[r] * p->u[r];
            if (std::isfinite(p->se[r])) {
                v += p->se[r] * p->se[r];
                ++nse;
            }
            ++n;
        }
        m.n[r] = n;
        if (n == 0) continue;
        m.mean[r] = s / n;
        if (nse > 0) m.se_within[r] = std::sqrt(v) / nse;
        if (n >= 2) {
            const double var = std::max(0.0, (s2 - s * s / n) / (n - 1));
            m.se_seeds[r] = std::sqrt(var / n);
        }
    }
    return m;
}

} // namespace gs::analysis
