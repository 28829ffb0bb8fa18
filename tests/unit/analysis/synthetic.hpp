// Synthetic averaged fields for the analysis tests: a bed of uniform area fraction up to a known
// surface, with the displacement field of an analytic stream function (u_x = d psi/dy, u_y =
// -d psi/dx, mirror-antisymmetric psi so the right half is the mirror image of the left), the
// mass flux j = rho u, and optional Gaussian noise of known standard error. The roll patterns of
// docs/model.md §5.2 as stream functions of a 100 x 100 box with the surface at y = 60.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>

#include "analysis/fields/field.hpp"
#include "engine/core/rng.hpp"

namespace gs::analysis::test {

using StreamFn = std::function<double(double x, double y)>;

struct SynthSpec {
    double width = 100, height = 100, cell = 2;
    double h = 60;          // surface
    double phi = 0.6;       // area fraction of the bed
    double rho = 1.2;       // mass per area of the bed, g/cm^2 (j = rho u)
    double noise = 0;       // standard error of u per cell (0: exact field, se = 0)
    std::uint64_t seed = 1; // noise seed
};

inline double gauss(engine::Rng& r) {
    const double u1 = 1.0 - r.uniform(), u2 = r.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

inline Field synth_field(const SynthSpec& s, const StreamFn& psi) {
    Grid g;
    g.nx = static_cast<int>(std::lround(s.width / s.cell));
    g.ny = static_cast<int>(std::lround(s.height / s.cell));
    g.cell = s.cell;
    Field f;
    f.allocate(g);
    engine::Rng rng(s.seed);
    const double d = 1e-4;
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix) {
            const std::size_t c = g.at(ix, iy);
            const double x = g.x(ix), y = g.y(iy);
            const bool bed = y < s.h;
            f.phi[c] = bed ? s.phi : 0.0;
            if (!bed) {
                f.jx[c] = f.jy[c] = f.jx_se[c] = 0.0;
                continue;
            }
            double ux = (psi(x, y + d) - psi(x, y - d)) / (2 * d);
            double uy = -(psi(x + d, y) - psi(x - d, y)) / (2 * d);
            if (s.noise > 0) {
                ux += s.noise * gauss(rng);
                uy += s.noise * gauss(rng);
            }
            f.ux[c] = ux;
            f.uy[c] = uy;
            f.ux_se[c] = f.uy_se[c] = s.noise;
            f.samples[c] = 100;
            f.blocks[c] = 10;
            f.jx[c] = s.rho * ux;
            f.jy[c] = s.rho * uy;
            f.jx_se[c] = s.rho * s.noise;
        }
    return f;
}

// Roll patterns (counter-clockwise positive; sin(2 pi x / W) is > 0 on the left half).
constexpr double kW = 100, kH = 60, kYm = 36;

inline double sx(double x) {
    return std::sin(2.0 * std::numbers::pi * x / kW);
}

/// Lower layer (0 < y < kYm), counter-clockwise on the left for a > 0.
inline double lower_roll(double x, double y, double a) {
    return y < kYm ? a * sx(x) * std::sin(std::numbers::pi * y / kYm) : 0.0;
}

/// Upper layer (kYm < y < kH), clockwise on the left for a > 0 (amplitude matched so that u_x is
/// continuous at kYm when a equals the lower amplitude times (kH - kYm) / kYm).
inline double upper_roll(double x, double y, double a) {
    return y > kYm && y < kH ? -a * sx(x) * std::sin(std::numbers::pi * (y - kYm) / (kH - kYm))
                             : 0.0;
}

/// Regime I: one bulk roll per half, counter-clockwise on the left (down along the wall).
inline double bulk_only(double x, double y) {
    return y < kH ? 20.0 * sx(x) * std::sin(std::numbers::pi * y / kH) : 0.0;
}

/// Regime II: a counter-clockwise bulk roll under a clockwise surface roll.
inline double stacked(double x, double y) {
    return lower_roll(x, y, 20.0) + upper_roll(x, y, 20.0 * (kH - kYm) / kYm);
}

/// Regime III: one clockwise roll filling the bed.
inline double surface_full(double x, double y) {
    return y < kH ? -20.0 * sx(x) * std::sin(std::numbers::pi * y / kH) : 0.0;
}

/// Regime III with a resting bulk: a clockwise roll in the upper layer only.
inline double surface_layer(double x, double y) {
    return upper_roll(x, y, 13.0);
}

} // namespace gs::analysis::test
