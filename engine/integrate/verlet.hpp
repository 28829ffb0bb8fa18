// Velocity Verlet (physics.md §4.2) for translation and, when the law needs it, rotation.
// Velocity-dependent forces at t+dt are evaluated with the half-step velocity v + a dt/2
// (LAMMPS/LIGGGHTS practice): one force evaluation per step, O(dt) error in the damping term.
#pragma once

#include <vector>

#include "engine/run/system.hpp"

namespace gs::engine {

class Verlet {
  public:
    static constexpr const char* name = "verlet";

    /// Start from the current positions and velocities: one force call for a(t).
    template <bool Rot, class Forces>
    void init(System& s, Forces&& forces) {
        const auto ng = static_cast<std::size_t>(s.p.ng);
        ax_.assign(ng, 0.0);
        ay_.assign(ng, 0.0);
        al_.assign(Rot ? ng : 0, 0.0);
        const double t = s.time();
        s.place_walls(t);
        forces(t);
        accelerations<Rot>(s);
    }

    template <bool Rot, class Forces>
    void step(System& s, Forces&& forces) {
        Particles& p = s.p;
        const double dt = s.dt, h = 0.5 * dt;
        const Index ng = p.ng;
        double* __restrict x = p.x.data();
        double* __restrict y = p.y.data();
        double* __restrict vx = p.vx.data();
        double* __restrict vy = p.vy.data();
        const double* __restrict ax = ax_.data();
        const double* __restrict ay = ay_.data();
        for (Index i = 0; i < ng; ++i) {
            vx[i] += h * ax[i]; // v(t + dt/2)
            vy[i] += h * ay[i];
            x[i] += dt * vx[i]; // = x + v dt + a dt^2/2
            y[i] += dt * vy[i];
        }
        if constexpr (Rot) {
            double* __restrict om = p.omega.data();
            double* __restrict ph = p.phi.data();
            const double* __restrict al = al_.data();
            for (Index i = 0; i < ng; ++i) {
                om[i] += h * al[i];
                ph[i] += dt * om[i];
            }
        }
        ++s.step;
        const double t = s.time();
        // Forces at t + dt with the velocity estimate v(t + dt/2) + a(t) dt/2.
        for (Index i = 0; i < ng; ++i) {
            vx[i] += h * ax[i];
            vy[i] += h * ay[i];
        }
        if constexpr (Rot) {
            double* __restrict om = p.omega.data();
            const double* __restrict al = al_.data();
            for (Index i = 0; i < ng; ++i)
                om[i] += h * al[i];
        }
        s.place_walls(t);
        forces(t);
        // Undo the estimate and complete v(t + dt) = v(t + dt/2) + a(t + dt) dt/2.
        double* __restrict axw = ax_.data();
        double* __restrict ayw = ay_.data();
        const double* __restrict fx = p.fx.data();
        const double* __restrict fy = p.fy.data();
        const double* __restrict im = p.inv_mass.data();
        const double g = s.gravity;
        for (Index i = 0; i < ng; ++i) {
            const double nax = fx[i] * im[i], nay = fy[i] * im[i] - g;
            vx[i] += h * (nax - axw[i]);
            vy[i] += h * (nay - ayw[i]);
            axw[i] = nax;
            ayw[i] = nay;
        }
        if constexpr (Rot) {
            double* __restrict om = p.omega.data();
            double* __restrict al = al_.data();
            const double* __restrict tq = p.tau.data();
            const double* __restrict ii = p.inv_inertia.data();
            for (Index i = 0; i < ng; ++i) {
                const double nal = tq[i] * ii[i];
                om[i] += h * (nal - al[i]);
                al[i] = nal;
            }
        }
    }

    /// Run up to n steps; after_step() is called after each step and returns false to stop.
    template <bool Rot, class Forces, class AfterStep>
    long run(System& s, Forces&& forces, long n, AfterStep&& after_step) {
        for (long k = 0; k < n; ++k) {
            step<Rot>(s, forces);
            if (!after_step()) return k + 1;
        }
        return n;
    }

  private:
    template <bool Rot>
    void accelerations(System& s) {
        const Particles& p = s.p;
        for (Index i = 0; i < p.ng; ++i) {
            const auto u = static_cast<std::size_t>(i);
            ax_[u] = p.fx[u] * p.inv_mass[u];
            ay_[u] = p.fy[u] * p.inv_mass[u] - s.gravity;
            if constexpr (Rot) al_[u] = p.tau[u] * p.inv_inertia[u];
        }
    }

    std::vector<double> ax_, ay_, al_;
};

} // namespace gs::engine
