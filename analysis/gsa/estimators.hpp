// Global sensitivity estimators (docs/analysis.md, "Global sensitivity"): Morris elementary
// effects (mu, mu*, sigma), Sobol indices from Saltelli's A/B/AB_i/BA_i blocks (first order
// after Saltelli et al. 2010, total after Jansen 1999, second order after Saltelli 2002), and
// Spearman and partial rank correlations; bootstrap or Fisher-z confidence intervals.
#pragma once

#include <cstdint>
#include <vector>

namespace gs::analysis::gsa {

/// An estimate with the bounds of its confidence interval (NaN where undefined).
struct Interval {
    double estimate = 0, lo = 0, hi = 0;
};

struct Options {
    int bootstrap = 1000;     // resamples for the bootstrap intervals
    double confidence = 0.95; // two-sided level of every interval
    std::uint64_t seed = 1;   // of the bootstrap resampling
};

/// Model outputs of a Saltelli design of N base rows and k factors: A[r], B[r], AB[i][r] (A with
/// column i from B) and, for second order, BA[i][r] (B with column i from A).
struct SaltelliOutputs {
    std::vector<double> A, B;
    std::vector<std::vector<double>> AB, BA;
};

struct SaltelliIndices {
    std::vector<Interval> S1, ST;
    /// S2[i][j] for i < j (empty without the BA blocks); the lower triangle is left empty.
    std::vector<std::vector<Interval>> S2;
};

/// First-order S_i = mean(f_B (f_ABi - f_A)) / V and total S_Ti = mean((f_A - f_ABi)^2) / (2 V),
/// V the variance of all f_A and f_B; second-order S_ij = mean(f_BAi f_ABj - f_A f_B) / V - S_i
/// - S_j. Percentile bootstrap intervals over the base rows. Throws std::invalid_argument on
/// inconsistent sizes or fewer than 2 rows.
SaltelliIndices saltelli(const SaltelliOutputs& y, const Options& o);

/// One Morris trajectory: outputs y[0..k] at its k + 1 points; step s (1..k) changed factor
/// factor[s - 1] by sign[s - 1] * Delta in the unit cube.
struct MorrisTrajectory {
    std::vector<double> y;
    std::vector<int> factor;
    std::vector<double> sign;
};

struct MorrisIndices {
    std::vector<Interval> mu, mu_star, sigma;
};

/// Elementary effects EE = sign (y[s] - y[s-1]) / Delta per factor and trajectory; mu = mean
/// EE, mu* = mean |EE| (Campolongo et al. 2007), sigma = standard deviation of EE (n - 1);
/// percentile bootstrap intervals over trajectories. k factors.
MorrisIndices morris(const std::vector<MorrisTrajectory>& t, int k, double delta, const Options& o);

/// Ranks with ties given their average rank (1-based).
std::vector<double> ranks(const std::vector<double>& v);

/// Spearman's rank correlation of each column x[j] with y; interval by Fisher's z with
/// standard error sqrt(1.06 / (n - 3)) (Fieller, Hartley & Pearson 1957).
std::vector<Interval> spearman(const std::vector<std::vector<double>>& x,
                               const std::vector<double>& y, double confidence);

/// Partial rank correlation of each column with y given the other columns (Pearson's
/// correlation of the residuals of rank-transformed x[j] and y regressed on the other ranks);
/// interval by Fisher's z with standard error 1 / sqrt(n - 3 - (k - 1)).
std::vector<Interval> prcc(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                           double confidence);

} // namespace gs::analysis::gsa
