// Kernel coarse-graining on particle lattices with a known displacement (normalisation, area
// fraction, u = j / rho, block standard errors) and the analysis options (the sweep file's
// `analysis:` block, errors with file and line, resolution and listing).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "analysis/cli/options.hpp"
#include "analysis/fields/kernel.hpp"
#include "engine/core/errors.hpp"

using namespace gs::analysis;
using Catch::Matchers::Contains;

namespace {

// Grains of radius r on a square lattice of spacing a covering [0, 40]^2; frame k moves all of
// them by k * d (+ an alternating wobble that averages out per pair of frames).
Frames lattice(double a, double r, int frames, double dx, double dy, double wobble) {
    Frames f;
    std::vector<double> x0, y0;
    for (double y = 0.5 * a; y < 40; y += a)
        for (double x = 0.5 * a; x < 40; x += a) {
            x0.push_back(x);
            y0.push_back(y);
        }
    f.grains = x0.size();
    f.mass.assign(f.grains, 2.0);
    f.radius.assign(f.grains, r);
    f.interval = 0.05;
    f.block_pairs = 2;
    for (int k = 0; k < frames; ++k) {
        f.time.push_back(k * f.interval);
        const double w = (k % 2 ? wobble : -wobble);
        for (std::size_t i = 0; i < f.grains; ++i) {
            f.xy.push_back(x0[i] + k * dx + w);
            f.xy.push_back(y0[i] + k * dy);
        }
    }
    return f;
}

} // namespace

TEST_CASE("analysis: kernels are normalised in 2D") {
    for (const KernelSpec k :
         {KernelSpec{KernelType::gaussian, 1.0, 3.0}, KernelSpec{KernelType::gaussian, 0.7, 1.5},
          KernelSpec{KernelType::lucy, 2.5, 2.5}}) {
        const double rc = k.type == KernelType::lucy ? k.width : k.cutoff;
        double s = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i) {
            const double r = (i + 0.5) * rc / n;
            s += kernel_weight(k, r) * 2 * std::numbers::pi * r * rc / n;
        }
        INFO(k.describe());
        CHECK(s == Approx(1.0).epsilon(1e-6));
        CHECK(kernel_weight(k, rc * 1.0001) == 0.0);
    }
    // The description names the weighting (changed by design: the kernel is mass-weighted, the
    // binning number-weighted).
    CHECK(KernelSpec{KernelType::lucy, 3, 3}.describe() ==
          "lucy width 3 cm cutoff 3 cm (mass-weighted; binning: number-weighted)");
    CHECK(parse_kernel_type("gaussian") == KernelType::gaussian);
    CHECK_THROWS_AS(parse_kernel_type("tophat"), gs::InputError);
}

TEST_CASE("analysis: kernel coarse-graining recovers a uniform displacement and area fraction") {
    const double a = 1.0, r = 0.4, dx = 0.12, dy = -0.05;
    const Frames f = lattice(a, r, 7, dx, dy, 0.0);
    const Grid g{20, 25, 2.0}; // up to y = 50, above the lattice
    for (const KernelSpec k :
         {KernelSpec{KernelType::gaussian, 1.0, 3.0}, KernelSpec{KernelType::lucy, 3.0, 3.0}}) {
        INFO(k.describe());
        const Field c = coarse_grain(f, g, k);
        CHECK(c.method == "kernel " + k.describe());
        for (int iy = 3; iy < 16; ++iy)
            for (int ix = 3; ix < 16; ++ix) {
                const std::size_t n = g.at(ix, iy);
                CHECK(c.ux[n] == Approx(dx).margin(1e-12)); // j / rho of a rigid shift
                CHECK(c.uy[n] == Approx(dy).margin(1e-12));
                CHECK(c.phi[n] == Approx(std::numbers::pi * r * r / (a * a)).epsilon(0.01));
                // mass flux: rho u, rho = 2 g per cm^2 of lattice
                CHECK(c.jx[n] == Approx(2.0 * dx).epsilon(0.01));
                CHECK(c.ux_se[n] == Approx(0).margin(1e-12)); // identical blocks
                CHECK(c.blocks[n] == 3);
            }
        // Far from the grains (more than the cutoff above them): no data.
        CHECK(std::isnan(c.ux[g.at(5, 24)]));
        CHECK(c.phi[g.at(5, 24)] == 0.0);
    }
    // Unequal blocks give a standard error: a wobble of +-w alternates the pair displacements
    // (+2w, -2w), blocks of two pairs still average to d, so se = 0; use blocks of one pair.
    Frames w = lattice(a, r, 7, dx, dy, 0.1);
    w.block_pairs = 1;
    const Field c = coarse_grain(w, g, KernelSpec{KernelType::gaussian, 1.0, 3.0});
    const std::size_t n = g.at(8, 8);
    // Six pairs, three at dx + 0.2 and three at dx - 0.2, weighted by rho of their start frames,
    // which differs by ~1e-3 between the two wobble phases (grains cross the 3-sigma cutoff).
    CHECK(c.ux[n] == Approx(dx).margin(1e-3));
    // block means dx +- 0.2: sd = 0.2 sqrt(6/5), se = sd / sqrt(6)
    CHECK(c.ux_se[n] == Approx(0.2 * std::sqrt(6.0 / 5.0) / std::sqrt(6.0)).epsilon(1e-9));
    CHECK(c.uy_se[n] == Approx(0).margin(1e-12));
}

