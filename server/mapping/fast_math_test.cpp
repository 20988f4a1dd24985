#include "server/mapping/fast_math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nxtmap {
namespace {

TEST(FastMathTest, AtanMatchesStdAtanToAFewUlp) {
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double t = i < 100000 ? i * 1e-5 : std::pow(10.0, (i - 100000) * 6e-5);  // [0, 1e6]
    const double exact = std::atan(t);
    const double err = std::abs(FastAtan(t) - exact);
    worst = std::max(worst, err / std::max(exact, 1e-300));
    ASSERT_LE(err, 4.0 * std::numeric_limits<double>::epsilon() * std::max(exact, 1e-300)) << t;
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(FastAtan(0.0), 0.0);
}

TEST(FastMathTest, SmallAtanMatchesStdAtanToAFewUlp) {
  for (int i = 0; i <= 100000; ++i) {
    const double t = kFastAtanSmallMax * i / 100000.0;
    const double exact = std::atan(t);
    ASSERT_LE(std::abs(FastAtanSmall(t) - exact),
              4.0 * std::numeric_limits<double>::epsilon() * std::max(exact, 1e-300))
        << t;
  }
  EXPECT_EQ(FastAtanSmall(0.0), 0.0);
  EXPECT_NEAR(kFastAtanSmallMax, std::tan(21.0 * std::acos(-1.0) / 180.0), 1e-15);
}

}  // namespace
}  // namespace nxtmap
