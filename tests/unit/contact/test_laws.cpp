// Contact-law parts (engine/contact/parts/) against hand values, the registry's law choice and
// names (registry.hpp), and the force kernel (engine/run/forces.hpp) on hand-made two-body systems:
// Newton's third law, normal and tangential components, the torque convention of docs/model.md
// §1.4, gear rolling and co-rotation, wall particles, the flat walls, and the ledger rates.
#include "engine/contact/law.hpp"

#include "engine/contact/registry.hpp"
#include "engine/run/forces.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

using namespace gs::engine;
using namespace gs::engine::contact;

namespace {

// The laws of the registry under test-local names.
template <class D, class C, class T, class R = NoRolling>
using Law5 = ContactLaw<Hertz, D, C, T, R>;
using HW = TangentialChoice<HaffWerner>;
using HWPaper = TangentialChoice<HaffWerner, PaperTorques>;
using CS = TangentialChoice<CundallStrack>;
using NoTan = TangentialChoice<NoTangential>;
using ViscoHW = Law5<Viscoelastic, ClampZero, HW>;
using ViscoHWNoClamp = Law5<Viscoelastic, NoClamp, HW>;
using Visco = Law5<Viscoelastic, ClampZero, NoTan>;
using ViscoNoClamp = Law5<Viscoelastic, NoClamp, NoTan>;
using ElasticHW = Law5<NoDamping, ClampZero, HW>;
using Elastic = Law5<NoDamping, ClampZero, NoTan>;
using ViscoCS = Law5<Viscoelastic, ClampZero, CS>;
using ViscoCSNoClamp = Law5<Viscoelastic, NoClamp, CS>;
using ElasticCS = Law5<NoDamping, ClampZero, CS>;
using ViscoHWPaper = Law5<Viscoelastic, ClampZero, HWPaper>;
using ViscoHWPaperNoClamp = Law5<Viscoelastic, NoClamp, HWPaper>;
using ElasticHWPaper = Law5<NoDamping, ClampZero, HWPaper>;

constexpr double eps = 0x1p-52; // double machine epsilon
constexpr double y_eff = 1e8;   // Y/(1-nu^2), dyn/cm^2 [P]
constexpr double k_hertz = 2.0 / 3.0 * y_eff;
constexpr double gamma_n = 1e3; // g/(cm s)
constexpr double gamma_s = 1e3; // 1/s
constexpr double mu = 0.5;

// Kernel values vs hand values built from the same stored positions: the overlap
// xi = R_i + R_j - d is computed from d (error ~ 1 ulp of d ~ 2e-16 d), which the cancellation
// amplifies by d / xi <~ 40 here, and F ~ xi^{3/2} by another 1.5: relative errors <~ 1e-14.
// 1e-12 keeps a factor ~100 margin and is still far below any modelling difference.
constexpr double kernel_tol = 1e-12;

bool close(double a, double b, double rel, double scale) {
    return std::abs(a - b) <= rel * scale;
}

double sphere_mass(double r) {
    return 2.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

CoeffRecipe recipe(bool wall_meff_grain = false) {
    CoeffRecipe r;
    r.k = k_hertz;
    r.gamma_n = gamma_n;
    r.gamma_s = gamma_s;
    r.wall_meff_grain = wall_meff_grain;
    r.overlap_fraction = 0.9;
    return r;
}

void set_grain(Particles& p, Index k, double r) {
    const auto u = static_cast<std::size_t>(k);
    p.radius[u] = r;
    p.mass[u] = sphere_mass(r);
    p.inv_mass[u] = 1.0 / p.mass[u];
    p.inv_inertia[u] = 1.0 / (0.4 * p.mass[u] * r * r);
}

void set_wall(Particles& p, Index k, double r) {
    const auto u = static_cast<std::size_t>(k);
    p.radius[u] = r;
    p.mass[u] = sphere_mass(r); // nominal (for m_eff), inverse mass and inertia stay 0
}

// Particle 1 at (10, 10), particle 0 at distance R_0 + R_1 - xi0 in direction theta; particle 1
// is a wall particle when `wall`. Lists built on a grid covering both.
System two_body(double r0, double r1, double theta, double xi0, bool wall = false,
                bool wall_meff_grain = false, FlatWalls flat = {}) {
    System s;
    s.p.resize(2, wall ? 1 : 2);
    set_grain(s.p, 0, r0);
    if (wall)
        set_wall(s.p, 1, r1);
    else
        set_grain(s.p, 1, r1);
    const double d = r0 + r1 - xi0;
    s.p.x[1] = 10.0;
    s.p.y[1] = 10.0;
    s.p.x[0] = 10.0 + d * std::cos(theta);
    s.p.y[0] = 10.0 + d * std::sin(theta);
    s.recipe = recipe(wall_meff_grain);
    s.mu = mu;
    s.nl.setup({0.0, 40.0, 0.0, 40.0, 2.0 * 1.4 + 0.5}, 0.5, *s.recipe, flat);
    s.nl.build(s.p, 0.0);
    return s;
}

// Contact quantities from docs/model.md §1.3-1.4 written out directly (pow, hypot, min).
struct Hand {
    double nx, ny, tx, ty; // n from 1 to 0, t = z x n
    double xi, xi_dot, g_t;
    double f_el, f_n, f_t_mag, f_t; // f_t: signed force on 0 along t
};

Hand hand(const Particles& p, double mu_, bool damping, bool clamp, bool friction,
          bool meff_grain = false) {
    Hand h{};
    const double dx = p.x[0] - p.x[1], dy = p.y[0] - p.y[1];
    const double d = std::hypot(dx, dy);
    h.nx = dx / d;
    h.ny = dy / d;
    h.tx = -h.ny;
    h.ty = h.nx;
    const double r0 = p.radius[0], r1 = p.radius[1];
    h.xi = r0 + r1 - d;
    const double dvx = p.vx[0] - p.vx[1], dvy = p.vy[0] - p.vy[1];
    h.xi_dot = -(dvx * h.nx + dvy * h.ny);
    const bool wall = p.ng == 1;
    const double spin1 = wall ? 0.0 : p.omega[1] * r1; // wall particles do not rotate
    h.g_t = dvx * h.tx + dvy * h.ty - (p.omega[0] * r0 + spin1);
    const double reff = r0 * r1 / (r0 + r1);
    const double m0 = p.mass[0], m1 = p.mass[1];
    const double meff = meff_grain ? m0 : m0 * m1 / (m0 + m1);
    h.f_el = std::sqrt(reff) * k_hertz * std::pow(h.xi, 1.5);
    h.f_n = h.f_el + (damping ? std::sqrt(reff) * gamma_n * std::sqrt(h.xi) * h.xi_dot : 0.0);
    if (clamp) h.f_n = std::max(h.f_n, 0.0);
    h.f_t_mag = friction && h.f_n > 0 ? std::min(gamma_s * meff * std::abs(h.g_t), mu_ * h.f_n) : 0;
    h.f_t = h.g_t > 0 ? -h.f_t_mag : (h.g_t < 0 ? h.f_t_mag : 0.0);
    return h;
}

template <class Law>
constexpr bool clamps() {
    return std::is_same_v<typename Law::clamp, ClampZero>;
}

template <class Law>
Hand hand_for(const System& s, bool meff_grain = false) {
    return hand(s.p, s.mu, Law::damping::enabled, clamps<Law>(), Law::tangential::enabled,
                meff_grain);
}

double sign(double v) {
    return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
}

} // namespace

TEST_CASE("contact: Hertz force is k sqrt(R_eff) xi^{3/2}", "[contact][laws]") {
    // xi sqrt(xi) k: three roundings; pow: < 1 ulp. Relative difference < 2.5 eps < 1e-15.
    const double k_r = k_hertz * std::sqrt(0.5);
    for (const double xi : {1e-6, 1e-3, 0.05, 0.138, 0.3}) {
        const double f = Hertz::force(k_r, xi, std::sqrt(xi));
        CHECK(close(f, k_r * std::pow(xi, 1.5), 1e-15, f));
    }
    // Hand value: xi = 0.04 -> xi^{3/2} = 0.008 (exact decimal), F = 0.008 k_r.
    CHECK(close(Hertz::force(k_r, 0.04, 0.2), 0.008 * k_r, 1e-15, 0.008 * k_r));
}

TEST_CASE("contact: Hertz energy is the integral of the force", "[contact][laws]") {
    // E(xi) = int_0^xi F(s) ds; with s = u^2, ds = 2u du the integrand 2u F(u^2) = 2 k_r u^4 is
    // smooth, and Simpson's rule with N intervals has the exact error (b - a) h^4 f''''/180 =
    // U (U/N)^4 48 k_r / 180, i.e. a relative error (2/3)/N^4 = 6.7e-13 for N = 1000, plus
    // summation roundoff <= N eps ~ 2e-13. Tolerance 2e-12.
    const double k_r = k_hertz * std::sqrt(0.4);
    for (const double xi : {1e-4, 0.02, 0.138, 0.25}) {
        const int n = 1000;
        const double U = std::sqrt(xi), h = U / n;
        auto f = [&](double u) {
            const double s = u * u;
            return 2.0 * u * Hertz::force(k_r, s, std::sqrt(s));
        };
        double sum = f(0.0) + f(U);
        for (int m = 1; m < n; ++m)
            sum += (m % 2 ? 4.0 : 2.0) * f(m * h);
        const double integral = sum * h / 3.0;
        const double e = Hertz::energy(k_r, xi, std::sqrt(xi));
        INFO("xi " << xi);
        CHECK(close(e, integral, 2e-12, integral));
        CHECK(close(e, 0.4 * k_r * std::pow(xi, 2.5), 2e-15, e)); // <= 7 roundings + pow
    }
}

TEST_CASE("contact: damping parts and clamp policies", "[contact][laws]") {
    const double g_r = gamma_n * std::sqrt(0.5);
    // gamma_n sqrt(R_eff) sqrt(xi) xi_dot with xi = 0.01: sqrt(xi) = 0.1 exactly in decimal.
    // Three roundings plus the representation error of 0.1 (5.6e-17 relative): < 4 eps.
    CHECK(close(Viscoelastic::force(g_r, 0.1, 50.0), 5.0 * g_r, 4 * eps, 5.0 * g_r));
    CHECK(Viscoelastic::force(g_r, 0.1, -50.0) == -Viscoelastic::force(g_r, 0.1, 50.0));
    CHECK(Viscoelastic::enabled);
    CHECK_FALSE(NoDamping::enabled);
    CHECK(NoDamping::force(g_r, 0.1, 50.0) == 0.0);

    CHECK(ClampZero::apply(-3.5) == 0.0);
    CHECK(ClampZero::apply(0.0) == 0.0);
    CHECK(ClampZero::apply(2.25) == 2.25);
    CHECK(NoClamp::apply(-3.5) == -3.5);
    CHECK(NoClamp::apply(2.25) == 2.25);

    // The composed normal force: elastic + damping, then the clamp.
    const PairCoeffs c{k_hertz * std::sqrt(0.5), g_r, 1.0, 1.0};
    const double xi = 0.04, sxi = 0.2;
    const double fel = Hertz::force(c.k_r, xi, sxi);
    const double v_attr = -2.0 * fel / (g_r * sxi); // damping = -2 F_el: net -F_el
    const double fd = Viscoelastic::force(g_r, sxi, 10.0);
    CHECK(close(Visco::normal_force(c, xi, sxi, 10.0), fel + fd, 4 * eps, fel + fd));
    CHECK(Visco::normal_force(c, xi, sxi, v_attr) == 0.0);
    // -F_el as the difference of F_el and ~2 F_el, each with a few roundings: ~5 eps of F_el.
    CHECK(close(ViscoNoClamp::normal_force(c, xi, sxi, v_attr), -fel, 16 * eps, fel));
    CHECK(Elastic::normal_force(c, xi, sxi, v_attr) == fel); // no damping: xi_dot unused
}

TEST_CASE("contact: HaffWerner viscous branch, Coulomb cap, sign and F_N <= 0", "[contact][laws]") {
    const double gs_m = 2000.0; // gamma_s m_eff, g/s
    const double fn = 1.0e4;    // dyn: cap mu F_N = 5000 dyn
    // Viscous below the cap: -gamma_s m_eff g_t (exact products of small integers).
    CHECK(HaffWerner::force(gs_m, mu, fn, 1.5) == -3000.0);
    CHECK(HaffWerner::force(gs_m, mu, fn, -1.5) == 3000.0);
    // Capped: -sign(g_t) mu F_N.
    CHECK(HaffWerner::force(gs_m, mu, fn, 4.0) == -5000.0);
    CHECK(HaffWerner::force(gs_m, mu, fn, -400.0) == 5000.0);
    CHECK(HaffWerner::force(gs_m, mu, fn, 2.5) == -5000.0); // exactly at the cap
    CHECK(HaffWerner::force(gs_m, mu, fn, 0.0) == 0.0);
    // No normal load, or an attractive one (NoClamp): no friction.
    CHECK(HaffWerner::force(gs_m, mu, 0.0, 3.0) == 0.0);
    CHECK(HaffWerner::force(gs_m, mu, -50.0, 3.0) == 0.0);
    CHECK(HaffWerner::force(gs_m, mu, -50.0, -3.0) == 0.0);

    NoTangential::State empty;
    CHECK(NoTangential::force(gs_m, mu, fn, 3.0, 0.01, 1e-5, empty, {}) == 0.0);
    HaffWerner::State none;
    // xi, h and State unused
    CHECK(HaffWerner::force(gs_m, mu, fn, 1.5, 0.01, 1e-5, none, {}) == -3000.0);
    STATIC_REQUIRE(HaffWerner::enabled);
    STATIC_REQUIRE_FALSE(NoTangential::enabled);
    STATIC_REQUIRE(ViscoHW::needs_rotation);
    STATIC_REQUIRE(ElasticHW::needs_rotation);
    STATIC_REQUIRE_FALSE(Visco::needs_rotation);
    STATIC_REQUIRE_FALSE(Elastic::needs_rotation);
}

TEST_CASE("contact: select_law picks the instantiation for each scene combination",
          "[contact][registry]") {
    // (damping, clamp_zero, friction) -> law; without damping the clamp is irrelevant.
    CHECK(std::holds_alternative<ViscoHW>(select_law(true, true, true)));
    CHECK(std::holds_alternative<ViscoHWNoClamp>(select_law(true, false, true)));
    CHECK(std::holds_alternative<Visco>(select_law(true, true, false)));
    CHECK(std::holds_alternative<ViscoNoClamp>(select_law(true, false, false)));
    CHECK(std::holds_alternative<ElasticHW>(select_law(false, true, true)));
    CHECK(std::holds_alternative<ElasticHW>(select_law(false, false, true)));
    CHECK(std::holds_alternative<Elastic>(select_law(false, true, false)));
    CHECK(std::holds_alternative<Elastic>(select_law(false, false, false)));

    CHECK(law_name(AnyLaw{ViscoHW{}}) == "hertz+viscoelastic+clamp0+haff_werner");
    CHECK(law_name(AnyLaw{ViscoHWNoClamp{}}) == "hertz+viscoelastic+haff_werner");
    CHECK(law_name(AnyLaw{Visco{}}) == "hertz+viscoelastic+clamp0");
    CHECK(law_name(AnyLaw{ViscoNoClamp{}}) == "hertz+viscoelastic");
    CHECK(law_name(AnyLaw{ElasticHW{}}) == "hertz+haff_werner");
    CHECK(law_name(AnyLaw{Elastic{}}) == "hertz");
}

TEMPLATE_TEST_CASE("contact: kernel on two grains: Newton 3, components, torques, ledger",
                   "[contact][kernel]", ViscoHW, ViscoHWNoClamp, Visco, ViscoNoClamp, ElasticHW,
                   Elastic) {
    using Law = TestType;
    // R = 1 and 0.75, normal at 35 degrees, xi = 0.05; approaching at 20 cm/s with slip.
    System s = two_body(1.0, 0.75, 35.0 * std::numbers::pi / 180.0, 0.05);
    REQUIRE(s.nl.grain_pairs().size() == 1);
    Particles& p = s.p;
    const double n[2] = {std::cos(35.0 * std::numbers::pi / 180.0),
                         std::sin(35.0 * std::numbers::pi / 180.0)};
    const double t[2] = {-n[1], n[0]};
    p.vx[0] = -12.0 * n[0] + 3.0 * t[0];
    p.vy[0] = -12.0 * n[1] + 3.0 * t[1];
    p.vx[1] = 8.0 * n[0] - 1.0 * t[0];
    p.vy[1] = 8.0 * n[1] - 1.0 * t[1];
    p.omega[0] = 2.0;
    p.omega[1] = -1.0;
    compute_forces<Law, true>(s, 0.0);
    const Hand h = hand_for<Law>(s);
    INFO("xi " << h.xi << ", xi_dot " << h.xi_dot << ", g_t " << h.g_t);
    REQUIRE(h.f_n > 0);

    // Newton 3: the kernel writes +f on i and -f on j, so the sums cancel exactly.
    CHECK(p.fx[0] == -p.fx[1]);
    CHECK(p.fy[0] == -p.fy[1]);
    const double scale = h.f_n + h.f_t_mag;
    const double fn_got = p.fx[0] * h.nx + p.fy[0] * h.ny;
    const double ft_got = p.fx[0] * h.tx + p.fy[0] * h.ty;
    CHECK(close(fn_got, h.f_n, kernel_tol, scale));
    CHECK(close(ft_got, h.f_t, kernel_tol, scale));
    if constexpr (Law::needs_rotation) {
        // tau_i = +R_i sign(g_t) F_t, tau_j = +R_j sign(g_t) F_t (§1.4).
        REQUIRE(h.f_t_mag > 0);
        CHECK(close(p.tau[0], 1.0 * sign(h.g_t) * h.f_t_mag, kernel_tol, h.f_t_mag));
        CHECK(close(p.tau[1], 0.75 * sign(h.g_t) * h.f_t_mag, kernel_tol, h.f_t_mag));
    } else {
        CHECK(p.tau[0] == 0.0);
        CHECK(p.tau[1] == 0.0);
    }
    // Ledger rates: D_n = (F_N - F_el) xi_dot >= 0, D_t = -F_t g_t >= 0, elastic (2/5) F_el xi.
    const double dn = (h.f_n - h.f_el) * h.xi_dot;
    CHECK(s.rates.diss_normal >= 0);
    CHECK(close(s.rates.diss_normal, dn, kernel_tol, h.f_el * std::abs(h.xi_dot)));
    CHECK(s.rates.diss_tangential >= 0);
    CHECK(close(s.rates.diss_tangential, -h.f_t * h.g_t, kernel_tol,
                h.f_t_mag * std::abs(h.g_t) + 1e-300));
    CHECK(close(s.rates.elastic, 0.4 * h.f_el * h.xi, kernel_tol, h.f_el * h.xi));
    CHECK(s.rates.wall_power == 0.0);
    CHECK_FALSE(s.overlap_flag);
}

TEST_CASE("contact: kernel: gear rolling feels no friction, co-rotation the full slip",
          "[contact][kernel]") {
    const double theta = -70.0 * std::numbers::pi / 180.0;
    SECTION("gear-like rolling, omega_i R_i = -omega_j R_j, no translation") {
        for (const auto& [r1, w0, w1] : {std::tuple{1.0, 2.0, -2.0}, std::tuple{0.75, 3.0, -4.0}}) {
            System s = two_body(1.0, r1, theta, 0.05);
            s.p.omega[0] = w0;
            s.p.omega[1] = w1; // w0 * 1 + w1 * r1 == 0 exactly for these values
            compute_forces<ViscoHW, true>(s, 0.0);
            const Hand h = hand_for<ViscoHW>(s);
            REQUIRE(h.g_t == 0.0);
            CHECK(s.p.tau[0] == 0.0);
            CHECK(s.p.tau[1] == 0.0);
            CHECK(s.rates.diss_tangential == 0.0);
            // Purely normal: the tangential component is roundoff of n (~1 ulp) times F_N.
            CHECK(std::abs(s.p.fx[0] * h.tx + s.p.fy[0] * h.ty) <= 1e-14 * h.f_n);
            CHECK(close(s.p.fx[0] * h.nx + s.p.fy[0] * h.ny, h.f_n, kernel_tol, h.f_n));
        }
    }
    SECTION("co-rotating spheres: |F_t| = min(gamma_s m_eff |g_t|, mu F_N)") {
        const double r1 = 0.75;
        const double m0 = sphere_mass(1.0), m1 = sphere_mass(r1), meff = m0 * m1 / (m0 + m1);
        // omega = 10: g_t = -17.5 cm/s, viscous (4.3e4 dyn < mu F_N = 2.4e5 dyn);
        // omega = 200: g_t = -350 cm/s, capped.
        for (const double w : {10.0, 200.0}) {
            System s = two_body(1.0, r1, theta, 0.05);
            s.p.omega[0] = s.p.omega[1] = w;
            compute_forces<ViscoHW, true>(s, 0.0);
            const Hand h = hand_for<ViscoHW>(s);
            INFO("omega " << w << ", g_t " << h.g_t << ", F_N " << h.f_n);
            CHECK(close(h.g_t, -w * (1.0 + r1), 4 * eps, w));
            const double viscous = gamma_s * meff * std::abs(h.g_t), cap = mu * h.f_n;
            CHECK((w == 10.0 ? viscous < cap : viscous > cap));
            const double ft = s.p.fx[0] * h.tx + s.p.fy[0] * h.ty;
            CHECK(close(std::abs(ft), std::min(viscous, cap), kernel_tol, h.f_n));
            CHECK(ft > 0); // opposite to the slip g_t < 0
            // Both torques oppose the common spin: tau = R sign(g_t) F_t < 0.
            CHECK(close(s.p.tau[0], -1.0 * std::abs(ft), kernel_tol, h.f_n));
            CHECK(close(s.p.tau[1], -r1 * std::abs(ft), kernel_tol, h.f_n));
            // The forces reduce |g_t| (§1.4): d g_t/dt = -sign(g_t) F_t (1/m_i + 1/m_j +
            // R_i^2/I_i + R_j^2/I_j).
            const Particles& p = s.p;
            const double dgt =
                (p.fx[0] * p.inv_mass[0] - p.fx[1] * p.inv_mass[1]) * h.tx +
                (p.fy[0] * p.inv_mass[0] - p.fy[1] * p.inv_mass[1]) * h.ty -
                (p.tau[0] * p.inv_inertia[0] * 1.0 + p.tau[1] * p.inv_inertia[1] * r1);
            const double rate =
                p.inv_mass[0] + p.inv_mass[1] + 1.0 * p.inv_inertia[0] + r1 * r1 * p.inv_inertia[1];
            CHECK(dgt > 0);
            CHECK(close(dgt, std::abs(ft) * rate, kernel_tol, h.f_n * rate));
        }
    }
}

TEST_CASE("contact: kernel: attractive normal force is clamped or kept as the law says",
          "[contact][kernel]") {
    // Receding at 5000 cm/s with xi = 0.05: the dashpot term (-7.3e5 dyn) exceeds the elastic
    // term (4.9e5 dyn), so the unclamped F_N is attractive.
    auto receding = [] {
        System s = two_body(1.0, 0.75, 0.3, 0.05);
        s.p.vx[0] = 5000.0 * std::cos(0.3);
        s.p.vy[0] = 5000.0 * std::sin(0.3);
        s.p.omega[0] = 30.0; // slip, which must not produce friction without a normal load
        return s;
    };
    SECTION("ClampZero: no force; D_n = -F_el xi_dot > 0") {
        System s = receding();
        compute_forces<ViscoHW, true>(s, 0.0);
        const Hand h = hand_for<ViscoHW>(s);
        REQUIRE(h.xi_dot < 0);
        CHECK(s.p.fx[0] == 0.0);
        CHECK(s.p.fy[0] == 0.0);
        CHECK(s.p.tau[0] == 0.0);
        CHECK(close(s.rates.diss_normal, -h.f_el * h.xi_dot, kernel_tol, -h.f_el * h.xi_dot));
        CHECK(s.rates.diss_normal > 0);
        CHECK(s.rates.diss_tangential == 0.0);
    }
    SECTION("NoClamp: attraction along -n, still dissipative, no friction") {
        System s = receding();
        compute_forces<ViscoHWNoClamp, true>(s, 0.0);
        const Hand h = hand_for<ViscoHWNoClamp>(s);
        REQUIRE(h.f_n < 0);
        const double fn_got = s.p.fx[0] * h.nx + s.p.fy[0] * h.ny;
        CHECK(close(fn_got, h.f_n, kernel_tol, h.f_el));
        CHECK(std::abs(s.p.fx[0] * h.tx + s.p.fy[0] * h.ty) <= 1e-14 * h.f_el);
        CHECK(s.p.tau[0] == 0.0);
        CHECK(close(s.rates.diss_normal, (h.f_n - h.f_el) * h.xi_dot, kernel_tol,
                    h.f_el * -h.xi_dot));
        CHECK(s.rates.diss_normal > 0);
    }
}

TEST_CASE("contact: kernel: separated pairs in the list and the overlap guard",
          "[contact][kernel]") {
    System s = two_body(1.0, 0.75, 1.0, -0.3); // 0.3 apart, within the 0.5 skin
    REQUIRE(s.nl.grain_pairs().size() == 1);
    s.p.vx[0] = -100.0;
    compute_forces<ViscoHW, true>(s, 0.0);
    CHECK(s.p.fx[0] == 0.0);
    CHECK(s.p.fy[0] == 0.0);
    CHECK(s.rates.elastic == 0.0);
    CHECK_FALSE(s.overlap_flag);
    // xi = 0.7 > xi_lim = 0.9 * 0.75 = 0.675 sets the flag.
    System deep = two_body(1.0, 0.75, 1.0, 0.7);
    compute_forces<Visco, false>(deep, 0.0);
    CHECK(deep.overlap_flag);
    System shallow = two_body(1.0, 0.75, 1.0, 0.65);
    compute_forces<Visco, false>(shallow, 0.0);
    CHECK_FALSE(shallow.overlap_flag);
}

TEST_CASE("contact: kernel: grain against a wall particle", "[contact][kernel][walls]") {
    for (const bool meff_grain : {false, true}) {
        System s = two_body(0.9, 1.2, 2.0, 0.08, true, meff_grain);
        REQUIRE(s.nl.wall_pairs().size() == 1);
        REQUIRE(s.nl.grain_pairs().size() == 0);
        Particles& p = s.p;
        // Relative velocity -30 n + 20 t, spin 4: g_t = 20 - 3.6 = 16.4 cm/s, viscous branch.
        const double n[2] = {std::cos(2.0), std::sin(2.0)}, t[2] = {-n[1], n[0]};
        p.vx[1] = -150.0; // the wall moves with the box
        p.vx[0] = p.vx[1] - 30.0 * n[0] + 20.0 * t[0];
        p.vy[0] = -30.0 * n[1] + 20.0 * t[1];
        p.omega[0] = 4.0;
        p.omega[1] = 77.0; // not read: wall particles do not spin
        p.fx[1] = 111.0;   // sentinels: the kernel never writes wall particles
        p.fy[1] = 222.0;
        p.tau[1] = 333.0;
        compute_forces<ViscoHW, true>(s, 0.0);
        p.omega[1] = 0.0; // for the hand value (wall spin is zero by definition)
        const Hand h = hand_for<ViscoHW>(s, meff_grain);
        INFO("wall_meff_grain " << meff_grain << ", g_t " << h.g_t << ", F_t " << h.f_t);
        REQUIRE(h.f_n > 0);
        REQUIRE(h.f_t_mag > 0);
        REQUIRE(h.f_t_mag < mu * h.f_n); // viscous branch: m_eff matters
        const double scale = h.f_n + h.f_t_mag;
        CHECK(close(p.fx[0] * h.nx + p.fy[0] * h.ny, h.f_n, kernel_tol, scale));
        CHECK(close(p.fx[0] * h.tx + p.fy[0] * h.ty, h.f_t, kernel_tol, scale));
        CHECK(close(p.tau[0], 0.9 * sign(h.g_t) * h.f_t_mag, kernel_tol, h.f_t_mag));
        CHECK(p.fx[1] == 111.0);
        CHECK(p.fy[1] == 222.0);
        CHECK(p.tau[1] == 333.0);
        // Power fed in by the wall: force on the grain times the wall velocity.
        CHECK(close(s.rates.wall_power, p.fx[0] * p.vx[1] + p.fy[0] * p.vy[1], 4 * eps,
                    std::abs(p.fx[0] * p.vx[1])));
        CHECK(s.rates.diss_normal >= 0);
        CHECK(close(s.rates.diss_tangential, -h.f_t * h.g_t, kernel_tol,
                    h.f_t_mag * std::abs(h.g_t)));
    }
}

TEST_CASE("contact: kernel: grain against the flat walls and their end points",
          "[contact][kernel][walls]") {
    FlatWalls flat;
    flat.enabled = true;
    flat.x_left = 1.0;
    flat.x_right = 29.0;
    flat.y_start_left = 10.0;
    flat.y_start_right = 12.0;
    const double R = 0.8, xi0 = 0.04;
    // Drive phase with x_box = 2.92 cm, v_box = 172 cm/s (checks the container frame).
    const double t_probe = 0.013;

    struct Case {
        const char* name;
        double xc, y; // container frame
        double nx, ny;
        bool left;
    };
    const double a = -50.0 * std::numbers::pi / 180.0;
    const Case cases[] = {
        {"left half-line", 1.0 + R - xi0, 20.0, 1.0, 0.0, true},
        {"right half-line", 29.0 - (R - xi0), 30.0, -1.0, 0.0, false},
        {"left end point", 1.0 + (R - xi0) * std::cos(a), 10.0 + (R - xi0) * std::sin(a),
         std::cos(a), std::sin(a), true},
        {"right end point", 29.0 - (R - xi0) * std::cos(a), 12.0 + (R - xi0) * std::sin(a),
         -std::cos(a), std::sin(a), false},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        System s;
        s.p.resize(1, 1);
        set_grain(s.p, 0, R);
        s.recipe = recipe();
        s.mu = mu;
        s.drive.amplitude = 4.0;
        s.drive.omega = 2.0 * std::numbers::pi * 10.0;
        s.drive.on = true;
        const double xb = s.drive.x(t_probe), vb = s.drive.v(t_probe);
        s.nl.setup({-2.0, 32.0, -2.0, 40.0, 3.3}, 0.5, *s.recipe, flat);
        Particles& p = s.p;
        p.x[0] = c.xc + xb;
        p.y[0] = c.y;
        p.vx[0] = vb - 15.0 * c.nx + 6.0 * -c.ny; // approaching at 15 cm/s, sliding at 6 cm/s
        p.vy[0] = -15.0 * c.ny + 6.0 * c.nx;
        p.omega[0] = 2.0; // g_t = 6 - omega R = 4.4 cm/s
        s.nl.build(p, xb);
        REQUIRE((c.left ? s.nl.left_plane() : s.nl.right_plane()).i.size() == 1);
        REQUIRE((c.left ? s.nl.right_plane() : s.nl.left_plane()).i.empty());
        compute_forces<ViscoHW, true>(s, t_probe);

        // Hand values from the stored position (R_eff = R, m_eff = m).
        const double ex = p.x[0] - xb - (c.left ? 1.0 : 29.0);
        const double ey = p.y[0] - (c.left ? 10.0 : 12.0);
        const double gap = ey >= 0 ? std::abs(ex) : std::hypot(ex, ey);
        const double xi = R - gap;
        const double xi_dot = 15.0, g_t = 6.0 - 2.0 * R; // by construction of v
        const double fel = k_hertz * std::sqrt(R) * std::pow(xi, 1.5);
        const double fn = fel + gamma_n * std::sqrt(R) * std::sqrt(xi) * xi_dot;
        const double ft_mag = std::min(gamma_s * sphere_mass(R) * g_t, mu * fn);
        const double tx = -c.ny, ty = c.nx;
        const double scale = fn + ft_mag;
        // xi ~ 0.04 from a gap ~ 0.76: cancellation ~ 20 ulp, as for pairs.
        CHECK(close(p.fx[0] * c.nx + p.fy[0] * c.ny, fn, kernel_tol, scale));
        CHECK(close(p.fx[0] * tx + p.fy[0] * ty, -ft_mag, kernel_tol, scale)); // g_t > 0
        CHECK(close(p.tau[0], R * ft_mag, kernel_tol, scale));
        CHECK(close(s.rates.wall_power, p.fx[0] * vb, 4 * eps, std::abs(p.fx[0] * vb)));
        CHECK(close(s.rates.diss_normal, (fn - fel) * xi_dot, kernel_tol, fel * xi_dot));
        CHECK(close(s.rates.diss_tangential, ft_mag * g_t, kernel_tol, ft_mag * g_t));
        CHECK(close(s.rates.elastic, 0.4 * fel * xi, kernel_tol, fel * xi));
    }
}

TEST_CASE("contact: CundallStrack stick, Coulomb cut and spring energy", "[contact][laws]") {
    // k_t = 1e6 dyn/cm, gamma_t m_eff = 2000 g/s, F_N = 1e4 dyn: cap mu F_N = 5000 dyn. Values
    // are products and sums of dyadic fractions: exact in double.
    const double k_t = 1e6, gt_m = 2000.0, fn = 1e4, h = 1.0 / 1024;
    const double z = 0.0015625; // 1/640: not dyadic, so compared to 2 ulp
    SECTION("stuck: the trial force, zeta advanced by g_t h") {
        double zeta = 0.001953125; // 2^-9
        const double f = CundallStrack::force(k_t, gt_m, mu, fn, 0.5, h, zeta);
        CHECK(zeta == 0.001953125 + 0.5 / 1024);
        CHECK(f == -k_t * (0.001953125 + 0.5 / 1024) - gt_m * 0.5); // -2441.40625 - 1000
        CHECK(std::abs(f) < mu * fn);
    }
    SECTION("probe: h = 0 leaves zeta") {
        double zeta = z;
        const double f = CundallStrack::force(k_t, gt_m, mu, fn, -0.25, 0.0, zeta);
        CHECK(zeta == z);
        CHECK(close(f, -k_t * z + gt_m * 0.25, 2 * eps, std::abs(f)));
    }
    SECTION("sliding: cut to mu F_N in the trial's direction, spring shortened (Luding)") {
        double zeta = 0.01; // trial -1e4 - 1000 dyn
        const double f = CundallStrack::force(k_t, gt_m, mu, fn, 0.5, 0.0, zeta);
        CHECK(f == -5000.0);
        CHECK(close(zeta, (5000.0 - 1000.0) / k_t, 2 * eps, zeta)); // -(F + gamma m g)/k
        // The shortened spring reproduces the cut force exactly at the next probe.
        double again = zeta;
        CHECK(close(CundallStrack::force(k_t, gt_m, mu, fn, 0.5, 0.0, again), -5000.0, 2 * eps,
                    5000.0));
        double neg = -0.01;
        CHECK(CundallStrack::force(k_t, gt_m, mu, fn, -0.5, 0.0, neg) == 5000.0);
        CHECK(close(neg, -(5000.0 - 1000.0) / k_t, 2 * eps, -neg));
    }
    SECTION("no normal load (or an attractive one): no force, the spring relaxes to -gamma m g/k") {
        double zeta = 0.01;
        CHECK(CundallStrack::force(k_t, gt_m, mu, -50.0, 0.5, 0.0, zeta) == 0.0);
        CHECK(zeta == -gt_m * 0.5 / k_t);
    }
    CHECK(CundallStrack::energy(k_t, 0.001953125) == 0.5 * k_t * 0.001953125 * 0.001953125);
    // The State interface: a history for Cundall-Strack only, its energy the spring's.
    CundallStrack::State st{0.001953125};
    const CundallStrack::Coeffs cc{k_t, gt_m};
    CHECK(CundallStrack::energy(st, cc) == CundallStrack::energy(k_t, 0.001953125));
    CHECK(CundallStrack::force(0.0, mu, fn, 0.5, 0.01, h, st, cc) ==
          -k_t * (0.001953125 + 0.5 / 1024) - gt_m * 0.5);
    STATIC_REQUIRE(ViscoCS::has_history);
    STATIC_REQUIRE(ViscoCS::stores_energy);
    STATIC_REQUIRE(ViscoCS::needs_rotation);
    STATIC_REQUIRE_FALSE(ViscoHW::has_history);
    STATIC_REQUIRE_FALSE(ViscoHWPaper::has_history);
    STATIC_REQUIRE_FALSE(ViscoHW::stores_energy);
    STATIC_REQUIRE(std::is_empty_v<HaffWerner::State>);
    // Torque conventions: the term subtracted from tau_i.
    CHECK(ConsistentTorques::on_i(2.5) == 2.5);
    CHECK(PaperTorques::on_i(2.5) == -2.5);
}

TEST_CASE("contact: linear_normal_stiffness is dF/dxi at the Hertz maximum overlap",
          "[contact][laws]") {
    // xi_max = (5 m v^2 / (4 k_r))^{2/5} (docs/model.md §3), k_lin = (3/2) k_r sqrt(xi_max); the
    // pair R = 1 at 251.33 cm/s has xi_max = 0.138 cm (§3 table: m_eff = m/2 = 4.19 g).
    const double k_r = k_hertz * std::sqrt(0.5), meff = 0.5 * sphere_mass(1.0), v = 251.33;
    const double xi = std::pow(5.0 * meff * v * v / (4.0 * k_r), 0.4);
    CHECK(xi == Approx(0.138).epsilon(5e-3));
    CHECK(close(linear_normal_stiffness(k_r, meff, v), 1.5 * k_r * std::sqrt(xi), 1e-14,
                k_r * std::sqrt(xi)));
}

TEST_CASE("contact: select_law with the tangential kinds", "[contact][registry]") {
    CHECK(std::holds_alternative<ViscoCS>(select_law(true, true, TangentialLaw::cundall_strack)));
    CHECK(std::holds_alternative<ViscoCSNoClamp>(
        select_law(true, false, TangentialLaw::cundall_strack)));
    CHECK(
        std::holds_alternative<ElasticCS>(select_law(false, false, TangentialLaw::cundall_strack)));
    CHECK(std::holds_alternative<ViscoHWPaper>(
        select_law(true, true, TangentialLaw::haff_werner_paper)));
    CHECK(std::holds_alternative<ViscoHWPaperNoClamp>(
        select_law(true, false, TangentialLaw::haff_werner_paper)));
    CHECK(std::holds_alternative<ElasticHWPaper>(
        select_law(false, true, TangentialLaw::haff_werner_paper)));
    CHECK(std::holds_alternative<ViscoHW>(select_law(true, true, TangentialLaw::haff_werner)));
    CHECK(std::holds_alternative<Elastic>(select_law(false, true, TangentialLaw::none)));
    CHECK(law_name(AnyLaw{ViscoCS{}}) == "hertz+viscoelastic+clamp0+cundall_strack");
    CHECK(law_name(AnyLaw{ElasticCS{}}) == "hertz+cundall_strack");
    CHECK(law_name(AnyLaw{ViscoHWPaper{}}) == "hertz+viscoelastic+clamp0+haff_werner_paper");
    CHECK(law_name(AnyLaw{ElasticHWPaper{}}) == "hertz+haff_werner_paper");
}

TEST_CASE("contact: the registry is the product of the slot lists, named by the parts",
          "[contact][registry]") {
    // 1 normal x 3 (damping, clamp: no clamp variant without damping) x 6 tangential choices
    // x 2 rolling parts; every law has its own name, and select_law finds each one again, from
    // the flags and from its LawChoice (the indices of its parts in the slot lists).
    STATIC_REQUIRE(contact::law_count == 36);
    std::set<std::string> names;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        auto one = [&]<class Law>(Law) {
            names.insert(Law::name());
            CHECK(law_name(select_law(choice_of<Law>())) == Law::name());
        };
        (one(contact::LawAt<I>{}), ...);
    }
    (std::make_index_sequence<contact::law_count>{});
    CHECK(names.size() == 36);
    for (const bool damping : {false, true})
        for (const bool clamp : {false, true})
            for (std::size_t t = 0; t < tangential_count; ++t)
                for (const int rolling : {0, 1}) {
                    const AnyLaw law =
                        select_law(damping, clamp, static_cast<TangentialLaw>(t), rolling);
                    std::string want = "hertz";
                    if (damping) want += clamp ? "+viscoelastic+clamp0" : "+viscoelastic";
                    if (t != 0) {
                        want += '+';
                        want += tangential_name(static_cast<TangentialLaw>(t));
                    }
                    if (rolling) want += "+constant_torque";
                    CHECK(law_name(law) == want);
                }
    CHECK(tangential_name(TangentialLaw::none) == "none");
    CHECK(tangential_name(TangentialLaw::haff_werner) == "haff_werner");
    CHECK(tangential_name(TangentialLaw::haff_werner_paper) == "haff_werner_paper");
    CHECK(tangential_name(TangentialLaw::cundall_strack) == "cundall_strack");
    CHECK(tangential_name(TangentialLaw::haff_werner_paper_slip) == "haff_werner_paper_slip");
    CHECK(tangential_name(TangentialLaw::mindlin) == "mindlin");
    // Without damping the clamp is not a choice: the law is the one listed with the first.
    LawChoice elastic_noclamp;
    elastic_noclamp.clamp = 1;
    CHECK(law_name(select_law(elastic_noclamp)) == "hertz");
}

