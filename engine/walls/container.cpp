// Wall-particle layout of the container (see container.hpp).
#include "engine/walls/container.hpp"

#include <algorithm>

namespace gs::engine {

ContainerLayout build_container(const ContainerSpec& c, Rng& rng) {
    ContainerLayout out;
    const double L = c.width;
    const double g = c.wall_gap; // surface gap between neighbours (0: touching)
    auto draw = [&] { return rng.uniform(c.wall_radii.min, c.wall_radii.max); };
    const double ra = draw(), rb = draw();
    if (c.bottom == BottomKind::particles) {
        // Bottom chain from the left corner (0, 0) towards the right corner (L, 0); the corner
        // particles belong to the side walls, the others follow the bottom's own distribution
        // and gap (by default the side walls').
        const RadiusRange rr = c.bottom_radii();
        const double gb = c.bottom_spacing();
        std::vector<double> radii{ra};
        std::vector<double> xs{0.0};
        for (;;) {
            const double r2 = rng.uniform(rr.min, rr.max);
            const double x2 = xs.back() + radii.back() + r2 + gb;
            if (x2 + r2 + gb + rb > L) break;
            xs.push_back(x2);
            radii.push_back(r2);
        }
        const double leftover = L - (xs.back() + radii.back() + gb + rb);
        const double gap = leftover / static_cast<double>(xs.size()); // joints incl. the last one
        for (std::size_t k = 0; k < xs.size(); ++k)
            out.particles.push_back({xs[k] + gap * static_cast<double>(k), 0.0, radii[k]});
    } else {
        out.particles.push_back({0.0, 0.0, ra}); // the corners only; the floor is flat
        out.floor = true;
        out.y_floor = c.floor_height();
    }
    out.particles.push_back({L, 0.0, rb});
    // Side columns, starting on the corner particles.
    double tops[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
        const double xw = side == 0 ? 0.0 : L;
        double y = 0.0, r = side == 0 ? ra : rb;
        for (;;) {
            const double r2 = draw();
            const double y2 = y + r + r2 + g;
            if (y2 > c.wall_height) break;
            out.particles.push_back({xw, y2, r2});
            y = y2;
            r = r2;
        }
        tops[side] = y + r;
    }
    out.y_top_left = tops[0];
    out.y_top_right = tops[1];
    const double rmean = 0.5 * (c.wall_radii.min + c.wall_radii.max);
    out.x_flat_left = rmean;
    out.x_flat_right = L - rmean;
    return out;
}

} // namespace gs::engine