TEST_CASE("analysis: the sweep file's analysis block sets options, with file and line") {
    const std::string text = "name: damping\n"
                             "axes: {material.gamma_n: {logspace: [50, 10000, 30]}}\n"
                             "analysis:\n"
                             "  cell: 4\n"
                             "  columns: {bulk_x: 12, surface_x: 28, width: 3}\n"
                             "  bootstrap:\n"
                             "    count: 250\n"
                             "    seed: 9\n"
                             "  kernel: {type: lucy, width: 2.5}\n"
                             "  surface: {fraction: 0.4}\n"
                             "  figures: false\n";
    AnalysisOptions o;
    apply_analysis_block(o, text, "sweep.yaml");
    CHECK(o.cell == 4);
    CHECK(o.bulk_x == 12);
    CHECK(o.surface_x == 28);
    CHECK(o.column_width == 3);
    CHECK(o.bootstrap == 250);
    CHECK(o.bootstrap_seed == 9);
    CHECK(o.kernel.type == KernelType::lucy);
    CHECK(o.surface_fraction == 0.4);
    CHECK_FALSE(o.figures);
    CHECK(o.source.at("bootstrap.count") == "sweep.yaml:7");
    gs::engine::Scene s;
    resolve_options(o, s);
    CHECK(o.kernel.cutoff == 2.5); // Lucy: cutoff = support
    const std::string line = option_line(o);
    CHECK_THAT(line, Contains("bootstrap.count=250 (sweep.yaml:7)"));
    CHECK_THAT(line, Contains("kernel.type=lucy"));
    CHECK_THAT(line, Contains("significance=2;"));

    // Defaults: the paper's columns scale with the width.
    AnalysisOptions d;
    apply_analysis_block(d, "name: x\n", "s.yaml"); // no block
    gs::engine::Scene narrow;
    narrow.container.width = 30;
    resolve_options(d, narrow);
    CHECK(d.bulk_x == Approx(3));
    CHECK(d.surface_x == Approx(9));

    auto error_of = [](const std::string& t) {
        AnalysisOptions x;
        try {
            apply_analysis_block(x, t, "sweep.yaml");
        } catch (const gs::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(error_of("analysis:\n  bogus: 1\n"),
               Contains("sweep.yaml:2: key 'analysis.bogus': unknown key"));
    CHECK_THAT(error_of("analysis:\n  bootstrap: {count: many}\n"),
               Contains("key 'analysis.bootstrap.count': expected a number, got 'many'"));
    CHECK_THAT(error_of("analysis:\n  bootstrap: {count: 2.5}\n"), Contains("expected an integer"));
    CHECK_THAT(error_of("analysis:\n  kernel: {type: tophat}\n"),
               Contains("sweep.yaml:2: key 'analysis.kernel.type'"));
    CHECK_THAT(error_of("analysis:\n  figures: maybe\n"), Contains("expected true or false"));
    CHECK_THAT(error_of("analysis: [1, 2\n"), Contains("sweep.yaml:"));
    AnalysisOptions bad;
    bad.surface_fraction = 1.5;
    CHECK_THROWS_AS(resolve_options(bad, s), gs::InputError);
    bad = AnalysisOptions{};
    bad.surface_x = 150;
    CHECK_THROWS_WITH(resolve_options(bad, s), Contains("columns.surface_x"));
}

TEST_CASE("analysis: kernel coverage of the grid and the widths derived from the cell") {
    // A point of a cell is farther than rho from all nodes iff it lies outside the disc of
    // radius rho around its own cell's centre (for rho <= c/2 the neighbours' discs do not reach
    // in). Uniform positions: the uncovered fraction is 1 - pi rho^2 / c^2 = 1 - pi / 4 = 0.215
    // for the former default Lucy h = 1 cm on the 2 cm grid. A lattice of spacing 0.025 cm
    // (80 x 80 points per cell) over [0, 10]^2 (25 of the grid's cells) counts 0.2150 of its
    // points outside (computed once: the midpoint rule's error on the circle's boundary),
    // within 0.2 % of 0.2146.
    Frames f;
    for (int j = 0; j < 400; ++j)
        for (int i = 0; i < 400; ++i) {
            f.xy.push_back((i + 0.5) * 0.025);
            f.xy.push_back((j + 0.5) * 0.025);
        }
    f.grains = 400 * 400;
    f.mass.assign(f.grains, 1.0);
    f.radius.assign(f.grains, 0.1);
    f.time = {0.0};
    f.interval = 1;
    f.block_pairs = 1;
    const Grid g{20, 20, 2.0};
    const KernelCoverage old = kernel_coverage(f, g, KernelSpec{KernelType::lucy, 1.0, 1.0});
    CHECK(old.uncovered == Approx(1.0 - std::numbers::pi / 4).epsilon(0.003));
    CHECK(old.min_support == Approx(std::sqrt(2.0)));
    // coarse_grain refuses a support that leaves cell corners unreached, naming the key.
    CHECK_THROWS_WITH(coarse_grain(f, g, KernelSpec{KernelType::lucy, 1.0, 1.0}),
                      Contains("kernel.width") && Contains("1.414"));
    CHECK_THROWS_WITH(coarse_grain(f, g, KernelSpec{KernelType::gaussian, 0.4, 1.2}),
                      Contains("kernel.cutoff"));
    // The automatic widths: Lucy 1.5 cells, Gaussian 0.5 cells with the cutoff 3 sigma.
    const KernelSpec lu = resolve_kernel(KernelSpec{KernelType::lucy, 0, 0}, 2.0);
    CHECK(lu.width == 3.0);
    CHECK(lu.cutoff == 3.0);
    const KernelSpec ga = resolve_kernel(KernelSpec{KernelType::gaussian, 0, 0}, 2.0);
    CHECK(ga.width == 1.0);
    CHECK(ga.cutoff == 3.0);
    CHECK(resolve_kernel(KernelSpec{KernelType::lucy, 2.5, 0}, 2.0).width == 2.5); // kept
    // Full coverage with the defaults, and the node sum c^2 sum W (a partition of unity for an
    // ideal kernel) near 1, so every position carries its mass to the field alike: Lucy at
    // h = 1.5 c within 2.5 % (computed 0.990 .. 1.024); the Gaussian at sigma = c/2 (the former
    // default, kept) within 5 %: by Poisson summation its ripple is 2 exp(-2 pi^2 sigma^2 / c^2)
    // = 0.014 per direction and harmonic, at most ~4 cosines in phase, 0.057.
    const auto check_cover = [&](const KernelSpec& k, double tol) {
        INFO(k.describe());
        const KernelCoverage c = kernel_coverage(f, g, k);
        CHECK(c.uncovered == 0.0);
        CHECK(c.node_sum_min > 1 - tol);
        CHECK(c.node_sum_max < 1 + tol);
    };
    check_cover(lu, 0.025);
    check_cover(ga, 0.057);
    // The former Lucy default's node sum: 0 at the corners (h = c/2 < c/sqrt 2).
    CHECK(node_sum_range(KernelSpec{KernelType::lucy, 1.0, 1.0}, 2.0).first == 0.0);
    // At h = c the sum ranges about 0.50 .. 1.59: covered, but unequally weighted.
    const auto [lo, hi] = node_sum_range(KernelSpec{KernelType::lucy, 2.0, 2.0}, 2.0);
    CHECK(lo < 0.6);
    CHECK(hi > 1.5);
    // Grains above the grid are beyond every node: counted.
    Frames up = f;
    for (std::size_t i = 0; i < up.grains; ++i)
        up.xy[2 * i + 1] += 45.0; // y in [45, 55]: above the top node (y = 39) by more than h
    CHECK(kernel_coverage(up, g, lu).uncovered == 1.0);
}
