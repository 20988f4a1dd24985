#pragma once
// Fast arctangent and logarithm for the sonar inserter (sonar_inserter.cpp), one lane at a
// time: the functions of fast_math_lanes.inc over ScalarLanes, which the inserter also
// runs over wider lanes. Accurate to a few units in the last place (tested against the
// std functions).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/angle.h"
#include "server/mapping/simd_lanes.h"

namespace nxtmap {

namespace fast_math_scalar {
using Lanes = ScalarLanes;
#include "server/mapping/fast_math_lanes.inc"
}  // namespace fast_math_scalar

// atan2(y, x) over the whole circle, in [-pi, pi]; within a few ulp of std::atan2 (tested).
// (0, 0) gives std::atan2's answer.
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (!((ax < ay ? ay : ax) > 0.0)) return std::atan2(y, x);  // the signed zeros' cases (and NaN)
  return fast_math_scalar::Atan2Lanes(y, x);
}

// log(x) for positive normal finite x, within a few units of 1e-16 of std::log (tested);
// log(1) is exactly 0. The table (2 KB) is built once.
class FastLog {
 public:
  static constexpr int kBits = fast_math_scalar::kLogTableBits;
  static constexpr int kSize = fast_math_scalar::kLogTableSize;

  static const FastLog& Get() {
    static const FastLog table;
    return table;
  }

  double operator()(double x) const { return fast_math_scalar::LogLanes(x, inv_c(), log_c()); }

  // The tables LogLanes takes.
  const double* inv_c() const { return inv_c_.data(); }
  const double* log_c() const { return log_c_.data(); }

 private:
  FastLog() {
    for (int i = 0; i <= kSize; ++i) {
      inv_c_[static_cast<std::size_t>(i)] = 1.0 / (1.0 + static_cast<double>(i) / kSize);
      // log(1 / inv_c) of the rounded reciprocal, so that m * inv_c - 1 is what is left.
      log_c_[static_cast<std::size_t>(i)] = -std::log(inv_c_[static_cast<std::size_t>(i)]);
    }
  }
  std::array<double, kSize + 1> inv_c_{};
  std::array<double, kSize + 1> log_c_{};
};

}  // namespace nxtmap