namespace {

/// Rebuild `s`'s lists with recipe `r` and the contact history on.
void with_history(System& s, const CoeffRecipe& r, FlatWalls flat = {}) {
    s.recipe = r;
    s.nl.setup({-2.0, 40.0, -2.0, 40.0, 2.0 * 1.4 + 0.5}, 0.5, r, flat);
    s.nl.set_history(history_layout<ViscoCS>());
    s.nl.build(s.p, 0.0);
}

CoeffRecipe cs_recipe() {
    CoeffRecipe r = recipe();
    r.k_t_ratio = 0.3;
    r.gamma_t = 500.0;
    r.v_ref = 100.0;
    return r;
}

} // namespace

TEST_CASE("contact: kernel: Cundall-Strack on two grains, probe vs step, history reset",
          "[contact][kernel][cundall_strack]") {
    const double theta = 35.0 * std::numbers::pi / 180.0;
    System s = two_body(1.0, 0.75, theta, 0.05);
    with_history(s, cs_recipe());
    s.dt = 1e-5;
    HistoryColumn& h = s.nl.history().gg;
    REQUIRE(h.size() == 1);
    Particles& p = s.p;
    const double n[2] = {std::cos(theta), std::sin(theta)}, t[2] = {-n[1], n[0]};
    p.vx[0] = -12.0 * n[0] + 3.0 * t[0];
    p.vy[0] = -12.0 * n[1] + 3.0 * t[1];
    p.omega[0] = 2.0;
    p.omega[1] = -1.0;
    // Spring constants by hand: k_t = 0.3 (3/2) k_r sqrt(xi_ref) with the pair's m_eff.
    const double m0 = sphere_mass(1.0), m1 = sphere_mass(0.75), meff = m0 * m1 / (m0 + m1);
    const double k_r = k_hertz * std::sqrt(0.75 / 1.75);
    const double k_t = 0.3 * 1.5 * k_r * std::sqrt(std::pow(5 * meff * 1e4 / (4 * k_r), 0.4));
    CHECK(close(h.coeffs_as<SpringCoeffs>(0).k_t, k_t, 1e-14, k_t));
    CHECK(close(h.coeffs_as<SpringCoeffs>(0).gt_m, 500.0 * meff, 2 * eps, 500.0 * meff));

    const double zeta0 = 2e-4;
    const Hand hd = hand_for<ViscoHW>(s); // normal force and slip (the tangential part is ours)
    REQUIRE(hd.f_n > 0);
    auto expect = [&](double z) {
        return -h.coeffs_as<SpringCoeffs>(0).k_t * z - h.coeffs_as<SpringCoeffs>(0).gt_m * hd.g_t;
    };
    SECTION("a step advances zeta by g_t dt and uses it") {
        h.state[0] = zeta0;
        compute_forces<ViscoCS, true, true>(s, 0.0);
        const double z = zeta0 + hd.g_t * s.dt, ft = expect(z);
        REQUIRE(std::abs(ft) < mu * hd.f_n);
        CHECK(close(h.state[0], z, 4 * eps, z));
        const double scale = hd.f_n + std::abs(ft);
        CHECK(close(p.fx[0] * hd.tx + p.fy[0] * hd.ty, ft, kernel_tol, scale));
        CHECK(close(p.fx[0] * hd.nx + p.fy[0] * hd.ny, hd.f_n, kernel_tol, scale));
        CHECK(p.fx[0] == -p.fx[1]);
        CHECK(close(p.tau[0], -1.0 * ft, kernel_tol, scale));
        CHECK(close(p.tau[1], -0.75 * ft, kernel_tol, scale));
        CHECK(close(s.rates.spring, 0.5 * h.coeffs_as<SpringCoeffs>(0).k_t * z * z, kernel_tol,
                    h.coeffs_as<SpringCoeffs>(0).k_t * z * z));
        CHECK(close(s.rates.diss_tangential, -ft * hd.g_t, kernel_tol, std::abs(ft * hd.g_t)));
    }
    SECTION("a probe (Commit = false) evaluates zeta as it is and leaves it") {
        h.state[0] = zeta0;
        compute_forces<ViscoCS, true, false>(s, 0.0);
        CHECK(h.state[0] == zeta0);
        CHECK(close(p.fx[0] * hd.tx + p.fy[0] * hd.ty, expect(zeta0), kernel_tol, hd.f_n));
    }
    SECTION("beyond mu F_N the force is cut and the spring shortened") {
        h.state[0] = -0.5; // k_t zeta ~ 2e6 dyn >> mu F_N ~ 2.4e5 dyn
        compute_forces<ViscoCS, true, true>(s, 0.0);
        const double ft = p.fx[0] * hd.tx + p.fy[0] * hd.ty;
        CHECK(close(ft, mu * hd.f_n, kernel_tol, hd.f_n));
        CHECK(close(h.state[0],
                    -(mu * hd.f_n + h.coeffs_as<SpringCoeffs>(0).gt_m * hd.g_t) /
                        h.coeffs_as<SpringCoeffs>(0).k_t,
                    1e-12, std::abs(h.state[0])));
    }
    SECTION("a contact that ends drops its zeta; a new one starts from g_t dt") {
        h.state[0] = zeta0;
        const double x0 = p.x[0], y0 = p.y[0];
        p.x[0] = 10.0 + 1.9 * n[0]; // 0.15 apart: in the list, not touching
        p.y[0] = 10.0 + 1.9 * n[1];
        compute_forces<ViscoCS, true, true>(s, 0.0);
        CHECK(h.state[0] == 0.0);
        CHECK(p.fx[0] == 0.0);
        CHECK(s.rates.spring == 0.0);
        p.x[0] = x0;
        p.y[0] = y0;
        compute_forces<ViscoCS, true, true>(s, 0.0);
        CHECK(close(h.state[0], hd.g_t * s.dt, kernel_tol, std::abs(hd.g_t * s.dt)));
    }
}

