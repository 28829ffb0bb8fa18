// Gear predictor-corrector with 6 values for second-order equations (docs/model.md §4.1, [AT]),
// applied to x, y and, when the law needs rotation, the spin angle phi. State: scaled
// derivatives r_k = dt^k/k! d^k q/dt^k, k = 1..5 (r_0 is the particle column itself). Forces
// are evaluated at the predicted positions and velocities v = r_1/dt.
#pragma once

#include <array>
#include <vector>

#include "engine/core/simd.hpp"
#include "engine/state/system.hpp"

namespace gs::engine {

class Gear6 {
  public:
    static constexpr const char* name = "gear6";
    /// Corrector coefficients for q = 6 ([AT] table); c_0 = 3/20 rather than 3/16 because the
    /// forces depend on velocity (Gear's recommendation, §4.1).
    static constexpr std::array<double, 6> c = {3.0 / 20.0,  251.0 / 360.0, 1.0,
                                                11.0 / 18.0, 1.0 / 6.0,     1.0 / 60.0};

    /// Start-up: r_1 = dt v, r_2 = dt^2 a/2 from one force call, r_3..r_5 = 0 (§4.1).
    template <bool Rot, class Forces>
    void init(System& s, Forces&& forces) {
        const auto ng = static_cast<std::size_t>(s.p.ng);
        for (auto& d : {&dx_, &dy_, &dp_})
            for (auto& col : *d)
                col.assign(d == &dp_ && !Rot ? 0 : ng, 0.0);
        const double t = s.time();
        s.place_walls(t);
        forces(t);
        const double dt = s.dt, h2 = 0.5 * dt * dt;
        const Particles& p = s.p;
        for (std::size_t i = 0; i < ng; ++i) {
            dx_[0][i] = dt * p.vx[i];
            dy_[0][i] = dt * p.vy[i];
            dx_[1][i] = h2 * p.fx[i] * p.inv_mass[i];
            dy_[1][i] = h2 * (p.fy[i] * p.inv_mass[i] - s.gravity);
            if constexpr (Rot) {
                dp_[0][i] = dt * p.omega[i];
                dp_[1][i] = h2 * p.tau[i] * p.inv_inertia[i];
            }
        }
    }

    /// One predict -> forces -> correct step.
    template <bool Rot, class Forces>
    void step(System& s, Forces&& forces) {
        run<Rot>(s, forces, 1, [] { return true; });
    }

    /// Run up to n steps; after_step() is called after each force evaluation and returns false
    /// to stop. Each step's corrector is fused with the next step's predictor into one pass over
    /// the columns (the same operations in the same order as step(), so bit-identical results);
    /// the last step ends with a plain corrector, so the state between calls is corrected.
    template <bool Rot, class Forces, class AfterStep>
    long run(System& s, Forces&& forces, long n, AfterStep&& after_step) {
        if (n <= 0) return 0;
        Particles& p = s.p;
        const Index ng = p.ng;
        const double dt = s.dt, inv_dt = 1.0 / dt, h2 = 0.5 * dt * dt;
        // The y passes of the predictor also run the neighbour list's rebuild test on the
        // predicted positions (x is predicted first), at the time of the coming force call.
        auto move_check = [&] {
            return s.nl.move_check(s.drive.x(s.t_offset + static_cast<double>(s.step + 1) * dt));
        };
        NeighborList::MoveCheck mc = move_check();
        predict<false>(ng, p.x.data(), p.vx.data(), dx_, inv_dt, nullptr, mc);
        if (mc.valid)
            s.nl.report_moved(
                predict<true>(ng, p.y.data(), p.vy.data(), dy_, inv_dt, p.x.data(), mc));
        else
            predict<false>(ng, p.y.data(), p.vy.data(), dy_, inv_dt, nullptr, mc);
        if constexpr (Rot)
            predict<false>(ng, p.phi.data(), p.omega.data(), dp_, inv_dt, nullptr, mc);
        for (long k = 0;; ++k) {
            ++s.step;
            const double t = s.time();
            s.place_walls(t);
            forces(t);
            const bool go_on = after_step() && k + 1 < n;
            if (!go_on) {
                correct(ng, p.x.data(), p.vx.data(), dx_, inv_dt, h2, p.fx.data(),
                        p.inv_mass.data(), 0.0);
                correct(ng, p.y.data(), p.vy.data(), dy_, inv_dt, h2, p.fy.data(),
                        p.inv_mass.data(), s.gravity);
                if constexpr (Rot)
                    correct(ng, p.phi.data(), p.omega.data(), dp_, inv_dt, h2, p.tau.data(),
                            p.inv_inertia.data(), 0.0);
                return k + 1;
            }
            mc = move_check();
            correct_predict<false>(ng, p.x.data(), p.vx.data(), dx_, inv_dt, h2, p.fx.data(),
                                   p.inv_mass.data(), 0.0, nullptr, mc);
            if (mc.valid)
                s.nl.report_moved(correct_predict<true>(ng, p.y.data(), p.vy.data(), dy_, inv_dt,
                                                        h2, p.fy.data(), p.inv_mass.data(),
                                                        s.gravity, p.x.data(), mc));
            else
                correct_predict<false>(ng, p.y.data(), p.vy.data(), dy_, inv_dt, h2, p.fy.data(),
                                       p.inv_mass.data(), s.gravity, nullptr, mc);
            if constexpr (Rot)
                correct_predict<false>(ng, p.phi.data(), p.omega.data(), dp_, inv_dt, h2,
                                       p.tau.data(), p.inv_inertia.data(), 0.0, nullptr, mc);
        }
    }

