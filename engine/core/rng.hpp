// Seeded random numbers with results fixed by this code alone (std:: distributions are
// implementation-defined): mt19937_64 bits, 53-bit uniform doubles.
#pragma once

#include <cstdint>
#include <random>

namespace gs::engine {

class Rng {
  public:
    explicit Rng(std::uint64_t seed)
        : gen_(seed) {}
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
    /// Uniform in [a, b] (b reached only through rounding).
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    std::uint64_t bits() { return gen_(); }

  private:
    std::mt19937_64 gen_;
};

} // namespace gs::engine
