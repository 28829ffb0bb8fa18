// Global sensitivity estimators (docs/analysis.md, "Global sensitivity"): Morris elementary
// effects (mu, mu*, sigma), Sobol indices from Saltelli's A/B/AB_i/BA_i blocks (first order
// after Saltelli et al. 2010, total after Jansen 1999, second order after Saltelli 2002, the
// first- and second-order sums centred on the mean output), Spearman and partial rank
// correlations of numeric factors and the rank correlation ratio eta^2 of nominal ones; bootstrap
// (over points, base rows or whole Morris trajectories) or Fisher-z confidence intervals.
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

/// With f0 the mean and V the variance of all f_A and f_B: first-order S_i = mean((f_B - f0)
/// (f_ABi - f_A)) / V, total S_Ti = mean((f_A - f_ABi)^2) / (2 V), second-order S_ij =
/// mean((f_BAi - f0)(f_ABj - f0) - (f_A - f0)(f_B - f0)) / V - S_i - S_j; every index is
/// invariant to f -> a f + c. Percentile bootstrap intervals over the base rows (NaN bounds with
/// o.bootstrap = 0). Throws std::invalid_argument on inconsistent sizes or fewer than 2 rows.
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

/// The rank indices of one response against every factor of a design.
struct RankData {
    /// Per factor, its value at each point; for a nominal factor any numeric codes of its levels
    /// (only equality is used, so neither the codes nor their order change a result).
    std::vector<std::vector<double>> x;
    std::vector<bool> nominal; // per factor; empty: every factor numeric
    std::vector<double> y;
    /// Per point, the cluster it belongs to (a Morris trajectory); empty: independent points.
    std::vector<int> cluster;
};

struct RankIndices {
    /// Numeric factors: Spearman's rho and the partial rank correlation, in which the other
    /// factors enter as their ranks (numeric) or as level indicators (nominal). NaN estimate and
    /// bounds for a nominal factor: a rank of a nominal value has no meaning.
    std::vector<Interval> spearman, prcc;
    /// Nominal factors: eta^2_H of the response's ranks by the factor's L levels, (H - L + 1) /
    /// (n - L) with the Kruskal-Wallis H = (n - 1) SS_between / SS_total of the ranks: ~0
    /// without an effect (the raw share SS_between / SS_total is not: (L - 1) / (n - 1)), 1
    /// when the levels order the response completely; NaN for numeric factors.
    std::vector<Interval> eta2;
};

/// Rank indices with their intervals: without clusters, Fisher's z for spearman and prcc (as the
/// functions below) and a percentile bootstrap over points for eta2; with clusters, a percentile
/// bootstrap that resamples whole clusters for all three (points of one Morris trajectory share
/// all factors but one, so they are not independent and Fisher's z would be too narrow). PRCC
/// needs more points than 3 + the controlled-for columns, else NaN. Throws
/// std::invalid_argument on inconsistent sizes.
RankIndices rank_indices(const RankData& d, const Options& o);

} // namespace gs::analysis::gsa
