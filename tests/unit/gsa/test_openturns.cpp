// The Sobol estimators against OpenTURNS (Debian libopenturns-dev): on the same sample matrices
// A, B, AB_i (OpenTURNS's E_i) and BA_i (its C_i), the project's S1, ST and S2 against
// OpenTURNS's Saltelli, Jansen and Martinez algorithms. The estimators are not all the same
// formula (docs/analysis.md, "Global sensitivity"), so the tolerance of each comparison is
// derived from the scatter of the difference itself: both estimates are recomputed on 100
// paired bootstrap resamples of the base rows, and |mine - theirs| must lie within 4 standard
// deviations of that difference (a two-sided normal tail of 6e-5). Where the formulas agree
// (Jansen's total index) the ratio of the two is one number for every factor (the variances
// that normalise them differ), checked to rounding; the project's indices are put on
// OpenTURNS's variance by that ratio before the comparisons, so that these test the estimators'
// numerators, and the Jansen total indices then agree to rounding.
#include <catch2/catch.hpp>

#include <openturns/JansenSensitivityAlgorithm.hxx>
#include <openturns/Log.hxx>
#include <openturns/MartinezSensitivityAlgorithm.hxx>
#include <openturns/SaltelliSensitivityAlgorithm.hxx>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/gsa/estimators.hpp"
#include "engine/core/rng.hpp"

using namespace gs::analysis::gsa;

namespace {

double ishigami(const std::vector<double>& x) {
    return std::sin(x[0]) + 7 * std::sin(x[1]) * std::sin(x[1]) +
           0.1 * std::pow(x[2], 4) * std::sin(x[0]);
}

/// The design: N base rows of A and B, then AB_i (A with column i from B) and BA_i (B with
/// column i from A); inputs and outputs as rows of blocks [A; B; AB_1..AB_k; BA_1..BA_k].
struct Design {
    std::size_t n = 0, k = 0;
    std::vector<std::vector<double>> x; // (2 + 2k) n rows
    std::vector<double> y;
};

Design make_design(std::size_t n, std::size_t k, std::uint64_t seed) {
    gs::engine::Rng r(seed);
    std::vector<std::vector<double>> A(n, std::vector<double>(k)), B = A;
    for (std::size_t q = 0; q < n; ++q)
        for (std::size_t j = 0; j < k; ++j) {
            A[q][j] = r.uniform(-M_PI, M_PI);
            B[q][j] = r.uniform(-M_PI, M_PI);
        }
    Design d;
    d.n = n;
    d.k = k;
    d.x = A;
    d.x.insert(d.x.end(), B.begin(), B.end());
    for (const bool ab : {true, false})
        for (std::size_t i = 0; i < k; ++i)
            for (std::size_t q = 0; q < n; ++q) {
                std::vector<double> row = ab ? A[q] : B[q];
                row[i] = ab ? B[q][i] : A[q][i];
                d.x.push_back(row);
            }
    for (const auto& row : d.x)
        d.y.push_back(ishigami(row));
    return d;
}

/// The indices of both implementations on the base rows `rows` (a resample, or all).
struct Both {
    std::vector<double> mine_S1, mine_ST, mine_S2; // S2 for (0,1), (0,2), (1,2)
    std::vector<double> S1[3], ST[3];              // Saltelli, Jansen, Martinez
    std::vector<double> S2;                        // Saltelli (OpenTURNS's shared S2 formula)
    double ratio = 0, ratio_spread = 0; // my ST / Jansen's ST, and its spread over factors
};

Both compute(const Design& d, const std::vector<std::size_t>& rows) {
    const std::size_t n = rows.size(), k = d.k, blocks = 2 + 2 * k;
    OT::Sample in(n * blocks, k), out(n * blocks, 1);
    SaltelliOutputs so;
    so.AB.assign(k, {});
    so.BA.assign(k, {});
    for (std::size_t b = 0; b < blocks; ++b)
        for (std::size_t q = 0; q < n; ++q) {
            const std::size_t src = b * d.n + rows[q], dst = b * n + q;
            for (std::size_t j = 0; j < k; ++j)
                in(dst, j) = d.x[src][j];
            out(dst, 0) = d.y[src];
            const double v = d.y[src];
            if (b == 0)
                so.A.push_back(v);
            else if (b == 1)
                so.B.push_back(v);
            else if (b < 2 + k)
                so.AB[b - 2].push_back(v);
            else
                so.BA[b - 2 - k].push_back(v);
        }
    Options o;
    o.bootstrap = 0;
    const SaltelliIndices m = saltelli(so, o);
    Both r;
    for (std::size_t i = 0; i < k; ++i) {
        r.mine_S1.push_back(m.S1[i].estimate);
        r.mine_ST.push_back(m.ST[i].estimate);
        for (std::size_t j = i + 1; j < k; ++j)
            r.mine_S2.push_back(m.S2[i][j].estimate);
    }
    const OT::SaltelliSensitivityAlgorithm sal(in, out, n);
    const OT::JansenSensitivityAlgorithm jan(in, out, n);
    const OT::MartinezSensitivityAlgorithm mar(in, out, n);
    const OT::SobolIndicesAlgorithmImplementation* alg[3] = {&sal, &jan, &mar};
    for (int a = 0; a < 3; ++a) {
        const OT::Point s1 = alg[a]->getFirstOrderIndices(), st = alg[a]->getTotalOrderIndices();
        for (std::size_t i = 0; i < k; ++i) {
            r.S1[a].push_back(s1[i]);
            r.ST[a].push_back(st[i]);
        }
    }
    const OT::SymmetricMatrix s2 = sal.getSecondOrderIndices();
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = i + 1; j < k; ++j)
            r.S2.push_back(s2(j, i));
    // Jansen's total index is the project's formula; only the variance that normalises it
    // differs (OpenTURNS's reference variance against the variance of all f_A and f_B), so
    // mine / theirs is one ratio for every factor. Dividing the project's indices by it puts
    // both on OpenTURNS's variance: the comparisons then see the estimators' numerators only.
    r.ratio = r.mine_ST[0] / r.ST[1][0];
    for (std::size_t i = 0; i < k; ++i)
        r.ratio_spread = std::max(r.ratio_spread, std::abs(r.mine_ST[i] / r.ST[1][i] - r.ratio));
    for (auto* v : {&r.mine_S1, &r.mine_ST, &r.mine_S2})
        for (double& x : *v)
            x /= r.ratio;
    return r;
}

} // namespace