    /// Bytes held by the derivative columns.
    std::size_t bytes() const {
        std::size_t b = 0;
        for (const Cols* d : {&dx_, &dy_, &dp_})
            for (const auto& col : *d)
                b += capacity_bytes(col);
        return b;
    }

    /// Overwrite the scaled derivative r_k (k = 2..5) of coordinate q (0 = x, 1 = y, 2 = phi)
    /// of grain i after init(): an exact start on a known smooth trajectory (tests of the
    /// scheme's order).
    void set_scaled(int q, int k, Index i, double value) {
        Cols& d = q == 0 ? dx_ : q == 1 ? dy_ : dp_;
        d[static_cast<std::size_t>(k - 1)][static_cast<std::size_t>(i)] = value;
    }

    /// Checkpoint (engine/io/checkpoint.hpp): the derivative columns r_1 .. r_5 of x, y, phi.
    template <class A>
    void checkpoint_state(A& a) {
        static constexpr const char* names[3][5] = {
            {"gear6.x1", "gear6.x2", "gear6.x3", "gear6.x4", "gear6.x5"},
            {"gear6.y1", "gear6.y2", "gear6.y3", "gear6.y4", "gear6.y5"},
            {"gear6.p1", "gear6.p2", "gear6.p3", "gear6.p4", "gear6.p5"}};
        Cols* cols[3] = {&dx_, &dy_, &dp_};
        for (int q = 0; q < 3; ++q)
            for (int k = 0; k < 5; ++k)
                a(names[q][k], (*cols[q])[static_cast<std::size_t>(k)]);
    }

  private:
    using Cols = std::array<std::vector<double>, 5>; // r_1 .. r_5

    /// Predictor pass over one coordinate; with Check (q = y, xq = the predicted x), returns
    /// whether some grain is MoveCheck::far at its predicted position.
    template <bool Check>
    static bool predict(Index n, double* q, double* v, Cols& r, double inv_dt, const double* xq,
                        const NeighborList::MoveCheck& mc) {
        return predict_cols<Check>(n, q, v, r[0].data(), r[1].data(), r[2].data(), r[3].data(),
                                   r[4].data(), inv_dt, xq, mc.x0, mc.y0, mc.x_box, mc.lim);
    }
    // Restrict-qualified parameters (not locals), so that GCC vectorises without run-time
    // aliasing checks, also with the rebuild test.
    template <bool Check>
    GS_SIMD_CLONES static bool
    predict_cols(Index n, double* __restrict q, double* __restrict v, double* __restrict r1,
                 double* __restrict r2, double* __restrict r3, double* __restrict r4,
                 double* __restrict r5, double inv_dt, const double* __restrict xq,
                 const double* __restrict x0, const double* __restrict y0, double xb, double lim) {
        double far = 0; // count of far grains: a double sum, so that the loop vectorises
        for (Index i = 0; i < n; ++i) {
            // Pascal-triangle Taylor step in scaled variables.
            q[i] += r1[i] + r2[i] + r3[i] + r4[i] + r5[i];
            r1[i] += 2 * r2[i] + 3 * r3[i] + 4 * r4[i] + 5 * r5[i];
            r2[i] += 3 * r3[i] + 6 * r4[i] + 10 * r5[i];
            r3[i] += 4 * r4[i] + 10 * r5[i];
            r4[i] += 5 * r5[i];
            v[i] = r1[i] * inv_dt;
            if constexpr (Check)
                far += NeighborList::MoveCheck::far(xq[i], q[i], x0[i], y0[i], xb, lim) ? 1.0 : 0.0;
        }
        return far != 0;
    }

