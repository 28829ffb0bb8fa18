// Error control over a grid of decisions (family.hpp).
#include "analysis/order/family.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gs::analysis {

double sign_test_p(int k, int n) {
    if (n <= 0 || k <= 0) return 1.0;
    if (k > n) return 0.0;
    // Sum of C(n, j) / 2^n for j >= k, in logs (n stays small, but keep it exact to round-off).
    double p = 0;
    for (int j = k; j <= n; ++j)
        p += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) -
                      n * std::log(2.0));
    return std::min(1.0, p);
}

std::vector<bool> holm(const std::vector<double>& p, double alpha) {
    const std::size_t m = p.size();
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
    std::vector<bool> reject(m, false);
    for (std::size_t r = 0; r < m; ++r) {
        // The r-th smallest p-value is compared with alpha / (m - r); the first failure stops.
        if (!(p[order[r]] <= alpha / static_cast<double>(m - r))) break;
        reject[order[r]] = true;
    }
    return reject;
}

SignPValues sign_p_values(const SeedCounts& c) {
    const int n = c.present + c.absent + c.undetermined;
    return {sign_test_p(c.present, n), sign_test_p(c.absent, n)};
}

std::vector<int> decide_grid(const std::vector<SeedCounts>& grid, double alpha) {
    std::vector<double> p;
    for (const SeedCounts& c : grid) {
        const SignPValues s = sign_p_values(c);
        p.push_back(s.present);
        p.push_back(s.absent);
    }
    const std::vector<bool> rej = holm(p, alpha);
    std::vector<int> out(grid.size(), 0);
    for (std::size_t i = 0; i < grid.size(); ++i)
        out[i] = rej[2 * i] ? 1 : (rej[2 * i + 1] ? -1 : 0);
    return out;
}

} // namespace gs::analysis
