// The column estimators against theory (analysis/transitions/indicators.hpp): synthetic folded
// columns of known true flow with Gaussian noise of known standard error, so the expectation of
// every estimator is known analytically; false-positive rates of the presence tests against
// their design level, and the Benjamini-Hochberg control. Rates are checked within binomial
// bands: with R independent trials of probability p the observed fraction has sd
// sqrt(p (1 - p) / R); 3.3 sd is a two-sided 1e-3 band, so a correct estimator fails one such
// check in a thousand runs of the test (the seeds are fixed, so in practice never).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/flow/indicators.hpp"
#include "engine/core/rng.hpp"
#include "synthetic.hpp"

using namespace gs::analysis;
using gs::analysis::test::gauss;

namespace {

constexpr double kCell = 2.0;

double phi(double z) {
    return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}
double Phi(double z) {
    return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

/// A column of rows y = 1, 3, ..., 99 whose left and right halves each carry mu(y) plus noise
/// of standard error sigma; the folded profile is their mean (se sigma / sqrt 2), as
/// folded_column pools two equally sampled columns.
FoldedColumn make_column(double (*mu)(double), double sigma, double h, gs::engine::Rng& rng,
                         double x = 10) {
    FoldedColumn c;
    c.x = x;
    c.x_mirror = 100 - x;
    c.h = c.h_left = c.h_right = h;
    for (Profile* p : {&c.left, &c.right, &c.folded}) {
        p->y.clear();
        for (int r = 0; r < 50; ++r)
            p->y.push_back(1.0 + kCell * r);
        p->u.assign(50, 0.0);
        p->se.assign(50, sigma);
        p->samples.assign(50, 100.0);
        p->phi.assign(50, 0.6);
    }
    for (int r = 0; r < 50; ++r) {
        const double y = c.left.y[static_cast<std::size_t>(r)];
        const std::size_t k = static_cast<std::size_t>(r);
        c.left.u[k] = mu(y) + (sigma > 0 ? sigma * gauss(rng) : 0.0);
        c.right.u[k] = mu(y) + (sigma > 0 ? sigma * gauss(rng) : 0.0);
        c.folded.u[k] = 0.5 * (c.left.u[k] + c.right.u[k]);
        c.folded.se[k] = sigma / std::numbers::sqrt2;
    }
    return c;
}

// Bulk column of a bed with its surface at h = 40: D's band is (6, 36), 15 rows, H = 30.
double down_clear(double y) {
    return y < 36 ? -0.5 : 0.0; // clear downward flow everywhere in the band
}
double zero_flow(double) {
    return 0.0;
}
double up_flow(double) {
    return 0.02; // weak upward flow: 0.4 sigma for sigma = 0.05
}
// Surface column: a positive top layer, then no flow.
double top_only(double y) {
    return y > 30 ? 0.3 : 0.0;
}

} // namespace

TEST_CASE("analysis: the noise-floor D is biased towards absent under clear flow, D_ho is not",
          "[analysis][indicators]") {
    // Truth: mu = -0.5 in all 15 rows of the band (6, 36), so (1/H) int min(mu, 0) dy = -0.5.
    // Folded rows have se s = sigma / sqrt 2. The former D has, per row, the expectation
    // E min(u, 0) + s phi(0) = mu Phi(-mu/s) - s phi(mu/s) + s phi(0) (docs/analysis.md), i.e.
    // -0.5 + 0.399 s for mu << -s: the bias +0.399 s per row of clear flow. D_ho's region (every
    // row, since the flow is 10 sigma) is fixed by the mirror column, so E D_ho = -0.5 exactly.
    // Over R replicates each mean has sd / sqrt R; 4 of those bound the comparison.
    const double sigma = 0.05, s = sigma / std::numbers::sqrt2;
    const int R = 2000;
    gs::engine::Rng rng(7);
    FoldedColumn surf = make_column(top_only, 0.0, 40, rng, 30);
    double mD = 0, mD2 = 0, mH = 0, mH2 = 0, se_h = 0;
    for (int k = 0; k < R; ++k) {
        const FoldedColumn bc = make_column(down_clear, sigma, 40, rng);
        const ColumnIndicators ci = column_indicators(surf, bc, kCell, IndicatorSpec{});
        REQUIRE(ci.cross_fitted);
        mD += ci.D / R;
        mD2 += ci.D * ci.D / R;
        mH += ci.D_ho / R;
        mH2 += ci.D_ho * ci.D_ho / R;
        se_h += ci.D_ho_se / R;
    }
    const double mu = -0.5;
    const double per_row = mu * Phi(-mu / s) - s * phi(mu / s) + s * phi(0);
    const double expect_D = per_row; // every row of the band has the same mu
    const double sdD = std::sqrt(mD2 - mD * mD), sdH = std::sqrt(mH2 - mH * mH);
    INFO("former D " << mD << " (analytic " << expect_D << "), D_ho " << mH << ", truth " << mu);
    CHECK(std::abs(mD - expect_D) < 4 * sdD / std::sqrt(R));
    CHECK((mD - mu) / s == Approx(1.0 / std::sqrt(2.0 * std::numbers::pi)).epsilon(0.05));
    CHECK(std::abs(mH - mu) < 4 * sdH / std::sqrt(R));
    // D_ho's standard error: each cross-fit sums 15 rows of weight a = 2 cm and se sigma,
    // sd_1 = sqrt(15) 2 sigma / H; the reported se is the Cauchy-Schwarz bound (sd_1 + sd_2)/2
    // = sd_1. With certain regions the two fits are independent, so the observed scatter is
    // sd_1 / sqrt 2 (2000 draws: the sample sd is within ~1.6 % of the true one).
    const double sd1 = std::sqrt(15.0) * 2.0 * sigma / 30.0;
    CHECK(se_h == Approx(sd1).epsilon(1e-9));
    CHECK(sdH == Approx(sd1 / std::sqrt(2.0)).epsilon(0.06));
}

TEST_CASE("analysis: the bulk and return-flow tests keep their level without flow",
          "[analysis][indicators]") {
    // Without downward flow the cross-fitted D_ho has expectation 0 (zero flow) or > 0 (upward
    // flow) given any region, and its se bounds the sd for any correlation of the two fits, so
    // P(D_ho < -k se) <= alpha = Phi(-k) = 0.0228 at k = 2. (With se = sqrt(var_1 + var_2) / 2,
    // which ignores the correlation, this check failed: 3.3 % for D_ho, 3.6 % for R.) Over
    // R = 2000 columns: binomial sd 0.0033, the one-sided 3.3 sd bound 0.0337. The same holds for R
    // below a surface layer with no return flow. The former D tested the same way is valid under
    // zero flow, and under the floor's bias its rate under clear flow is what the previous test
    // measures.
    const double sigma = 0.05, alpha = one_sided_level(2.0);
    const int R = 2000;
    gs::engine::Rng rng(11);
    int fp_zero = 0, fp_up = 0, fp_r = 0;
    const FoldedColumn surf0 = make_column(top_only, 0.0, 40, rng, 30);
    const FoldedColumn bulk0 = make_column(zero_flow, 0.0, 40, rng);
    double mean_zero = 0, mean_zero2 = 0;
    for (int k = 0; k < R; ++k) {
        const ColumnIndicators a =
            column_indicators(surf0, make_column(zero_flow, sigma, 40, rng), kCell, {});
        const ColumnIndicators b =
            column_indicators(surf0, make_column(up_flow, sigma, 40, rng), kCell, {});
        const ColumnIndicators c =
            column_indicators(make_column(top_only, sigma, 40, rng, 30), bulk0, kCell, {});
        fp_zero += a.bulk == Presence::present;
        fp_up += b.bulk == Presence::present;
        fp_r += c.p_R < alpha;
        mean_zero += a.D_ho / R;
        mean_zero2 += a.D_ho * a.D_ho / R;
    }
    const double band = alpha + 3.3 * std::sqrt(alpha * (1 - alpha) / R);
    INFO("false bulk presences: zero flow " << fp_zero << ", upward " << fp_up << ", return flow "
                                            << fp_r << " of " << R);
    CHECK(fp_zero <= band * R);
    CHECK(fp_up <= band * R);
    CHECK(fp_r <= band * R);
    // Under zero flow the regions are noise, and the two cross-fits correlate by rho = 1/pi in
    // the interior (indicators.cpp); the band's two end rows have 2 neighbours instead of 3,
    // rho = (43/45)/pi = 0.304. So the observed sd of D_ho is sqrt((1 + rho)/2) = 0.807 of one
    // fit's sd (independent fits would give 0.707, identical ones 1); each fit averages about
    // half the 15 rows, sd_1 = sqrt(7.5) 2 sigma / H. Tolerance 6 %: the sample sd of 2000 draws
    // (1.6 %) and the spread of the region size, which the formula takes at its mean.
    const double sd1 = std::sqrt(7.5) * 2.0 * sigma / 30.0;
    const double sd_zero = std::sqrt(mean_zero2 - mean_zero * mean_zero);
    INFO("D_ho under zero flow: sd " << sd_zero << ", one fit " << sd1);
    CHECK(sd_zero / sd1 ==
          Approx(std::sqrt((1 + 43.0 / 45.0 / std::numbers::pi) / 2)).epsilon(0.06));
    CHECK(std::abs(mean_zero) < 4 * sd_zero / std::sqrt(R));
}

TEST_CASE("analysis: the return-flow lobe follows the flow past shallow dips",
          "[analysis][indicators]") {
    // u_x of a surface column (h = 45.5, top band from 41.5): positive above 40, a shallow dip
    // of -0.08 at y = 37-39, positive again at 31-35, then the return flow from 29 down to the
    // bottom layer, strongest at the bottom (the shape of the 100 cm box's profiles). 3-row
    // running means: 41 and 39 > 0 (the top layer continues), 37 = -0.02 (the dip, integral
    // -0.04), 35-31 > 0, 29 = -0.087 and every row below < 0. The lobe is the negative run
    // with the largest integral: (6, 30). The former rule took a band as thick as the top
    // layer right below the first non-positive row, (30.5, 38): the dip and the positive rows,
    // a mean > 0, so a clear return flow read as none.
    Profile p;
    for (int r = 0; r < 50; ++r) {
        const double y = 1.0 + 2.0 * r;
        p.y.push_back(y);
        double u = y > 40 ? 0.3 : y > 36 ? -0.08 : y > 30 ? 0.1 : -0.6 * (1.0 - y / 40.0);
        if (y > 46) u = std::nan("");
        p.u.push_back(u);
        p.se.push_back(0.01);
    }
    const auto [lo, hi] = return_lobe(p, 2.0, 6.0, 41.5);
    CHECK(lo == Approx(6.0));
    CHECK(hi == Approx(30.0));
    const BandMean old_band = band_mean(p, 2.0, 30.5, 38.0);
    CHECK(old_band.mean > 0);
    CHECK(band_mean(p, 2.0, lo, hi).mean < -0.2);
    // A single negative run is taken whole.
    Profile q = p;
    for (std::size_t r = 0; r < q.y.size(); ++r)
        if (q.y[r] < 40) q.u[r] = -0.2;
    const auto [lo2, hi2] = return_lobe(q, 2.0, 6.0, 41.5);
    CHECK(lo2 == Approx(6.0));
    CHECK(hi2 == Approx(40.0));
    // No negative row: none.
    Profile z = p;
    for (double& u : z.u)
        if (std::isfinite(u)) u = std::abs(u);
    CHECK(std::isnan(return_lobe(z, 2.0, 6.0, 41.5).first));
}

TEST_CASE("analysis: Benjamini-Hochberg keeps the false discovery rate of a study's tests",
          "[analysis][indicators]") {
    // Hand example (q = 0.05, m = 5): sorted p 0.001, 0.012, 0.02, 0.04, 0.3 against i q / m =
    // 0.01, 0.02, 0.03, 0.04, 0.05: the largest i with p_(i) <= i q / m is 4.
    const std::vector<bool> r = benjamini_hochberg({0.04, 0.3, 0.001, 0.02, 0.012}, 0.05);
    CHECK(r == std::vector<bool>{true, false, true, true, true});
    // NaN tests count in m but are never rejected.
    CHECK(benjamini_hochberg({0.01, std::nan("")}, 0.05) == std::vector<bool>{true, false});
    // Global null, m = 270 independent tests (a study's 90 runs x 3): BH's family-wise error
    // equals q exactly (Benjamini & Hochberg 1995: FDR = m0/m q, and under the global null any
    // rejection is a false discovery). R = 2000 studies at q = 0.0228: sd 0.0033.
    const double q = one_sided_level(2.0);
    const int R = 2000, m = 270, m1 = 30;
    gs::engine::Rng rng(3);
    int any = 0;
    double fdp = 0;
    for (int k = 0; k < R; ++k) {
        std::vector<double> p(m);
        for (double& x : p)
            x = rng.uniform();
        const std::vector<bool> rej = benjamini_hochberg(p, q);
        for (bool b : rej)
            if (b) {
                ++any;
                break;
            }
        // With 30 real effects (p from a one-sided z test at a true z of 4): the false
        // discovery proportion's mean is <= (m - m1)/m q.
        for (int i = 0; i < m1; ++i)
            p[static_cast<std::size_t>(i)] = Phi(-(4.0 + gauss(rng)));
        const std::vector<bool> rj = benjamini_hochberg(p, q);
        int nr = 0, nf = 0;
        for (int i = 0; i < m; ++i)
            if (rj[static_cast<std::size_t>(i)]) {
                ++nr;
                nf += i >= m1;
            }
        fdp += nr > 0 ? static_cast<double>(nf) / nr / R : 0.0;
    }
    const double sd = std::sqrt(q * (1 - q) / R);
    CHECK(std::abs(static_cast<double>(any) / R - q) < 3.3 * sd);
    // FDP per study is at most 1 and its mean bounded by m0/m q = 0.0203; its sd over 2000
    // studies is below sqrt(0.0203 / 2000) = 0.0032 (FDP in [0, 1]: var <= mean).
    CHECK(fdp <= (m - m1) / static_cast<double>(m) * q + 3.3 * std::sqrt(0.0203 / R));
    // Uncorrected tests at q would find a false presence in 1 - (1 - q)^240 = 99.6 % of studies.
}
