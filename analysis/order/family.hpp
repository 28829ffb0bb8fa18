// Error control over a grid of decisions (docs/analysis.md, "Decisions over the grid"): a study
// makes one test per grid value (is the feature present in more than half of the seeds?), so a
// per-value level alpha gives P(some false decision) close to 1 - (1 - alpha)^m over m values.
// Holm's step-down rule bounds that family-wise rate by alpha for any dependence between the
// tests; Benjamini-Hochberg bounds the expected share of false decisions among those made (for
// independent or positively dependent tests, as the grid values' independent runs are).
// Runs whose class is undetermined are not dropped: a value is decided only if it stays
// significant when every undetermined run is counted against the decision.
#pragma once

#include <vector>

namespace gs::analysis {

/// P(X >= k) for X ~ Binomial(n, 1/2): the one-sided p-value of k of n seeds agreeing.
double sign_test_p(int k, int n);

/// Holm's step-down rule at family-wise rate alpha: which hypotheses are rejected.
std::vector<bool> holm(const std::vector<double>& p, double alpha);

// The Benjamini-Hochberg rule is benjamini_hochberg() of analysis/flow/indicators.hpp.

/// The seeds' classes at one grid value for one feature.
struct SeedCounts {
    int present = 0, absent = 0, undetermined = 0;
};

/// One-sided p-values of the two directions with the undetermined runs counted against each:
/// "present in a majority" uses k = present of n = all runs; "absent in a majority" k = absent.
struct SignPValues {
    double present = 1, absent = 1;
};
SignPValues sign_p_values(const SeedCounts& c);

/// The grid's decisions: +1 present in a majority, -1 absent in a majority, 0 undecided, with the
/// 2m one-sided tests (both directions at every value) under Holm at family-wise rate alpha.
std::vector<int> decide_grid(const std::vector<SeedCounts>& grid, double alpha);

} // namespace gs::analysis