    /// Corrector pass over one coordinate.
    static void correct(Index n, double* q, double* v, Cols& r, double inv_dt, double h2,
                        const double* f, const double* inv_m, double g) {
        correct_cols(n, q, v, r[0].data(), r[1].data(), r[2].data(), r[3].data(), r[4].data(),
                     inv_dt, h2, f, inv_m, g);
    }
    GS_SIMD_CLONES static void correct_cols(Index n, double* __restrict q, double* __restrict v,
                                            double* __restrict r1, double* __restrict r2,
                                            double* __restrict r3, double* __restrict r4,
                                            double* __restrict r5, double inv_dt, double h2,
                                            const double* __restrict f,
                                            const double* __restrict inv_m, double g) {
        for (Index i = 0; i < n; ++i) {
            const double delta = h2 * (f[i] * inv_m[i] - g) - r2[i];
            q[i] += c[0] * delta;
            r1[i] += c[1] * delta;
            r2[i] += delta;
            r3[i] += c[3] * delta;
            r4[i] += c[4] * delta;
            r5[i] += c[5] * delta;
            v[i] = r1[i] * inv_dt;
        }
    }

    /// correct() of this step followed by predict() of the next, in one pass (Check: as in
    /// predict()).
    template <bool Check>
    static bool correct_predict(Index n, double* q, double* v, Cols& r, double inv_dt, double h2,
                                const double* f, const double* inv_m, double g, const double* xq,
                                const NeighborList::MoveCheck& mc) {
        return correct_predict_cols<Check>(n, q, v, r[0].data(), r[1].data(), r[2].data(),
                                           r[3].data(), r[4].data(), inv_dt, h2, f, inv_m, g, xq,
                                           mc.x0, mc.y0, mc.x_box, mc.lim);
    }
    template <bool Check>
    GS_SIMD_CLONES static bool
    correct_predict_cols(Index n, double* __restrict q, double* __restrict v, double* __restrict r1,
                         double* __restrict r2, double* __restrict r3, double* __restrict r4,
                         double* __restrict r5, double inv_dt, double h2,
                         const double* __restrict f, const double* __restrict inv_m, double g,
                         const double* __restrict xq, const double* __restrict x0,
                         const double* __restrict y0, double xb, double lim) {
        double far = 0; // count of far grains: a double sum, so that the loop vectorises
        for (Index i = 0; i < n; ++i) {
            const double delta = h2 * (f[i] * inv_m[i] - g) - r2[i];
            double a0 = q[i] + c[0] * delta, a1 = r1[i] + c[1] * delta, a2 = r2[i] + delta;
            double a3 = r3[i] + c[3] * delta, a4 = r4[i] + c[4] * delta;
            const double a5 = r5[i] + c[5] * delta;
            a0 += a1 + a2 + a3 + a4 + a5;
            a1 += 2 * a2 + 3 * a3 + 4 * a4 + 5 * a5;
            a2 += 3 * a3 + 6 * a4 + 10 * a5;
            a3 += 4 * a4 + 10 * a5;
            a4 += 5 * a5;
            q[i] = a0;
            r1[i] = a1;
            r2[i] = a2;
            r3[i] = a3;
            r4[i] = a4;
            r5[i] = a5;
            v[i] = a1 * inv_dt;
            if constexpr (Check)
                far += NeighborList::MoveCheck::far(xq[i], a0, x0[i], y0[i], xb, lim) ? 1.0 : 0.0;
        }
        return far != 0;
    }

    Cols dx_, dy_, dp_;
};

} // namespace gs::engine