TEST_CASE("contact: kernel: Cundall-Strack at wall particles and flat walls",
          "[contact][kernel][cundall_strack][walls]") {
    SECTION("wall particle: k_t from m_eff = m_i (the wall does not move)") {
        System s = two_body(0.9, 1.2, 2.0, 0.08, true);
        with_history(s, cs_recipe());
        s.dt = 1e-5;
        HistoryColumn& h = s.nl.history().gw;
        REQUIRE(h.size() == 1);
        const double k_r = k_hertz * std::sqrt(0.9 * 1.2 / 2.1), m = sphere_mass(0.9);
        CHECK(close(h.coeffs_as<SpringCoeffs>(0).k_t, 0.3 * linear_normal_stiffness(k_r, m, 100.0),
                    4 * eps, h.coeffs_as<SpringCoeffs>(0).k_t));
        s.p.vx[0] = 7.0;
        s.p.omega[0] = 3.0;
        compute_forces<ViscoCS, true, true>(s, 0.0);
        const Hand hd = hand_for<ViscoHW>(s);
        CHECK(close(h.state[0], hd.g_t * s.dt, kernel_tol, std::abs(hd.g_t * s.dt)));
        const double ft = -h.coeffs_as<SpringCoeffs>(0).k_t * h.state[0] -
                          h.coeffs_as<SpringCoeffs>(0).gt_m * hd.g_t;
        CHECK(close(s.p.fx[0] * hd.tx + s.p.fy[0] * hd.ty, ft, kernel_tol, hd.f_n));
        CHECK(close(s.p.tau[0], -0.9 * ft, kernel_tol, hd.f_n));
    }
    SECTION("flat wall: R_eff = R, m_eff = m; history per grain and wall") {
        FlatWalls flat;
        flat.enabled = true;
        flat.x_left = 1.0;
        flat.x_right = 29.0;
        flat.y_start_left = flat.y_start_right = 0.0;
        System s;
        s.p.resize(1, 1);
        set_grain(s.p, 0, 0.8);
        s.mu = mu;
        s.dt = 1e-5;
        s.p.x[0] = 1.0 + 0.8 - 0.04;
        s.p.y[0] = 20.0;
        s.p.vy[0] = 6.0;
        s.p.omega[0] = 2.0; // g_t = 6 - 1.6 = 4.4 cm/s along t = +y
        with_history(s, cs_recipe(), flat);
        HistoryColumn& h = s.nl.history().left;
        REQUIRE(h.size() == 1);
        CHECK(s.nl.history().right.size() == 0);
        CHECK(h.key[0] == plane_key(s.p, 0));
        const double m = sphere_mass(0.8);
        CHECK(close(h.coeffs_as<SpringCoeffs>(0).k_t,
                    0.3 * linear_normal_stiffness(k_hertz * std::sqrt(0.8), m, 100.0), 4 * eps,
                    h.coeffs_as<SpringCoeffs>(0).k_t));
        compute_forces<ViscoCS, true, true>(s, 0.0);
        CHECK(close(h.state[0], 4.4 * 1e-5, 4 * eps, 4.4e-5));
        const double ft =
            -h.coeffs_as<SpringCoeffs>(0).k_t * h.state[0] - 500.0 * m * (6.0 - 0.8 * 2.0);
        CHECK(close(s.p.fy[0], ft, kernel_tol, std::abs(s.p.fx[0])));
        CHECK(close(s.p.tau[0], -0.8 * ft, kernel_tol, std::abs(s.p.fx[0])));
    }
}

