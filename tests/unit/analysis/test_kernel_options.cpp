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
    CHECK(KernelSpec{KernelType::lucy, 3, 3}.describe() == "lucy width 3 cm cutoff 3 cm");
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
