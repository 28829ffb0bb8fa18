// Velocity Verlet (docs/model.md §4.2) for translation and, when the law needs it, rotation.
// Velocity-dependent forces at t+dt are evaluated with the half-step velocity v + a dt/2
// (LAMMPS/LIGGGHTS practice): one force evaluation per step, O(dt) error in the damping term.
#pragma once

#include <vector>

#include "engine/core/simd.hpp"
#include "engine/state/system.hpp"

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
        ++s.step;
        const double t = s.time();
        // One pass: v(t + dt/2) = v + a dt/2, x(t + dt) = x + v(t + dt/2) dt, then the velocity
        // estimate v(t + dt/2) + a(t) dt/2 at which the forces at t + dt are evaluated; and the
        // neighbour list's rebuild test on the new positions.
        const NeighborList::MoveCheck mc = s.nl.move_check(s.drive.x(t));
        const bool far =
            mc.valid ? kick_drift<Rot, true>(p, mc, dt, h) : kick_drift<Rot, false>(p, mc, dt, h);
        if (mc.valid) s.nl.report_moved(far);
        s.place_walls(t);
        forces(t);
        // Undo the estimate and complete v(t + dt) = v(t + dt/2) + a(t + dt) dt/2.
        complete(ng, p.vx.data(), p.vy.data(), ax_.data(), ay_.data(), p.fx.data(), p.fy.data(),
                 p.inv_mass.data(), s.gravity, h);
        if constexpr (Rot)
            complete_spin(ng, p.omega.data(), al_.data(), p.tau.data(), p.inv_inertia.data(), h);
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

    /// Bytes held by the acceleration columns.
    std::size_t bytes() const { return capacity_bytes(ax_, ay_, al_); }

    /// Checkpoint (engine/io/checkpoint.hpp): the accelerations of the last force evaluation.
    template <class A>
    void checkpoint_state(A& a) {
        a("verlet.ax", ax_);
        a("verlet.ay", ay_);
        a("verlet.al", al_);
    }

  private:
    /// The kick-drift-estimate pass; with Check, returns whether some grain moved far enough
    /// for a list rebuild (MoveCheck::far).
    template <bool Rot, bool Check>
    bool kick_drift(Particles& p, const NeighborList::MoveCheck& mc, double dt, double h) {
        const bool far =
            translate<Check>(p.ng, p.x.data(), p.y.data(), p.vx.data(), p.vy.data(), ax_.data(),
                             ay_.data(), mc.x0, mc.y0, mc.x_box, mc.lim, dt, h);
        if constexpr (Rot) rotate(p.ng, p.omega.data(), p.phi.data(), al_.data(), dt, h);
        return far;
    }

    // The passes take restrict-qualified parameters (not locals), so that GCC vectorises them.
    template <bool Check>
    GS_SIMD_CLONES static bool translate(Index ng, double* __restrict x, double* __restrict y,
                                         double* __restrict vx, double* __restrict vy,
                                         const double* __restrict ax, const double* __restrict ay,
                                         const double* __restrict x0, const double* __restrict y0,
                                         double x_box, double lim, double dt, double h) {
        double far = 0; // count of far grains: a double sum, so that the loop vectorises
        for (Index i = 0; i < ng; ++i) {
            const double hx = vx[i] + h * ax[i], hy = vy[i] + h * ay[i]; // v(t + dt/2)
            x[i] += dt * hx;                                             // = x + v dt + a dt^2/2
            y[i] += dt * hy;
            vx[i] = hx + h * ax[i];
            vy[i] = hy + h * ay[i];
            if constexpr (Check)
                far +=
                    NeighborList::MoveCheck::far(x[i], y[i], x0[i], y0[i], x_box, lim) ? 1.0 : 0.0;
        }
        return far != 0;
    }

    GS_SIMD_CLONES static void rotate(Index ng, double* __restrict om, double* __restrict ph,
                                      const double* __restrict al, double dt, double h) {
        for (Index i = 0; i < ng; ++i) {
            const double hw = om[i] + h * al[i];
            ph[i] += dt * hw;
            om[i] = hw + h * al[i];
        }
    }

    GS_SIMD_CLONES static void complete(Index ng, double* __restrict vx, double* __restrict vy,
                                        double* __restrict ax, double* __restrict ay,
                                        const double* __restrict fx, const double* __restrict fy,
                                        const double* __restrict im, double g, double h) {
        for (Index i = 0; i < ng; ++i) {
            const double nax = fx[i] * im[i], nay = fy[i] * im[i] - g;
            vx[i] += h * (nax - ax[i]);
            vy[i] += h * (nay - ay[i]);
            ax[i] = nax;
            ay[i] = nay;
        }
    }

    GS_SIMD_CLONES static void complete_spin(Index ng, double* __restrict om, double* __restrict al,
                                             const double* __restrict tq,
                                             const double* __restrict ii, double h) {
        for (Index i = 0; i < ng; ++i) {
            const double nal = tq[i] * ii[i];
            om[i] += h * (nal - al[i]);
            al[i] = nal;
        }
    }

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