TEST_CASE("gsa: Sobol estimators agree with OpenTURNS on the same sample matrices", "[gsa]") {
    OT::Log::Show(OT::Log::NONE); // OpenTURNS warns of estimates outside [0, 1]
    const Design d = make_design(1000, 3, 7);
    std::vector<std::size_t> all(d.n);
    for (std::size_t q = 0; q < d.n; ++q)
        all[q] = q;
    const Both full = compute(d, all);
    INFO("variance ratio " << full.ratio << ", spread over factors " << full.ratio_spread);
    CHECK(full.ratio_spread < 1e-12 * full.ratio); // rounding of sums of 1000 terms
    CHECK(std::abs(full.ratio - 1) < 0.1);         // two estimates of one variance
    // The differences on 100 paired resamples.
    struct Pair {
        std::string what;
        double mine, theirs;
        std::vector<double> diffs;
    };
    std::vector<Pair> pairs;
    const char* names[3] = {"Saltelli", "Jansen", "Martinez"};
    auto collect = [&](const Both& b, bool first) {
        std::size_t p = 0;
        auto add = [&](const std::string& what, double mine, double theirs) {
            if (first)
                pairs.push_back({what, mine, theirs, {}});
            else
                pairs[p].diffs.push_back(mine - theirs);
            ++p;
        };
        for (int a = 0; a < 3; ++a)
            for (std::size_t i = 0; i < d.k; ++i) {
                add(std::string("S1 x") + std::to_string(i + 1) + " vs " + names[a], b.mine_S1[i],
                    b.S1[a][i]);
                add(std::string("ST x") + std::to_string(i + 1) + " vs " + names[a], b.mine_ST[i],
                    b.ST[a][i]);
            }
        for (std::size_t q = 0; q < b.S2.size(); ++q)
            add("S2 pair " + std::to_string(q) + " vs Saltelli", b.mine_S2[q], b.S2[q]);
    };
    collect(full, true);
    gs::engine::Rng r(3);
    for (int rep = 0; rep < 100; ++rep) {
        std::vector<std::size_t> idx(d.n);
        for (auto& v : idx)
            v = std::min(d.n - 1, static_cast<std::size_t>(r.uniform() * static_cast<double>(d.n)));
        collect(compute(d, idx), false);
    }
    for (const Pair& p : pairs) {
        double m = 0, s2 = 0;
        for (const double v : p.diffs)
            m += v / static_cast<double>(p.diffs.size());
        for (const double v : p.diffs)
            s2 += (v - m) * (v - m) / static_cast<double>(p.diffs.size() - 1);
        const double tol = 4 * std::sqrt(s2) + 1e-12;
        INFO(p.what << ": mine " << p.mine << ", OpenTURNS " << p.theirs << ", difference "
                    << p.mine - p.theirs << ", tolerance " << tol);
        CHECK(std::abs(p.mine - p.theirs) <= tol);
        // Either estimate is a fair one: near the other to the sampling scale (N = 1000: the
        // indices' own standard errors are ~0.03).
        CHECK(std::abs(p.mine - p.theirs) < 0.1);
    }
}
