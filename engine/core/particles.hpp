// Particles: structure-of-arrays store of grains [0, ng) followed by kinematic wall particles
// [ng, n). Each field is its own contiguous column so integrators stream whole columns and the
// force kernel loads only what the contact law uses (docs/model.md §1.2, §1.5).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gs::engine {

/// Bytes held by vectors (their capacity), for memory accounting.
template <class... V>
std::size_t capacity_bytes(const V&... v) {
    return ((v.capacity() * sizeof(typename V::value_type)) + ... + 0);
}

using Real = double;
using Index = std::int32_t;

/// Column store. Wall particles carry prescribed motion (positions and velocities set by the
/// drive, never integrated) and do not rotate; their inverse mass and inertia are zero.
struct Particles {
    Index n = 0;  // total (grains + wall particles)
    Index ng = 0; // grains: indices [0, ng)

    std::vector<Real> x, y;        // cm, lab frame
    std::vector<Real> vx, vy;      // cm/s
    std::vector<Real> omega, phi;  // rad/s, rad (counter-clockwise positive)
    std::vector<Real> fx, fy, tau; // dyn, dyn cm (accumulated by the force kernel)
    std::vector<Real> radius;      // cm
    std::vector<Real> mass;        // g (nominal mass, also for wall particles)
    std::vector<Real> inv_mass;    // 1/g (0 for wall particles)
    std::vector<Real> inv_inertia; // 1/(g cm^2) (0 for wall particles)
    std::vector<Real> wall_x0;     // container-frame x of wall particle k at index ng + k
    std::vector<std::int32_t> id;  // stable identity of each slot (grains are re-sorted by cell)

    void resize(Index total, Index grains) {
        n = total;
        ng = grains;
        for (auto* c : {&x, &y, &vx, &vy, &omega, &phi, &fx, &fy, &tau, &radius, &mass, &inv_mass,
                        &inv_inertia})
            c->assign(static_cast<std::size_t>(n), 0.0);
        wall_x0.assign(static_cast<std::size_t>(n - ng), 0.0);
        id.resize(static_cast<std::size_t>(n));
        for (Index i = 0; i < n; ++i)
            id[static_cast<std::size_t>(i)] = i;
    }
    Index walls() const { return n - ng; }
    std::size_t bytes() const {
        return capacity_bytes(x, y, vx, vy, omega, phi, fx, fy, tau, radius, mass, inv_mass,
                              inv_inertia, wall_x0, id);
    }
};

} // namespace gs::engine
