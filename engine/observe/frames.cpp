// Particle frames (see frames.hpp).
#include "engine/observe/frames.hpp"

namespace gs::engine {

void Frames::add(const System& s) {
    const Particles& p = s.p;
    const double xb = s.drive.x(s.time());
    for (Index i = 0; i < p.ng; ++i) {
        const auto u = static_cast<std::size_t>(i);
        xy.push_back(p.x[u] - xb);
        xy.push_back(p.y[u]);
        v.push_back(p.vx[u] - s.drive.v(s.time()));
        v.push_back(p.vy[u]);
        omega.push_back(p.omega[u]);
    }
    time.push_back(s.time() - s.drive.t0);
    step.push_back(s.step);
}

} // namespace gs::engine