TEST_CASE("contact: kernel: the paper's torque signs flip the torque on i only",
          "[contact][kernel][haff_werner_paper]") {
    // Same force as the consistent law; tau_i = +R_i F_t instead of -R_i F_t, tau_j unchanged.
    const double theta = -70.0 * std::numbers::pi / 180.0;
    for (const bool wall : {false, true}) {
        INFO((wall ? "wall particle" : "grain pair"));
        System a = two_body(1.0, 0.75, theta, 0.05, wall);
        System b = two_body(1.0, 0.75, theta, 0.05, wall);
        for (System* s : {&a, &b}) {
            s->p.omega[0] = 10.0;
            s->p.vx[0] = 3.0;
            if (!wall) s->p.omega[1] = 4.0;
        }
        compute_forces<ViscoHW, true>(a, 0.0);
        compute_forces<ViscoHWPaper, true>(b, 0.0);
        REQUIRE(a.p.tau[0] != 0.0);
        CHECK(b.p.fx[0] == a.p.fx[0]);
        CHECK(b.p.fy[0] == a.p.fy[0]);
        CHECK(b.p.tau[0] == -a.p.tau[0]);
        if (!wall) CHECK(b.p.tau[1] == a.p.tau[1]);
        CHECK(b.rates.diss_tangential == a.rates.diss_tangential); // -F_t g_t: the force's power
    }
}

