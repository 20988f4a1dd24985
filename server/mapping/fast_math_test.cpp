#include "server/mapping/fast_math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/angle.h"

namespace nxtmap {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Over a dense sweep of directions and lengths, and along the axes and diagonals: within
// 4 ulp of pi of std::atan2 (the inserter compares the result with the cone's half-angle).
TEST(FastMathTest, Atan2MatchesStdAtan2OverTheCircle) {
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double phi = -kPi + 2.0 * kPi * (i + 0.37) / 400000.0;
    const double r = std::pow(10.0, -3.0 + 6.0 * (((i % 1000) * 7919) % 1000) / 1000.0);
    const double y = r * std::sin(phi), x = r * std::cos(phi);
    const double err = std::abs(FastAtan2(y, x) - std::atan2(y, x));
    worst = std::max(worst, err);
    ASSERT_LE(err, 4.0 * kEps * kPi) << x << "," << y;
  }
  EXPECT_LT(worst, 2.0 * kEps * kPi);
  for (const double v : {1.0, 0.02, 3e-7}) {
    for (const double sx : {-1.0, 0.0, 1.0}) {
      for (const double sy : {-1.0, 0.0, 1.0}) {
        EXPECT_NEAR(FastAtan2(sy * v, sx * v), std::atan2(sy * v, sx * v), 4.0 * kEps * kPi)
            << sx << "," << sy;
      }
    }
  }
  EXPECT_EQ(FastAtan2(0.0, 0.0), std::atan2(0.0, 0.0));
  EXPECT_EQ(FastAtan2(0.0, -0.0), std::atan2(0.0, -0.0));  // pi, as the seed's loop sees it
  EXPECT_EQ(FastAtan2(0.0, -1.0), kPi);
}

// The inserter takes log(s / (1 - s)) for s in [0.5, p_max]: ratios from 1 to 1e6 and the
// table's interval edges, each within a few units of 1e-16 of std::log.
TEST(FastMathTest, LogMatchesStdLog) {
  const FastLog& log = FastLog::Get();
  double worst = 0.0;
  for (int i = 0; i <= 1000000; ++i) {
    const double x = std::pow(10.0, i * 6e-6);  // [1, 1e6]
    const double exact = std::log(x);
    const double err = std::abs(log(x) - exact);
    worst = std::max(worst, err / std::max(1.0, exact));
    ASSERT_LE(err, 3.0 * kEps * std::max(1.0, exact)) << x;
  }
  EXPECT_LT(worst, 2.0 * kEps);
  for (int i = 0; i <= 2 * FastLog::kSize; ++i) {  // interval edges of [1, 2] and [0.5, 1]
    for (const double x : {1.0 + static_cast<double>(i) / FastLog::kSize,
                           0.5 + 0.5 * static_cast<double>(i) / FastLog::kSize}) {
      for (const double y : {x, std::nextafter(x, 0.0), std::nextafter(x, 4.0)}) {
        ASSERT_NEAR(log(y), std::log(y), 3.0 * kEps) << y;
      }
    }
  }
  EXPECT_EQ(log(1.0), 0.0);
  // The logit of eq. 3.3's certainty over a dense sweep of s in [0.5, 0.999].
  for (int i = 0; i <= 1000000; ++i) {
    const double s = 0.5 + 0.499 * i / 1000000.0;
    ASSERT_NEAR(log(s / (1.0 - s)), std::log(s) - std::log(1.0 - s), 4.0 * kEps * 8.0) << s;
  }
}

}  // namespace
}  // namespace nxtmap
