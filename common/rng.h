#pragma once
// The seeded random generator every model takes by reference (docs/style.md rule 3): no
// global generator anywhere, so a seed plus a session log reproduces a run exactly.
// The distributions are written out here rather than taken from <random>, whose
// std::normal_distribution is implementation-defined and caches state between calls.

#include <cmath>
#include <cstdint>
#include <limits>

#include "common/angle.h"

namespace nxtmap {

class Rng {
 public:
  using result_type = std::uint64_t;

  explicit Rng(std::uint64_t seed) { Seed(seed); }

  void Seed(std::uint64_t seed) {
    // splitmix64 expands the seed into the xoshiro256** state (its authors' recommendation).
    std::uint64_t z = seed;
    for (auto& s : state_) {
      z += 0x9e3779b97f4a7c15ULL;
      std::uint64_t t = z;
      t = (t ^ (t >> 30)) * 0xbf58476d1ce4e5b9ULL;
      t = (t ^ (t >> 27)) * 0x94d049bb133111ebULL;
      s = t ^ (t >> 31);
    }
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  // xoshiro256** 1.0.
  result_type operator()() {
    const std::uint64_t result = Rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = Rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 bits.
  double Uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

  // Uniform integer in [0, n), n > 0 (Lemire's nearly divisionless method would be
  // faster; the bias of a 64-bit modulo is below 2^-40 for any n we use).
  std::uint64_t UniformIndex(std::uint64_t n) { return (*this)() % n; }

  // Standard normal N(0, 1), Box-Muller without caching so every call costs the same
  // two draws and a replay stays aligned.
  double Gaussian() {
    double u1 = Uniform();
    while (u1 <= 0.0) u1 = Uniform();
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
  // N(0, sigma^2); sigma is a standard deviation.
  double Gaussian(double sigma) { return sigma * Gaussian(); }

  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4] = {};
};

}  // namespace nxtmap