TEST_CASE("contact: kernel: wall contacts use the wall's mu, gamma_s and gamma_n",
          "[contact][kernel][walls]") {
    // Grain R = 0.9 on a wall particle R = 1.2, and the same geometry as a grain pair: the pair
    // keeps the material's coefficients, the wall contact takes the overrides.
    CoeffRecipe r = recipe();
    r.gamma_s_wall = 3000.0;
    r.gamma_n_wall = 50.0;
    for (const bool wall : {false, true}) {
        INFO((wall ? "wall particle" : "grain pair"));
        for (const double slip : {5.0, 400.0}) { // viscous, capped
            System s = two_body(0.9, 1.2, 2.0, 0.08, wall);
            s.recipe = r;
            s.nl.setup({0.0, 40.0, 0.0, 40.0, 2.0 * 1.4 + 0.5}, 0.5, r, FlatWalls{});
            s.nl.build(s.p, 0.0);
            s.mu_wall = 0.1;
            Particles& p = s.p;
            const double n[2] = {std::cos(2.0), std::sin(2.0)};
            p.vx[0] = -30.0 * n[0] - slip * n[1];
            p.vy[0] = -30.0 * n[1] + slip * n[0];
            compute_forces<ViscoHW, true>(s, 0.0);
            const Hand hd = hand(p, 0.0, true, true, false); // normal part with gamma_n
            const double m0 = sphere_mass(0.9), m1 = sphere_mass(1.2), meff = m0 * m1 / (m0 + m1);
            const double sr = std::sqrt(0.9 * 1.2 / 2.1);
            const double fel = k_hertz * sr * std::pow(hd.xi, 1.5);
            const double fn = fel + (wall ? 50.0 : gamma_n) * sr * std::sqrt(hd.xi) * hd.xi_dot;
            const double ft =
                std::min((wall ? 3000.0 : gamma_s) * meff * hd.g_t, (wall ? 0.1 : mu) * fn);
            CHECK(close(p.fx[0] * hd.nx + p.fy[0] * hd.ny, fn, kernel_tol, fn + ft));
            CHECK(close(p.fx[0] * hd.tx + p.fy[0] * hd.ty, -ft, kernel_tol, fn + ft));
        }
    }
}

