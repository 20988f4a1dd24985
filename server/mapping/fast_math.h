#pragma once
// Fast arctangent and logarithm for the sonar inserter's inner loop (sonar_inserter.cpp):
// std::atan2 and std::log cost more than the rest of a cone cell together. Accurate to a
// few units in the last place (tested against the std functions), so the inserter's float
// cells stay equal to those of seed Algorithm 4's literal loop.

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/angle.h"

namespace nxtmap {

// atan(t) for t >= 0: Cephes' atan (S. Moshier), a rational P(t^2)/Q(t^2) on [0, 0.66]
// after reducing larger t with atan(t) = pi/4 + atan((t-1)/(t+1)) or pi/2 - atan(1/t).
inline double FastAtan(double t) {
  constexpr double kTan3PiOver8 = 2.41421356237309504880;
  constexpr double kPiOver2 = 1.57079632679489661923;
  constexpr double kPiOver4 = 0.78539816339744830962;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - kPiOver2
  double base = 0.0, x = t, extra = 0.0;
  if (t > kTan3PiOver8) {
    base = kPiOver2;
    x = -1.0 / t;
    extra = kMoreBits;
  } else if (t > 0.66) {
    base = kPiOver4;
    x = (t - 1.0) / (t + 1.0);
    extra = 0.5 * kMoreBits;
  }
  const double z = x * x;
  const double p = (((-8.750608600031904122785e-01 * z - 1.615753718733365076637e+01) * z -
                     7.500855792314704667340e+01) * z - 1.228866684490136173410e+02) * z -
                   6.485021904942025371773e+01;
  const double q = ((((z + 2.485846490142306297962e+01) * z + 1.650270098316988542046e+02) * z +
                     4.328810604912902668951e+02) * z + 4.853903996359136964868e+02) * z +
                   1.945506571482613964425e+02;
  return base + ((x * (z * p / q) + x) + extra);
}

// atan2(y, x) over the whole circle, in [-pi, pi], by FastAtan of min(|x|, |y|) / max(|x|,
// |y|) (within [0, 1], so one division besides Cephes' own) and the octant's symmetries;
// within a few ulp of std::atan2 (tested). (0, 0) gives std::atan2's answer.
inline double FastAtan2(double y, double x) {
  constexpr double kPiOver2 = 1.57079632679489661923;
  constexpr double kPiOver4 = 0.78539816339744830962;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - kPiOver2
  const double ax = x < 0.0 ? -x : x, ay = y < 0.0 ? -y : y;
  const double n = ax < ay ? ax : ay, m = ax < ay ? ay : ax;
  if (!(m > 0.0)) return std::atan2(y, x);  // the signed zeros' cases (and NaN)
  // Cephes' reduction for t = n / m in [0, 1]: t > 0.66 becomes (t - 1) / (t + 1).
  const bool reduce = n > 0.66 * m;
  const double u = reduce ? (n - m) / (n + m) : n / m;
  const double z = u * u;
  const double p = (((-8.750608600031904122785e-01 * z - 1.615753718733365076637e+01) * z -
                     7.500855792314704667340e+01) * z - 1.228866684490136173410e+02) * z -
                   6.485021904942025371773e+01;
  const double q = ((((z + 2.485846490142306297962e+01) * z + 1.650270098316988542046e+02) * z +
                     4.328810604912902668951e+02) * z + 4.853903996359136964868e+02) * z +
                   1.945506571482613964425e+02;
  double a = (reduce ? kPiOver4 : 0.0) + ((u * (z * p / q) + u) + (reduce ? 0.5 * kMoreBits : 0.0));
  // The octant's symmetries as selects: the signs change from cell to cell of a disc.
  a = ay > ax ? (kPiOver2 - a) + kMoreBits : a;
  a = x < 0.0 ? kPi - a : a;
  return y < 0.0 ? -a : a;
}

// log(x) for positive normal finite x, inline and within a few units of 1e-16 of std::log
// (tested): x = 2^e * m, m in [1, 2), c = 1 + i / kSize the table point nearest m,
// log(x) = e log 2 + log(c) + log1p(m / c - 1) with |m / c - 1| <= 1/256, log1p by its
// series to r^6 (the rest is below 3e-18). log(1) is exactly 0 (c = 1, r = 0). The table
// (2 KB) is built once.
class FastLog {
 public:
  static constexpr int kBits = 7;
  static constexpr int kSize = 1 << kBits;

  static const FastLog& Get() {
    static const FastLog table;
    return table;
  }

  double operator()(double x) const {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const int e = static_cast<int>(bits >> 52) - 1023;
    // Round (m - 1) * kSize to the nearest i in [0, kSize] by the top kBits + 1 bits of m.
    const std::size_t i =
        static_cast<std::size_t>((((bits >> (52 - kBits - 1)) & (2 * kSize - 1)) + 1) >> 1);
    const double m = std::bit_cast<double>((bits & kMantissa) | kOneExponent);
    const double r = m * inv_c_[i] - 1.0;
    const double r2 = r * r;
    // log1p(r) = r - r^2/2 + r^3/3 - r^4/4 + r^5/5 - r^6/6, paired for short chains.
    const double p = r2 * ((-0.5 + r * (1.0 / 3.0)) + r2 * ((-0.25 + r * 0.2) + r2 * (-1.0 / 6.0)));
    const double ed = static_cast<double>(e);
    return (ed * kLn2Hi + log_c_[i]) + (r + (p + ed * kLn2Lo));
  }

 private:
  static constexpr std::uint64_t kMantissa = (std::uint64_t{1} << 52) - 1;
  static constexpr std::uint64_t kOneExponent = std::uint64_t{1023} << 52;
  static constexpr double kLn2Hi = 6.93147180369123816490e-01;  // e * kLn2Hi is exact for |e| < 2048
  static constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi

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
