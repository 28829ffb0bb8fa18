// Sampled designs of a sweep's `sample:` block: factor distributions, and the point generators
// (random, Latin hypercube, the quasi-random Sobol, Halton and Niederreiter sequences of GSL,
// Morris trajectories, Saltelli's A/B/AB_i/BA_i blocks). A point is made in the unit cube and
// mapped to scene values through each factor's quantile function (docs/studies.md, "Sampled
// designs").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace gs::study::design {

/// Uniform on [lo, hi].
struct Uniform {
    double lo = 0, hi = 1;
};
/// log X uniform on [log lo, log hi]; 0 < lo.
struct LogUniform {
    double lo = 1, hi = 10;
};
/// Normal(mean, sd), truncated to [min, max] where given (sd > 0).
struct Normal {
    double mean = 0, sd = 1;
    std::optional<double> min, max;
};
/// Integers lo, lo + 1, ..., hi, each with probability 1/(hi - lo + 1).
struct Integer {
    long lo = 0, hi = 1;
};
/// One of the listed values (scene text: enum names, booleans, numbers), equally likely.
struct Choice {
    std::vector<std::string> values;
};
using Distribution = std::variant<Uniform, LogUniform, Normal, Integer, Choice>;

/// A factor's value at a point: the YAML scalar text that enters the scene, and a number for
/// the analysis (the value itself; for a choice, its index in the list).
struct Value {
    std::string text;
    double number = 0;
};

/// Quantile function: the value of `d` at unit coordinate u in [0, 1] (u = 0 and 1 give the
/// bounds; an unbounded normal tail is taken at the nearest representable u inside (0, 1)).
Value map_unit(const Distribution& d, double u);

/// Mean and variance of a distribution (a choice: of its index), for tests and reports.
double mean(const Distribution& d);
double variance(const Distribution& d);

/// Short text of a distribution for reports, e.g. "loguniform [100, 10000]".
std::string describe(const Distribution& d);

/// A scene key that a coupled factor sets from its value x: times * x^power. Several couplings
/// move keys together, e.g. a drive-speed ratio s at fixed peak acceleration sets
/// drive.amplitude = A0 s^2 and drive.frequency = f0 / s; a size ratio sets both radius bounds.
struct Coupling {
    std::string key; // scene key path
    double times = 1, power = 1;
};

/// The scene value of a coupling at factor value x, rounded to 12 significant digits (as the
/// factors' own values); nullopt unless finite (e.g. x <= 0 with a fractional power).
std::optional<Value> coupled_value(const Coupling& c, double x);

struct Factor {
    std::string key; // scene key path, e.g. "material.mu"; for a coupled factor, its name
    Distribution dist;
    std::vector<Coupling> set{}; // empty: the factor is the scene key `key` itself
};

enum class Method { random, lhs, sobol, halton, niederreiter, morris, saltelli };
/// Every method, in the order the docs and the sweep reader's messages list them.
inline constexpr Method kMethods[] = {Method::random,  Method::lhs,          Method::sobol,
                                      Method::halton,  Method::niederreiter, Method::morris,
                                      Method::saltelli};
/// The sweep-file name of a method, and the method of a name (nullopt if unknown).
const char* method_name(Method m);
std::optional<Method> method_of(const std::string& name);
/// The smallest `count` a method can use: 2 for morris and saltelli (their estimators compare
/// trajectories or base rows), else 1. check() and the sweep reader's message both use it.
int min_count(Method m);

struct Design {
    Method method = Method::sobol;
    int count = 0;                           // points; morris: trajectories; saltelli: base rows N
    int levels = 4;                          // morris: grid levels p (even, >= 2)
    bool second_order = false;               // saltelli: also the BA_i blocks (S_ij)
    std::optional<std::uint64_t> shift_seed; // sobol/halton/niederreiter: random shift (mod 1)
    std::vector<Factor> factors;
};

/// One generated point: unit coordinates (one per factor), its block label ("" for plain
/// designs; saltelli "A", "B", "AB<i>", "BA<i>" with i from 1; morris "T<t>S<s>", t and s from
/// 0), its group (saltelli base row, morris trajectory, else the point index) and step.
struct Point {
    std::vector<double> u;
    std::string block;
    int group = 0;
    int step = 0;
};

/// Why a design cannot be generated (message names the sub-key: "count", "levels", ...).
struct DesignError {
    std::string key, message;
};

/// Checks that the method can use the count, levels and factors; nullopt if fine.
std::optional<DesignError> check(const Design& d);

/// The points of a design, in a fixed order (group, then step). Point k depends only on
/// (master seed, the design's method, factors and options, k): for random, sobol, halton,
/// niederreiter, morris and saltelli a larger count keeps every earlier point (the first
/// count points, trajectories or base rows are the same); only lhs depends on the count.
/// Throws std::invalid_argument if check(d) fails.
std::vector<Point> generate(const Design& d, std::uint64_t master_seed);

/// Points per group: saltelli k + 2 (2k + 2 with second order), morris k + 1, else 1.
int group_size(const Design& d);

/// Morris grid step Delta = p / (2 (p - 1)).
double morris_delta(int levels);

/// Star discrepancy D*_N of points in [0, 1]^2, exact (O(N^2 log N)); for tests of the
/// sequences.
double star_discrepancy_2d(const std::vector<std::vector<double>>& pts);

} // namespace gs::study::design
