// The rough container (docs/model.md §1.1): rows of touching wall particles along the bottom and
// both side walls, drawn from the wall radius distribution, plus the geometry of the flat walls
// that continue the side walls upward. Container frame: side-wall centre lines at x = 0 and
// x = width, bottom row centred on y = 0.
#pragma once

#include <vector>

#include "engine/core/rng.hpp"
#include "engine/scene/scene.hpp"

namespace gs::engine {

struct WallParticle {
    double x, y, r;
};

struct ContainerLayout {
    std::vector<WallParticle> particles;
    double y_top_left = 0, y_top_right = 0; // top surface of each column's highest particle
    double x_flat_left = 0; // flat-wall plane positions (mean wall radius inside the centre lines)
    double x_flat_right = 0;
    bool floor = false; // container.bottom: flat: the floor y = y_floor between the corners
    double y_floor = 0;
};

/// Bottom row spanning [0, width] between two corner particles, the leftover length (less than
/// the diameter 2 r_max of the particle that no longer fitted) spread evenly over the J joints,
/// so every gap is below 2 r_max / J (a flat bottom: the corner particles only, and the floor);
/// then columns of touching particles up both sides to `wall_height`.
ContainerLayout build_container(const ContainerSpec& c, Rng& rng);

} // namespace gs::engine
