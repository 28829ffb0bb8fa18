// make_engine (bodies.hpp): the recipe and the law of a hand-built World.
#include "bodies.hpp"

#include <algorithm>

#include "engine/contact/recipe.hpp"

namespace gs::test {

engine::Engine make_engine(const std::vector<Body>& bodies, const World& w) {
    engine::Engine e;
    engine::Particles& p = e.sys.p;
    engine::Index ng = 0;
    for (const Body& b : bodies)
        ng += b.wall ? 0 : 1;
    p.resize(static_cast<engine::Index>(bodies.size()), ng);
    double lo = 1e300, hi = -1e300, rmax = 0;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        const Body& b = bodies[k];
        const double m = sphere_mass(w.density, b.r);
        p.x[k] = b.x;
        p.y[k] = b.y;
        p.vx[k] = b.wall ? 0 : b.vx;
        p.vy[k] = b.wall ? 0 : b.vy;
        p.omega[k] = b.wall ? 0 : b.omega;
        p.radius[k] = b.r;
        p.mass[k] = m;
        p.inv_mass[k] = b.wall ? 0 : 1 / m;
        p.inv_inertia[k] = b.wall ? 0 : 1 / (0.4 * m * b.r * b.r);
        if (b.wall) p.wall_x0[k - static_cast<std::size_t>(ng)] = b.x;
        lo = std::min({lo, b.x, b.y});
        hi = std::max({hi, b.x, b.y});
        rmax = std::max(rmax, b.r);
    }
    engine::CoeffRecipe rec;
    rec.k = 2.0 / 3.0 * w.y_eff;
    rec.gamma_n = w.gamma_n;
    rec.gamma_s = w.gamma_s;
    rec.overlap_fraction = 1.0;
    rec.k_t_ratio = w.k_t_ratio;
    rec.gamma_t = w.gamma_t;
    rec.v_ref = w.v_ref;
    rec.gamma_n_wall = w.gamma_n_wall;
    rec.gamma_s_wall = w.gamma_s_wall;
    rec.gamma_t_wall = w.gamma_t_wall;
    auto& roll = std::get<engine::contact::ConstantTorque::Params>(rec.parts);
    roll.mu_roll = w.rolling.mu_roll;
    roll.mu_roll_wall = w.rolling.mu_roll_wall;
    roll.omega_roll = w.rolling.omega_roll;
    const double pad = 50 * rmax;
    engine::NeighborList::Geometry g{lo - pad, hi + pad, lo - pad, hi + pad, 2 * rmax + w.skin};
    e.sys.recipe = rec;
    e.sys.nl.setup(g, w.skin, rec, w.flat);
    e.sys.mu = w.mu;
    e.sys.mu_wall = w.mu_wall;
    e.sys.gravity = w.gravity;
    e.sys.dt = w.dt;
    const bool damping = w.gamma_n > 0 || w.gamma_n_wall.value_or(0) > 0;
    const bool friction = w.friction && (w.mu > 0 || w.mu_wall.value_or(0) > 0);
    constexpr int ct = engine::contact::rolling_index<engine::contact::ConstantTorque>;
    const int rolling = engine::contact::rolling_active(ct, rec.parts) ? ct : 0;
    e.configure(engine::contact::select_law(
                    damping, w.clamp,
                    friction ? w.tangential : engine::contact::TangentialLaw::none, rolling),
                w.gear6, w.ledger);
    e.init();
    return e;
}

} // namespace gs::test
