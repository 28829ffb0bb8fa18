// Surface location from the area fraction (see surface.hpp).
#include "analysis/fields/surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> surface_heights(const Field& f, const SurfaceSpec& spec) {
    const Grid& g = f.grid;
    std::vector<double> h(static_cast<std::size_t>(g.nx), nan);
    for (int ix = 0; ix < g.nx; ++ix) {
        std::vector<double> phi(static_cast<std::size_t>(g.ny));
        for (int iy = 0; iy < g.ny; ++iy) {
            const double v = f.phi[g.at(ix, iy)];
            phi[static_cast<std::size_t>(iy)] = std::isfinite(v) ? v : 0.0;
        }
        double bulk = 0;
        for (int iy = 0; iy < g.ny; ++iy) {
            if (g.y(iy) <= spec.bottom) continue;
            const int a = std::max(0, iy - 1), b = std::min(g.ny - 1, iy + 1);
            double s = 0;
            for (int k = a; k <= b; ++k)
                s += phi[static_cast<std::size_t>(k)];
            bulk = std::max(bulk, s / (b - a + 1));
        }
        if (!(bulk > 0)) continue;
        const double t = spec.fraction * bulk;
        for (int iy = g.ny - 1; iy >= 0; --iy) {
            const double p = phi[static_cast<std::size_t>(iy)];
            if (p <= t) continue;
            if (iy == g.ny - 1) {
                h[static_cast<std::size_t>(ix)] = g.height();
            } else {
                const double q = phi[static_cast<std::size_t>(iy + 1)];
                h[static_cast<std::size_t>(ix)] = g.y(iy) + (p - t) / (p - q) * g.cell;
            }
            break;
        }
    }
    return h;
}

double median_surface(const std::vector<double>& h) {
    std::vector<double> v;
    for (double x : h)
        if (std::isfinite(x)) v.push_back(x);
    if (v.empty()) return nan;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double column_surface(const Grid& g, const std::vector<double>& h, double x, double width) {
    double s = 0, w = 0;
    for (const auto& [ix, a] : column_weights(g, x, width)) {
        const double v = h[static_cast<std::size_t>(ix)];
        if (!std::isfinite(v)) continue;
        s += a * v;
        w += a;
    }
    return w > 0 ? s / w : nan;
}

} // namespace gs::analysis
