// Sampled designs: quantile functions of the factor distributions and the point generators
// (design.hpp). Random draws come from engine::Rng seeded by stable hashes of the point's
// identity, so a point never depends on how many others there are.
#include "study/design/design.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_qrng.h>

#include "engine/core/rng.hpp"
#include "study/design/hash.hpp"

namespace gs::study::design {
namespace {

/// v rounded to 12 significant digits, so that the last bits of exp(), the quantile function
/// and the arithmetic of the unit cube never reach a run's scene (and so its id).
double round12(double v) {
    if (!std::isfinite(v) || v == 0) return v;
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 11);
    double out = v;
    std::from_chars(buf, r.ptr, out);
    return out;
}

std::string number_text(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

/// Truncated-normal bounds as standard-normal CDF values.
std::pair<double, double> normal_cdf_range(const Normal& n) {
    const double a = n.min ? gsl_cdf_ugaussian_P((*n.min - n.mean) / n.sd) : 0.0;
    const double b = n.max ? gsl_cdf_ugaussian_P((*n.max - n.mean) / n.sd) : 1.0;
    return {a, b};
}

template <class... F>
struct Overload : F... {
    using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

/// Index of a unit coordinate among n equal bins: floor(u n), u = 1 in the last.
long bin_of(double u, long n) {
    const long k = static_cast<long>(std::floor(u * static_cast<double>(n)));
    return std::clamp(k, 0L, n - 1);
}

/// The identity text of a design's unit points: method, factor keys and the options that
/// shape the points (not the distributions: they only map the points).
std::string identity(const Design& d, std::uint64_t master) {
    std::ostringstream o;
    o << "grainshake design v1\nmaster: " << master << "\nmethod: " << method_name(d.method)
      << "\n";
    if (d.method == Method::morris) o << "levels: " << d.levels << "\n";
    for (const Factor& f : d.factors)
        o << "factor: " << f.key << "\n";
    return o.str();
}

engine::Rng rng_for(const std::string& id, const std::string& what, long k) {
    return engine::Rng(stable_hash(id + what + ": " + std::to_string(k) + "\n"));
}

const gsl_qrng_type* qrng_type(Method m) {
    switch (m) {
    case Method::sobol:
    case Method::saltelli:
        return gsl_qrng_sobol;
    case Method::halton:
        return gsl_qrng_halton;
    case Method::niederreiter:
        return gsl_qrng_niederreiter_2;
    default:
        return nullptr;
    }
}

/// The first n points of a GSL sequence of dimension dim, after skipping `skip`.
std::vector<std::vector<double>> qrng_points(const gsl_qrng_type* t, unsigned dim, long n,
                                             long skip) {
    std::unique_ptr<gsl_qrng, decltype(&gsl_qrng_free)> q(gsl_qrng_alloc(t, dim), gsl_qrng_free);
    if (!q) throw std::runtime_error("gsl_qrng_alloc failed");
    std::vector<double> x(dim);
    for (long k = 0; k < skip; ++k)
        gsl_qrng_get(q.get(), x.data());
    std::vector<std::vector<double>> out(static_cast<std::size_t>(n));
    for (auto& p : out) {
        gsl_qrng_get(q.get(), x.data());
        p = x;
    }
    return out;
}

/// Random shift modulo 1 (Cranley-Patterson rotation) with its own seed.
void shift(std::vector<std::vector<double>>& pts, std::uint64_t seed) {
    if (pts.empty()) return;
    engine::Rng r(stable_hash("grainshake design shift v1\nseed: " + std::to_string(seed) + "\n"));
    std::vector<double> s(pts.front().size());
    for (double& v : s)
        v = r.uniform();
    for (auto& p : pts)
        for (std::size_t j = 0; j < p.size(); ++j) {
            const double v = p[j] + s[j];
            p[j] = v >= 1.0 ? v - 1.0 : v;
        }
}

std::optional<DesignError> check_dist(const Factor& f, Method m) {
    const std::string key = "factors." + f.key;
    auto bad = [&](const std::string& msg) { return std::optional<DesignError>{{key, msg}}; };
    return std::visit(
        Overload{[&](const Uniform& u) -> std::optional<DesignError> {
                     if (!std::isfinite(u.lo) || !std::isfinite(u.hi) || !(u.lo < u.hi))
                         return bad("uniform needs finite bounds [lo, hi] with lo < hi");
                     return std::nullopt;
                 },
                 [&](const LogUniform& u) -> std::optional<DesignError> {
                     if (!(u.lo > 0) || !std::isfinite(u.hi) || !(u.lo < u.hi))
                         return bad("loguniform needs bounds [lo, hi] with 0 < lo < hi");
                     return std::nullopt;
                 },
                 [&](const Normal& n) -> std::optional<DesignError> {
                     if (!std::isfinite(n.mean) || !(n.sd > 0) || !std::isfinite(n.sd))
                         return bad("normal needs a finite mean and sd > 0");
                     if (n.min && n.max && !(*n.min < *n.max)) return bad("normal needs min < max");
                     if (m == Method::morris && (!n.min || !n.max))
                         return bad("morris puts points on the bounds of each factor: a normal "
                                    "factor needs both min and max");
                     const auto [a, b] = normal_cdf_range(n);
                     if (!(b > a)) return bad("normal's [min, max] holds no probability");
                     return std::nullopt;
                 },
                 [&](const Integer& i) -> std::optional<DesignError> {
                     if (!(i.lo < i.hi)) return bad("integer needs bounds [lo, hi] with lo < hi");
                     return std::nullopt;
                 },
                 [&](const Choice& c) -> std::optional<DesignError> {
                     if (c.values.size() < 2) return bad("choice needs at least two values");
                     return std::nullopt;
                 }},
        f.dist);
}

} // namespace

std::optional<Value> coupled_value(const Coupling& c, double x) {
    const double v = round12(c.times * std::pow(x, c.power));
    if (!std::isfinite(v)) return std::nullopt;
    return Value{number_text(v), v};
}

Value map_unit(const Distribution& d, double u) {
    u = std::clamp(u, 0.0, 1.0);
    return std::visit(
        Overload{[&](const Uniform& x) {
                     const double v = u >= 1.0 ? x.hi : round12(x.lo + (x.hi - x.lo) * u);
                     return Value{number_text(v), v};
                 },
                 [&](const LogUniform& x) {
                     const double v =
                         u >= 1.0   ? x.hi
                         : u <= 0.0 ? x.lo
                                    : round12(std::exp(std::log(x.lo) +
                                                       (std::log(x.hi) - std::log(x.lo)) * u));
                     return Value{number_text(v), v};
                 },
                 [&](const Normal& x) {
                     const auto [a, b] = normal_cdf_range(x);
                     double p = a + (b - a) * u;
                     double v;
                     if (u <= 0.0 && x.min)
                         v = *x.min;
                     else if (u >= 1.0 && x.max)
                         v = *x.max;
                     else {
                         constexpr double tiny = std::numeric_limits<double>::min();
                         p = std::clamp(p, tiny, 1.0 - std::numeric_limits<double>::epsilon());
                         v = round12(x.mean + x.sd * gsl_cdf_ugaussian_Pinv(p));
                         if (x.min) v = std::max(v, *x.min);
                         if (x.max) v = std::min(v, *x.max);
                     }
                     return Value{number_text(v), v};
                 },
                 [&](const Integer& x) {
                     const long v = x.lo + bin_of(u, x.hi - x.lo + 1);
                     return Value{std::to_string(v), static_cast<double>(v)};
                 },
                 [&](const Choice& x) {
                     const long k = bin_of(u, static_cast<long>(x.values.size()));
                     return Value{x.values[static_cast<std::size_t>(k)], static_cast<double>(k)};
                 }},
        d);
}

double mean(const Distribution& d) {
    return std::visit(
        Overload{
            [](const Uniform& x) { return 0.5 * (x.lo + x.hi); },
            [](const LogUniform& x) { return (x.hi - x.lo) / (std::log(x.hi) - std::log(x.lo)); },
            [](const Normal& x) {
                // Truncated normal: mean + sd (phi(alpha) - phi(beta)) / Z.
                const double al = x.min ? (*x.min - x.mean) / x.sd : -HUGE_VAL;
                const double be = x.max ? (*x.max - x.mean) / x.sd : HUGE_VAL;
                const auto [a, b] = normal_cdf_range(x);
                const double phi_a = std::isfinite(al) ? std::exp(-0.5 * al * al) : 0.0;
                const double phi_b = std::isfinite(be) ? std::exp(-0.5 * be * be) : 0.0;
                return x.mean + x.sd * (phi_a - phi_b) / std::sqrt(2 * M_PI) / (b - a);
            },
            [](const Integer& x) { return 0.5 * static_cast<double>(x.lo + x.hi); },
            [](const Choice& x) { return 0.5 * static_cast<double>(x.values.size() - 1); }},
        d);
}

double variance(const Distribution& d) {
    return std::visit(
        Overload{[](const Uniform& x) { return (x.hi - x.lo) * (x.hi - x.lo) / 12.0; },
                 [](const LogUniform& x) {
                     const double L = std::log(x.hi) - std::log(x.lo);
                     const double m = (x.hi - x.lo) / L;
                     return (x.hi * x.hi - x.lo * x.lo) / (2.0 * L) - m * m;
                 },
                 [](const Normal& x) {
                     const double al = x.min ? (*x.min - x.mean) / x.sd : -HUGE_VAL;
                     const double be = x.max ? (*x.max - x.mean) / x.sd : HUGE_VAL;
                     const auto [a, b] = normal_cdf_range(x);
                     const double Z = b - a, s2pi = std::sqrt(2 * M_PI);
                     const double phi_a = std::isfinite(al) ? std::exp(-0.5 * al * al) / s2pi : 0;
                     const double phi_b = std::isfinite(be) ? std::exp(-0.5 * be * be) / s2pi : 0;
                     const double aphi = std::isfinite(al) ? al * phi_a : 0.0;
                     const double bphi = std::isfinite(be) ? be * phi_b : 0.0;
                     const double r = (phi_a - phi_b) / Z;
                     return x.sd * x.sd * (1.0 + (aphi - bphi) / Z - r * r);
                 },
                 [](const Integer& x) {
                     const double n = static_cast<double>(x.hi - x.lo + 1);
                     return (n * n - 1.0) / 12.0;
                 },
                 [](const Choice& x) {
                     const double n = static_cast<double>(x.values.size());
                     return (n * n - 1.0) / 12.0;
                 }},
        d);
}

std::string describe(const Distribution& d) {
    std::ostringstream o;
    std::visit(
        Overload{[&](const Uniform& x) { o << "uniform [" << x.lo << ", " << x.hi << "]"; },
                 [&](const LogUniform& x) { o << "loguniform [" << x.lo << ", " << x.hi << "]"; },
                 [&](const Normal& x) {
                     o << "normal (mean " << x.mean << ", sd " << x.sd;
                     if (x.min) o << ", min " << *x.min;
                     if (x.max) o << ", max " << *x.max;
                     o << ")";
                 },
                 [&](const Integer& x) { o << "integer [" << x.lo << ", " << x.hi << "]"; },
                 [&](const Choice& x) {
                     o << "choice [";
                     for (std::size_t k = 0; k < x.values.size(); ++k)
                         o << (k ? ", " : "") << x.values[k];
                     o << "]";
                 }},
        d);
    return o.str();
}

const char* method_name(Method m) {
    switch (m) {
    case Method::random:
        return "random";
    case Method::lhs:
        return "lhs";
    case Method::sobol:
        return "sobol";
    case Method::halton:
        return "halton";
    case Method::niederreiter:
        return "niederreiter";
    case Method::morris:
        return "morris";
    case Method::saltelli:
        return "saltelli";
    }
    return "?";
}

std::optional<Method> method_of(const std::string& name) {
    for (Method m : kMethods)
        if (name == method_name(m)) return m;
    return std::nullopt;
}

int min_count(Method m) {
    return m == Method::morris || m == Method::saltelli ? 2 : 1;
}

double morris_delta(int levels) {
    return levels / (2.0 * (levels - 1));
}

int group_size(const Design& d) {
    const int k = static_cast<int>(d.factors.size());
    if (d.method == Method::saltelli) return d.second_order ? 2 * k + 2 : k + 2;
    if (d.method == Method::morris) return k + 1;
    return 1;
}

std::optional<DesignError> check(const Design& d) {
    if (d.factors.empty())
        return DesignError{"factors", "a sample block needs at least one factor"};
    for (std::size_t a = 0; a < d.factors.size(); ++a)
        for (std::size_t b = a + 1; b < d.factors.size(); ++b)
            if (d.factors[a].key == d.factors[b].key)
                return DesignError{"factors." + d.factors[a].key, "factor listed twice"};
    const int k = static_cast<int>(d.factors.size());
    if (d.count < min_count(d.method))
        return DesignError{"count", std::string(method_name(d.method)) +
                                        " needs count >= " + std::to_string(min_count(d.method)) +
                                        (d.method == Method::morris     ? " (trajectories)"
                                         : d.method == Method::saltelli ? " (base rows)"
                                                                        : "")};
    if (d.method == Method::morris && (d.levels < 2 || d.levels % 2 != 0))
        return DesignError{"levels", "morris needs an even number of levels >= 2"};
    if (const gsl_qrng_type* t = qrng_type(d.method)) {
        const unsigned dim = static_cast<unsigned>(d.method == Method::saltelli ? 2 * k : k);
        if (dim > t->max_dimension)
            return DesignError{"factors", std::string(method_name(d.method)) + " takes at most " +
                                              std::to_string(d.method == Method::saltelli
                                                                 ? t->max_dimension / 2
                                                                 : t->max_dimension) +
                                              " factors (GSL's " + t->name + " sequence has " +
                                              std::to_string(t->max_dimension) + " dimensions)"};
    }
    if (d.shift_seed && !qrng_type(d.method))
        return DesignError{"shift_seed", "a random shift applies to the quasi-random methods "
                                         "(sobol, halton, niederreiter, saltelli) only"};
    for (const Factor& f : d.factors)
        if (auto e = check_dist(f, d.method)) return e;
    return std::nullopt;
}

std::vector<Point> generate(const Design& d, std::uint64_t master_seed) {
    if (auto e = check(d)) throw std::invalid_argument(e->key + ": " + e->message);
    const std::size_t k = d.factors.size();
    const long n = d.count;
    const std::string id = identity(d, master_seed);
    std::vector<Point> out;
    switch (d.method) {
    case Method::random:
        for (long p = 0; p < n; ++p) {
            engine::Rng r = rng_for(id, "point", p);
            Point pt;
            pt.u.resize(k);
            for (double& v : pt.u)
                v = r.uniform();
            pt.group = static_cast<int>(p);
            out.push_back(std::move(pt));
        }
        break;
    case Method::lhs: {
        // Column j: a random permutation of the n strata, a uniform point in each.
        out.resize(static_cast<std::size_t>(n));
        for (long p = 0; p < n; ++p) {
            out[static_cast<std::size_t>(p)].u.resize(k);
            out[static_cast<std::size_t>(p)].group = static_cast<int>(p);
        }
        for (std::size_t j = 0; j < k; ++j) {
            engine::Rng r =
                rng_for(id, "lhs count " + std::to_string(n) + " column", static_cast<long>(j));
            std::vector<long> perm(static_cast<std::size_t>(n));
            std::iota(perm.begin(), perm.end(), 0L);
            for (long a = n - 1; a > 0; --a) {
                const long b = static_cast<long>(r.uniform() * static_cast<double>(a + 1));
                std::swap(perm[static_cast<std::size_t>(a)],
                          perm[static_cast<std::size_t>(std::min(b, a))]);
            }
            for (long p = 0; p < n; ++p)
                out[static_cast<std::size_t>(p)].u[j] =
                    (static_cast<double>(perm[static_cast<std::size_t>(p)]) + r.uniform()) /
                    static_cast<double>(n);
        }
        break;
    }
    case Method::sobol:
    case Method::halton:
    case Method::niederreiter: {
        auto pts = qrng_points(qrng_type(d.method), static_cast<unsigned>(k), n, 0);
        if (d.shift_seed) shift(pts, *d.shift_seed);
        for (long p = 0; p < n; ++p) {
            Point pt;
            pt.u = std::move(pts[static_cast<std::size_t>(p)]);
            pt.group = static_cast<int>(p);
            out.push_back(std::move(pt));
        }
        break;
    }
    case Method::morris: {
        const double delta = morris_delta(d.levels);
        const int base_levels = d.levels / 2; // i / (p - 1) + Delta <= 1 for i < p / 2
        for (long t = 0; t < n; ++t) {
            engine::Rng r = rng_for(id, "trajectory", t);
            std::vector<double> x(k);
            std::vector<double> dir(k);
            for (std::size_t j = 0; j < k; ++j) {
                const long i =
                    std::min<long>(static_cast<long>(r.uniform() * base_levels), base_levels - 1);
                dir[j] = r.uniform() < 0.5 ? 1.0 : -1.0;
                x[j] = static_cast<double>(i) / (d.levels - 1) + (dir[j] < 0 ? delta : 0.0);
            }
            std::vector<std::size_t> order(k);
            std::iota(order.begin(), order.end(), std::size_t{0});
            for (std::size_t a = k; a-- > 1;) {
                const auto b = static_cast<std::size_t>(r.uniform() * static_cast<double>(a + 1));
                std::swap(order[a], order[std::min(b, a)]);
            }
            for (std::size_t s = 0; s <= k; ++s) {
                if (s > 0) {
                    const std::size_t j = order[s - 1];
                    x[j] += dir[j] * delta;
                    // Keep grid values exact (i / (p - 1)) against rounding of the sum.
                    x[j] = std::round(x[j] * (d.levels - 1)) / (d.levels - 1);
                }
                Point pt;
                pt.u = x;
                pt.group = static_cast<int>(t);
                pt.step = static_cast<int>(s);
                pt.block = std::string("T").append(std::to_string(t)) +
                           std::string("S").append(std::to_string(s));
                out.push_back(std::move(pt));
            }
        }
        break;
    }
    case Method::saltelli: {
        // Row r: GSL's Sobol point r + 1 of dimension 2k (the first, all 0.5, is skipped: there
        // A = B and the row carries no information); A = its first k coordinates, B the rest.
        auto pts = qrng_points(gsl_qrng_sobol, static_cast<unsigned>(2 * k), n, 1);
        if (d.shift_seed) shift(pts, *d.shift_seed);
        for (long r = 0; r < n; ++r) {
            const auto& row = pts[static_cast<std::size_t>(r)];
            const std::vector<double> A(row.begin(), row.begin() + static_cast<long>(k));
            const std::vector<double> B(row.begin() + static_cast<long>(k), row.end());
            int step = 0;
            auto push = [&](std::vector<double> u, std::string block) {
                Point pt;
                pt.u = std::move(u);
                pt.block = std::move(block);
                pt.group = static_cast<int>(r);
                pt.step = step++;
                out.push_back(std::move(pt));
            };
            push(A, "A");
            push(B, "B");
            for (std::size_t i = 0; i < k; ++i) {
                std::vector<double> ab = A;
                ab[i] = B[i];
                push(std::move(ab), std::string("AB").append(std::to_string(i + 1)));
            }
            if (d.second_order)
                for (std::size_t i = 0; i < k; ++i) {
                    std::vector<double> ba = B;
                    ba[i] = A[i];
                    push(std::move(ba), std::string("BA").append(std::to_string(i + 1)));
                }
        }
        break;
    }
    }
    return out;
}

double star_discrepancy_2d(const std::vector<std::vector<double>>& pts) {
    const std::size_t n = pts.size();
    if (n == 0) return 0;
    std::vector<double> xs, ys;
    for (const auto& p : pts) {
        xs.push_back(p[0]);
        ys.push_back(p[1]);
    }
    xs.push_back(1.0);
    ys.push_back(1.0);
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    double worst = 0;
    std::vector<double> open_y, closed_y;
    for (const double a : xs) {
        // Boxes [0, a) x [0, b) (open: too few points) and [0, a] x [0, b] (closed: too many).
        open_y.clear();
        closed_y.clear();
        for (const auto& p : pts) {
            if (p[0] < a) open_y.push_back(p[1]);
            if (p[0] <= a) closed_y.push_back(p[1]);
        }
        std::sort(open_y.begin(), open_y.end());
        std::sort(closed_y.begin(), closed_y.end());
        for (const double b : ys) {
            const auto lo = std::lower_bound(open_y.begin(), open_y.end(), b) - open_y.begin();
            const auto hi =
                std::upper_bound(closed_y.begin(), closed_y.end(), b) - closed_y.begin();
            const double vol = a * b;
            worst = std::max(worst, vol - static_cast<double>(lo) / static_cast<double>(n));
            worst = std::max(worst, static_cast<double>(hi) / static_cast<double>(n) - vol);
        }
    }
    return worst;
}

} // namespace gs::study::design
