// Global sensitivity estimators and their intervals (estimators.hpp).
#include "analysis/gsa/estimators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

#include <Eigen/Dense>
#include <gsl/gsl_cdf.h>

#include "engine/core/rng.hpp"

namespace gs::analysis::gsa {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Type-7 quantile of sorted values.
double quantile(const std::vector<double>& s, double q) {
    if (s.empty()) return kNaN;
    const double h = q * static_cast<double>(s.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, s.size() - 1);
    return s[lo] + (h - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

/// Percentile interval of bootstrap replicates (non-finite replicates dropped).
Interval percentile(double estimate, std::vector<double> reps, double confidence) {
    reps.erase(std::remove_if(reps.begin(), reps.end(), [](double v) { return !std::isfinite(v); }),
               reps.end());
    std::sort(reps.begin(), reps.end());
    const double a = 0.5 * (1.0 - confidence);
    return {estimate, quantile(reps, a), quantile(reps, 1.0 - a)};
}

/// Resampling indices: B sets of n row numbers drawn with replacement.
std::vector<std::vector<std::size_t>> resamples(std::size_t n, const Options& o) {
    engine::Rng r(o.seed);
    std::vector<std::vector<std::size_t>> out(static_cast<std::size_t>(std::max(o.bootstrap, 0)));
    for (auto& idx : out) {
        idx.resize(n);
        for (auto& v : idx)
            v = std::min(n - 1, static_cast<std::size_t>(r.uniform() * static_cast<double>(n)));
    }
    return out;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
    const std::size_t n = a.size();
    const double ma = std::accumulate(a.begin(), a.end(), 0.0) / static_cast<double>(n);
    const double mb = std::accumulate(b.begin(), b.end(), 0.0) / static_cast<double>(n);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t k = 0; k < n; ++k) {
        sab += (a[k] - ma) * (b[k] - mb);
        saa += (a[k] - ma) * (a[k] - ma);
        sbb += (b[k] - mb) * (b[k] - mb);
    }
    if (!(saa > 0) || !(sbb > 0)) return kNaN;
    return sab / std::sqrt(saa * sbb);
}

Interval fisher(double r, double se, double confidence) {
    if (!std::isfinite(r) || !std::isfinite(se)) return {r, kNaN, kNaN};
    const double z = std::atanh(std::clamp(r, -1.0 + 1e-15, 1.0 - 1e-15));
    const double q = gsl_cdf_ugaussian_Pinv(0.5 * (1.0 + confidence));
    return {r, std::tanh(z - q * se), std::tanh(z + q * se)};
}

/// The Saltelli estimators on the rows `idx` (all rows when empty).
struct SaltelliPoint {
    std::vector<double> S1, ST;
    std::vector<std::vector<double>> S2;
};
SaltelliPoint saltelli_on(const SaltelliOutputs& y, const std::vector<std::size_t>* idx) {
    const std::size_t n = idx ? idx->size() : y.A.size();
    auto row = [&](std::size_t q) { return idx ? (*idx)[q] : q; };
    const std::size_t k = y.AB.size();
    double sum = 0, sum2 = 0;
    for (std::size_t q = 0; q < n; ++q) {
        const std::size_t r = row(q);
        sum += y.A[r] + y.B[r];
    }
    const double mean = sum / static_cast<double>(2 * n);
    for (std::size_t q = 0; q < n; ++q) {
        const std::size_t r = row(q);
        sum2 += (y.A[r] - mean) * (y.A[r] - mean) + (y.B[r] - mean) * (y.B[r] - mean);
    }
    const double V = sum2 / static_cast<double>(2 * n);
    SaltelliPoint p;
    p.S1.assign(k, kNaN);
    p.ST.assign(k, kNaN);
    if (!(V > 0)) return p;
    // Centred on the mean of the rows' f_A and f_B: the first- and second-order sums are then
    // invariant to Y -> Y + c (uncentred, they gain c-proportional terms of zero mean whose
    // scatter grows with |c|: Ishigami + 1000 gave S1 intervals 15 wide).
    for (std::size_t i = 0; i < k; ++i) {
        double v1 = 0, vt = 0;
        for (std::size_t q = 0; q < n; ++q) {
            const std::size_t r = row(q);
            v1 += (y.B[r] - mean) * (y.AB[i][r] - y.A[r]);
            vt += (y.A[r] - y.AB[i][r]) * (y.A[r] - y.AB[i][r]);
        }
        p.S1[i] = v1 / static_cast<double>(n) / V;
        p.ST[i] = 0.5 * vt / static_cast<double>(n) / V;
    }
    if (!y.BA.empty()) {
        p.S2.assign(k, std::vector<double>(k, kNaN));
        for (std::size_t i = 0; i < k; ++i)
            for (std::size_t j = i + 1; j < k; ++j) {
                double v = 0;
                for (std::size_t q = 0; q < n; ++q) {
                    const std::size_t r = row(q);
                    v += (y.BA[i][r] - mean) * (y.AB[j][r] - mean) -
                         (y.A[r] - mean) * (y.B[r] - mean);
                }
                p.S2[i][j] = v / static_cast<double>(n) / V - p.S1[i] - p.S1[j];
            }
    }
    return p;
}

/// Elementary effects per factor of the trajectories `idx` (all when empty).
void morris_on(const std::vector<MorrisTrajectory>& t, const std::vector<std::size_t>* idx, int k,
               double delta, std::vector<double>& mu, std::vector<double>& mu_star,
               std::vector<double>& sigma) {
    std::vector<std::vector<double>> ee(static_cast<std::size_t>(k));
    const std::size_t n = idx ? idx->size() : t.size();
    for (std::size_t q = 0; q < n; ++q) {
        const MorrisTrajectory& tr = t[idx ? (*idx)[q] : q];
        for (std::size_t s = 1; s < tr.y.size(); ++s)
            ee[static_cast<std::size_t>(tr.factor[s - 1])].push_back(
                tr.sign[s - 1] * (tr.y[s] - tr.y[s - 1]) / delta);
    }
    mu.assign(static_cast<std::size_t>(k), kNaN);
    mu_star.assign(static_cast<std::size_t>(k), kNaN);
    sigma.assign(static_cast<std::size_t>(k), kNaN);
    for (std::size_t i = 0; i < ee.size(); ++i) {
        const auto& e = ee[i];
        if (e.empty()) continue;
        const double m = std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(e.size());
        double ma = 0, ss = 0;
        for (const double v : e) {
            ma += std::abs(v);
            ss += (v - m) * (v - m);
        }
        mu[i] = m;
        mu_star[i] = ma / static_cast<double>(e.size());
        sigma[i] = e.size() > 1 ? std::sqrt(ss / static_cast<double>(e.size() - 1)) : kNaN;
    }
}

/// Point estimates of the rank indices on the points `idx` (all when null); pr_dof: the residual
/// degrees of freedom n - 3 - q of each PRCC (q the controlled-for columns), for Fisher's z.
struct RankPoint {
    std::vector<double> sp, pr, pr_dof, eta;
};
RankPoint rank_on(const RankData& d, const std::vector<std::size_t>* idx,
                  const std::vector<bool>& nominal) {
    const std::size_t n = idx ? idx->size() : d.y.size(), k = d.x.size();
    auto at = [&](std::size_t q) { return idx ? (*idx)[q] : q; };
    std::vector<double> y(n);
    for (std::size_t q = 0; q < n; ++q)
        y[q] = d.y[at(q)];
    const std::vector<double> ry = ranks(y);
    // The regressor columns of each factor: its ranks, or one indicator per level but the
    // first (levels in code order: any other order spans the same space).
    std::vector<std::vector<std::vector<double>>> cols(k);
    std::vector<std::vector<double>> rx(k);
    for (std::size_t j = 0; j < k; ++j) {
        std::vector<double> v(n);
        for (std::size_t q = 0; q < n; ++q)
            v[q] = d.x[j][at(q)];
        if (!nominal[j]) {
            rx[j] = ranks(v);
            cols[j].push_back(rx[j]);
            continue;
        }
        std::vector<double> levels = v;
        std::sort(levels.begin(), levels.end());
        levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
        for (std::size_t l = 1; l < levels.size(); ++l) {
            std::vector<double> ind(n);
            for (std::size_t q = 0; q < n; ++q)
                ind[q] = v[q] == levels[l] ? 1.0 : 0.0;
            cols[j].push_back(std::move(ind));
        }
        rx[j] = std::move(v);
    }
    RankPoint p;
    p.sp.assign(k, kNaN);
    p.pr.assign(k, kNaN);
    p.pr_dof.assign(k, kNaN);
    p.eta.assign(k, kNaN);
    const double mean_rank = 0.5 * (static_cast<double>(n) + 1.0);
    for (std::size_t j = 0; j < k; ++j) {
        if (nominal[j]) {
            std::map<double, std::pair<double, int>> by_level; // sum of ranks, count
            double sst = 0;
            for (std::size_t q = 0; q < n; ++q) {
                auto& g = by_level[rx[j][q]];
                g.first += ry[q];
                ++g.second;
                sst += (ry[q] - mean_rank) * (ry[q] - mean_rank);
            }
            double ssb = 0;
            for (const auto& [level, g] : by_level) {
                const double m = g.first / g.second;
                ssb += g.second * (m - mean_rank) * (m - mean_rank);
            }
            // Kruskal-Wallis H = (n - 1) SS_between / SS_total (ties by average ranks) and the
            // bias-adjusted eta^2_H = (H - L + 1) / (n - L), L the levels present: the raw
            // share SS_between / SS_total has the null expectation (L - 1) / (n - 1) > 0, so
            // its interval would never hold 0; eta^2_H is ~0 without an effect.
            const double levels = static_cast<double>(by_level.size()), nd = static_cast<double>(n);
            if (sst > 0 && nd > levels)
                p.eta[j] = ((nd - 1) * ssb / sst - (levels - 1)) / (nd - levels);
            continue;
        }
        p.sp[j] = pearson(rx[j], ry);
        std::size_t q_cols = 0;
        for (std::size_t m = 0; m < k; ++m)
            if (m != j) q_cols += cols[m].size();
        // As many points as 4 + the controlled-for columns at least (one residual degree of
        // freedom more than Fisher's z needs), else no PRCC.
        if (n <= q_cols + 4) continue;
        Eigen::MatrixXd Z(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(q_cols + 1));
        Z.col(0).setOnes();
        Eigen::Index c = 1;
        for (std::size_t m = 0; m < k; ++m)
            if (m != j)
                for (const auto& col : cols[m])
                    Z.col(c++) =
                        Eigen::Map<const Eigen::VectorXd>(col.data(), static_cast<Eigen::Index>(n));
        const Eigen::VectorXd a =
            Eigen::Map<const Eigen::VectorXd>(rx[j].data(), static_cast<Eigen::Index>(n));
        const Eigen::VectorXd b =
            Eigen::Map<const Eigen::VectorXd>(ry.data(), static_cast<Eigen::Index>(n));
        const auto qr = Z.colPivHouseholderQr();
        const Eigen::VectorXd ea = a - Z * qr.solve(a);
        const Eigen::VectorXd eb = b - Z * qr.solve(b);
        p.pr[j] = pearson(std::vector<double>(ea.data(), ea.data() + ea.size()),
                          std::vector<double>(eb.data(), eb.data() + eb.size()));
        p.pr_dof[j] = static_cast<double>(n) - 3.0 - static_cast<double>(q_cols);
    }
    return p;
}

} // namespace

SaltelliIndices saltelli(const SaltelliOutputs& y, const Options& o) {
    const std::size_t n = y.A.size(), k = y.AB.size();
    if (n < 2) throw std::invalid_argument("saltelli: needs at least 2 base rows");
    if (y.B.size() != n || k == 0)
        throw std::invalid_argument(
            "saltelli: A and B need the same rows, and one AB block per factor");
    for (const auto& c : y.AB)
        if (c.size() != n) throw std::invalid_argument("saltelli: an AB block has the wrong size");
    if (!y.BA.empty() && y.BA.size() != k)
        throw std::invalid_argument("saltelli: one BA block per factor");
    for (const auto& c : y.BA)
        if (c.size() != n) throw std::invalid_argument("saltelli: a BA block has the wrong size");
    const SaltelliPoint full = saltelli_on(y, nullptr);
    std::vector<std::vector<double>> r1(k), rt(k);
    std::vector<std::vector<std::vector<double>>> r2(k, std::vector<std::vector<double>>(k));
    for (const auto& idx : resamples(n, o)) {
        const SaltelliPoint b = saltelli_on(y, &idx);
        for (std::size_t i = 0; i < k; ++i) {
            r1[i].push_back(b.S1[i]);
            rt[i].push_back(b.ST[i]);
            if (!b.S2.empty())
                for (std::size_t j = i + 1; j < k; ++j)
                    r2[i][j].push_back(b.S2[i][j]);
        }
    }
    SaltelliIndices out;
    for (std::size_t i = 0; i < k; ++i) {
        out.S1.push_back(percentile(full.S1[i], r1[i], o.confidence));
        out.ST.push_back(percentile(full.ST[i], rt[i], o.confidence));
    }
    if (!full.S2.empty()) {
        out.S2.assign(k, std::vector<Interval>(k, Interval{kNaN, kNaN, kNaN}));
        for (std::size_t i = 0; i < k; ++i)
            for (std::size_t j = i + 1; j < k; ++j)
                out.S2[i][j] = percentile(full.S2[i][j], r2[i][j], o.confidence);
    }
    return out;
}

MorrisIndices morris(const std::vector<MorrisTrajectory>& t, int k, double delta,
                     const Options& o) {
    if (t.empty()) throw std::invalid_argument("morris: no trajectories");
    for (const auto& tr : t) {
        if (tr.y.size() != tr.factor.size() + 1 || tr.sign.size() != tr.factor.size())
            throw std::invalid_argument("morris: a trajectory needs one more output than steps");
        for (const int f : tr.factor)
            if (f < 0 || f >= k) throw std::invalid_argument("morris: factor index out of range");
    }
    std::vector<double> mu, ms, sg;
    morris_on(t, nullptr, k, delta, mu, ms, sg);
    const auto K = static_cast<std::size_t>(k);
    std::vector<std::vector<double>> rmu(K), rms(K), rsg(K);
    for (const auto& idx : resamples(t.size(), o)) {
        std::vector<double> a, b, c;
        morris_on(t, &idx, k, delta, a, b, c);
        for (std::size_t i = 0; i < K; ++i) {
            rmu[i].push_back(a[i]);
            rms[i].push_back(b[i]);
            rsg[i].push_back(c[i]);
        }
    }
    MorrisIndices out;
    for (std::size_t i = 0; i < K; ++i) {
        out.mu.push_back(percentile(mu[i], rmu[i], o.confidence));
        out.mu_star.push_back(percentile(ms[i], rms[i], o.confidence));
        out.sigma.push_back(percentile(sg[i], rsg[i], o.confidence));
    }
    return out;
}

std::vector<double> ranks(const std::vector<double>& v) {
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (std::size_t a = 0; a < order.size();) {
        std::size_t b = a;
        while (b + 1 < order.size() && v[order[b + 1]] == v[order[a]])
            ++b;
        const double avg = 0.5 * static_cast<double>(a + b) + 1.0;
        for (std::size_t q = a; q <= b; ++q)
            r[order[q]] = avg;
        a = b + 1;
    }
    return r;
}

std::vector<Interval> spearman(const std::vector<std::vector<double>>& x,
                               const std::vector<double>& y, double confidence) {
    const std::vector<double> ry = ranks(y);
    const double n = static_cast<double>(y.size());
    std::vector<Interval> out;
    for (const auto& col : x) {
        if (col.size() != y.size()) throw std::invalid_argument("spearman: column size differs");
        const double r = pearson(ranks(col), ry);
        out.push_back(fisher(r, n > 3 ? std::sqrt(1.06 / (n - 3)) : kNaN, confidence));
    }
    return out;
}

std::vector<Interval> prcc(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                           double confidence) {
    const std::size_t n = y.size(), k = x.size();
    std::vector<std::vector<double>> rx;
    for (const auto& col : x) {
        if (col.size() != n) throw std::invalid_argument("prcc: column size differs");
        rx.push_back(ranks(col));
    }
    const std::vector<double> ry = ranks(y);
    std::vector<Interval> out;
    for (std::size_t j = 0; j < k; ++j) {
        // Regress rank(x_j) and rank(y) on an intercept and the other factors' ranks.
        Eigen::MatrixXd Z(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
        for (std::size_t q = 0; q < n; ++q) {
            Z(static_cast<Eigen::Index>(q), 0) = 1.0;
            Eigen::Index c = 1;
            for (std::size_t m = 0; m < k; ++m)
                if (m != j) Z(static_cast<Eigen::Index>(q), c++) = rx[m][q];
        }
        Eigen::VectorXd a =
            Eigen::Map<const Eigen::VectorXd>(rx[j].data(), static_cast<Eigen::Index>(n));
        Eigen::VectorXd b =
            Eigen::Map<const Eigen::VectorXd>(ry.data(), static_cast<Eigen::Index>(n));
        const auto qr = Z.colPivHouseholderQr();
        const Eigen::VectorXd ea = a - Z * qr.solve(a);
        const Eigen::VectorXd eb = b - Z * qr.solve(b);
        const double r = pearson(std::vector<double>(ea.data(), ea.data() + ea.size()),
                                 std::vector<double>(eb.data(), eb.data() + eb.size()));
        const double dof = static_cast<double>(n) - 3.0 - static_cast<double>(k - 1);
        out.push_back(fisher(r, dof > 0 ? 1.0 / std::sqrt(dof) : kNaN, confidence));
    }
    return out;
}

RankIndices rank_indices(const RankData& d, const Options& o) {
    const std::size_t n = d.y.size(), k = d.x.size();
    for (const auto& col : d.x)
        if (col.size() != n) throw std::invalid_argument("rank_indices: column size differs");
    if (!d.nominal.empty() && d.nominal.size() != k)
        throw std::invalid_argument("rank_indices: one nominal flag per factor");
    if (!d.cluster.empty() && d.cluster.size() != n)
        throw std::invalid_argument("rank_indices: one cluster per point");
    const std::vector<bool> nominal = d.nominal.empty() ? std::vector<bool>(k, false) : d.nominal;
    const RankPoint full = rank_on(d, nullptr, nominal);
    const bool clustered = !d.cluster.empty();
    const bool any_nominal = std::find(nominal.begin(), nominal.end(), true) != nominal.end();
    std::vector<std::vector<double>> bsp(k), bpr(k), beta(k);
    if (clustered || any_nominal) {
        // The resampled units: whole clusters (in first-appearance order), else single points.
        std::vector<std::vector<std::size_t>> units;
        if (clustered) {
            std::map<int, std::size_t> unit_of;
            for (std::size_t q = 0; q < n; ++q) {
                const auto [it, added] = unit_of.emplace(d.cluster[q], units.size());
                if (added) units.emplace_back();
                units[it->second].push_back(q);
            }
        } else {
            for (std::size_t q = 0; q < n; ++q)
                units.push_back({q});
        }
        std::vector<std::size_t> idx;
        for (const auto& pick : resamples(units.size(), o)) {
            idx.clear();
            for (const std::size_t u : pick)
                idx.insert(idx.end(), units[u].begin(), units[u].end());
            const RankPoint b = rank_on(d, &idx, nominal);
            for (std::size_t j = 0; j < k; ++j) {
                bsp[j].push_back(b.sp[j]);
                bpr[j].push_back(b.pr[j]);
                beta[j].push_back(b.eta[j]);
            }
        }
    }
    const Interval none{kNaN, kNaN, kNaN};
    const double nd = static_cast<double>(n);
    RankIndices out;
    for (std::size_t j = 0; j < k; ++j) {
        if (nominal[j]) {
            out.spearman.push_back(none);
            out.prcc.push_back(none);
            out.eta2.push_back(percentile(full.eta[j], beta[j], o.confidence));
            continue;
        }
        out.eta2.push_back(none);
        if (clustered) {
            out.spearman.push_back(percentile(full.sp[j], bsp[j], o.confidence));
            out.prcc.push_back(
                std::isfinite(full.pr[j]) ? percentile(full.pr[j], bpr[j], o.confidence) : none);
        } else {
            out.spearman.push_back(
                fisher(full.sp[j], nd > 3 ? std::sqrt(1.06 / (nd - 3)) : kNaN, o.confidence));
            out.prcc.push_back(
                std::isfinite(full.pr[j])
                    ? fisher(full.pr[j], 1.0 / std::sqrt(full.pr_dof[j]), o.confidence)
                    : none);
        }
    }
    return out;
}

} // namespace gs::analysis::gsa