namespace {

// A jittered lattice of 600 grains (spacing 1.9 cm, radii 0.8-1.2: most neighbours overlap)
// above a row of 40 wall particles, random velocities and spins; lists built once.
System crowd() {
    const Index ng = 600, nw = 40;
    System s;
    s.p.resize(ng + nw, ng);
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (Index k = 0; k < ng; ++k) {
        const auto q = static_cast<std::size_t>(k);
        set_grain(s.p, k, 0.8 + 0.4 * u(rng));
        s.p.x[q] = 2.0 + 1.9 * static_cast<double>(k % 30) + 0.3 * (u(rng) - 0.5);
        s.p.y[q] = 2.6 + 1.9 * static_cast<double>(k / 30) + 0.3 * (u(rng) - 0.5);
        s.p.vx[q] = 100.0 * (u(rng) - 0.5);
        s.p.vy[q] = 100.0 * (u(rng) - 0.5);
        s.p.omega[q] = 50.0 * (u(rng) - 0.5);
    }
    for (Index k = ng; k < ng + nw; ++k) {
        const auto q = static_cast<std::size_t>(k);
        set_wall(s.p, k, 1.0);
        s.p.x[q] = 1.45 * static_cast<double>(k - ng);
        s.p.y[q] = 1.0;
        s.p.vx[q] = 20.0; // a moving wall: its velocity enters the ledger's wall power
    }
    s.recipe = recipe();
    s.mu = mu;
    s.nl.setup({-2.0, 62.0, -2.0, 44.0, 2.0 * 1.2 + 0.5}, 0.5, *s.recipe, FlatWalls{});
    s.nl.build(s.p, 0.0);
    return s;
}

template <class Law, bool Ledger, bool Wall, bool Commit>
void blocked_vs_scalar(const System& s0) {
    System a = s0, b = s0;
    const PairList& L = Wall ? s0.nl.wall_pairs() : s0.nl.grain_pairs();
    HistoryColumn ha = Wall ? s0.nl.history().gw : s0.nl.history().gg, hb = ha;
    const auto k = Law::consts(0.7 * mu, s0.recipe->parts, Wall);
    const double h = Commit ? 1e-5 : 0.0;
    detail::KernelSums sa, sb;
    detail::pair_pass<Law, Ledger, Wall, Commit>(L, ha, a.p, k, h, sa);
    detail::pair_pass_scalar<Law, Ledger, Wall, Commit>(L, hb, b.p, k, h, sb);
    long differ = 0;
    for (std::size_t q = 0; q < a.p.fx.size(); ++q)
        differ += a.p.fx[q] != b.p.fx[q] || a.p.fy[q] != b.p.fy[q] || a.p.tau[q] != b.p.tau[q];
    CHECK(differ == 0);
    CHECK(ha.state == hb.state);
    CHECK(sa.wall_power == sb.wall_power);
    CHECK(sa.diss_n == sb.diss_n);
    CHECK(sa.diss_t == sb.diss_t);
    CHECK(sa.elastic == sb.elastic);
    CHECK(sa.spring == sb.spring);
    CHECK(sa.bad == sb.bad);
}

} // namespace

TEMPLATE_TEST_CASE("contact: kernel: the blocked pair pass gives the scalar pass's bits",
                   "[contact][kernel]", ViscoHW, ViscoHWNoClamp, Visco, ViscoNoClamp, ElasticHW,
                   Elastic, ViscoCS, ElasticCS, ViscoHWPaper,
                   (Law5<Viscoelastic, ClampZero, HW, ConstantTorque>),
                   (Law5<Viscoelastic, ClampZero, NoTan, ConstantTorque>),
                   (Law5<Viscoelastic, ClampZero, CS, ConstantTorque>)) {
    System s = crowd();
    std::get<ConstantTorque::Params>(s.recipe->parts).mu_roll = 0.1;
    std::get<ConstantTorque::Params>(s.recipe->parts).mu_roll_wall = 0.2;
    if constexpr (TestType::has_history) { // springs of random length, some pairs apart
        CoeffRecipe r = *s.recipe;
        r.gamma_t = 500.0;
        s.nl.setup({-2.0, 62.0, -2.0, 44.0, 2.0 * 1.2 + 0.5}, 0.5, r, FlatWalls{});
        s.nl.set_history(history_layout<TestType>());
        s.nl.build(s.p, 0.0);
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(-0.01, 0.01);
        for (HistoryColumn* h : {&s.nl.history().gg, &s.nl.history().gw})
            for (double& z : h->state)
                z = u(rng);
    }
    // Several blocks of 128 listed pairs, and contacts in most of them.
    REQUIRE(s.nl.grain_pairs().size() > 4 * 128);
    REQUIRE(s.nl.wall_pairs().size() > 20);
    System probe = s;
    compute_forces<TestType, false, false>(probe, 0.0);
    long touching = 0;
    for (std::size_t k = 0; k < probe.p.fx.size(); ++k)
        touching += probe.p.fx[k] != 0.0;
    REQUIRE(touching > 300);
    blocked_vs_scalar<TestType, true, false, false>(s);
    blocked_vs_scalar<TestType, false, false, false>(s);
    blocked_vs_scalar<TestType, true, true, false>(s);
    blocked_vs_scalar<TestType, false, true, false>(s);
    blocked_vs_scalar<TestType, true, false, true>(s);
    blocked_vs_scalar<TestType, true, true, true>(s);
}
