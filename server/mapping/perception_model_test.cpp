#include "server/mapping/perception_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nxtmap {
namespace {

const SonarOptions kSonar;  // R = 0.5 m, beta = 20 deg, e = 0.05 m, p_max = 0.98
const double kBeta = DegToRad(20.0);

// Eq. 3.3 as reconstructed: s = 0.5 + ((R - d)/R + (beta - a)/beta) / 4, clamped.
TEST(PerceptionModelTest, ConeCertaintyTable) {
  struct Row {
    double distance_m, angle_rad, certainty;
  };
  const Row table[] = {
      {0.25, 0.0, 0.875},          // half range, on axis
      {0.5, 0.0, 0.75},            // at R, on axis
      {0.25, kBeta / 2, 0.75},     // half range, half angle
      {0.5, kBeta, 0.5},           // the cone's far corner: no information
      {0.1, 0.0, 0.95},
      {0.4, 0.75 * kBeta, 0.6125},
      {0.0, 0.0, 0.98},            // raw 1.0, clamped to p_max
      {0.02, 0.0, 0.98},           // raw 0.99, clamped
      {0.55, kBeta, 0.5},          // raw 0.475 past R, clamped up to 0.5
  };
  for (const Row& row : table) {
    EXPECT_NEAR(ConeCertainty(row.distance_m, row.angle_rad, kSonar), row.certainty, 1e-12)
        << "d=" << row.distance_m << " a=" << row.angle_rad;
  }
}

TEST(PerceptionModelTest, CertaintyModelMatchesTheFormula) {
  const ConeCertaintyModel model(kSonar);
  for (double d = 0.0; d <= 0.56; d += 0.001) {
    for (double a = 0.0; a <= kBeta; a += kBeta / 97) {
      ASSERT_NEAR(model(d, a), ConeCertainty(d, a, kSonar), 1e-15) << d << " " << a;
    }
  }
}

TEST(PerceptionModelTest, CertaintyFallsWithDistanceAndAngle) {
  EXPECT_GT(ConeCertainty(0.1, 0.1, kSonar), ConeCertainty(0.3, 0.1, kSonar));
  EXPECT_GT(ConeCertainty(0.3, 0.0, kSonar), ConeCertainty(0.3, 0.2, kSonar));
}

TEST(PerceptionModelTest, ClassifyTable) {
  struct Row {
    double distance_m, angle_rad;
    std::optional<double> range_m;
    ConeRegion region;
  };
  const Row table[] = {
      {0.2, 0.0, 0.3, ConeRegion::kFree},       // d < v - e
      {0.251, 0.0, 0.3, ConeRegion::kSurface},  // v - e <= d <= v + e
      {0.349, 0.3, 0.3, ConeRegion::kSurface},
      {0.351, 0.0, 0.3, ConeRegion::kOutside},  // d > v + e
      {0.2, kBeta + 0.01, 0.3, ConeRegion::kOutside},
      {0.2, kBeta, 0.3, ConeRegion::kFree},      // ang <= beta is inside
      {0.01, 0.0, 0.03, ConeRegion::kSurface},   // v < e: no free space at all
      {0.45, 0.0, std::nullopt, ConeRegion::kFree},  // no echo: free out to R
      {0.5, 0.0, std::nullopt, ConeRegion::kFree},
      {0.51, 0.0, std::nullopt, ConeRegion::kOutside},
      {0.49, 0.0, 0.5, ConeRegion::kFree},       // v >= R counts as no echo
      {0.52, 0.0, 0.7, ConeRegion::kOutside},
      {0.45, 0.0, 0.47, ConeRegion::kSurface},   // a real echo just under R
  };
  for (const Row& row : table) {
    EXPECT_EQ(ClassifyConePoint(row.distance_m, row.angle_rad, row.range_m, kSonar), row.region)
        << "d=" << row.distance_m << " a=" << row.angle_rad;
  }
}

TEST(PerceptionModelTest, LogOddsUpdateTable) {
  // Surface on axis at 0.3 m: s = 0.5 + (0.4 + 1) / 4 = 0.85.
  EXPECT_NEAR(ConeLogOddsUpdate(0.3, 0.0, 0.3, kSonar), std::log(0.85 / 0.15), 1e-12);
  // Free on axis at 0.1 m: s = 0.95, so L falls by log(0.95 / 0.05).
  EXPECT_NEAR(ConeLogOddsUpdate(0.1, 0.0, 0.3, kSonar), -std::log(0.95 / 0.05), 1e-12);
  // Clamped at p_max near the sensor.
  EXPECT_NEAR(ConeLogOddsUpdate(0.0, 0.0, std::nullopt, kSonar), -std::log(0.98 / 0.02), 1e-12);
  // The far corner of the cone carries no information; outside changes nothing.
  EXPECT_NEAR(ConeLogOddsUpdate(0.5, kBeta, std::nullopt, kSonar), 0.0, 1e-12);
  EXPECT_EQ(ConeLogOddsUpdate(0.2, 0.5, 0.3, kSonar), 0.0);
  EXPECT_EQ(ConeLogOddsUpdate(0.4, 0.0, 0.3, kSonar), 0.0);
}

TEST(PerceptionModelTest, SurfaceAboveHalfFreeBelowHalf) {
  for (double d = 0.0; d <= 0.55; d += 0.01) {
    for (double a = 0.0; a <= kBeta; a += kBeta / 10) {
      const double update = ConeLogOddsUpdate(d, a, 0.3, kSonar);
      const ConeRegion region = ClassifyConePoint(d, a, 0.3, kSonar);
      if (region == ConeRegion::kSurface) {
        EXPECT_GE(update, 0.0);
      }
      if (region == ConeRegion::kFree) {
        EXPECT_LE(update, 0.0);
      }
    }
  }
}

TEST(PerceptionModelTest, ConePointOfACell) {
  const Pose2 sensor{1.0, 1.0, kPi / 2};
  const ConePoint ahead = ToConePoint(sensor, {1.0, 1.5});
  EXPECT_NEAR(ahead.distance_m, 0.5, 1e-12);
  EXPECT_NEAR(ahead.angle_off_axis_rad, 0.0, 1e-12);
  const ConePoint side = ToConePoint(sensor, {1.1, 1.1});
  EXPECT_NEAR(side.distance_m, std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(side.angle_off_axis_rad, kPi / 4, 1e-12);
  const ConePoint behind = ToConePoint(sensor, {1.0, 0.5});
  EXPECT_NEAR(behind.angle_off_axis_rad, kPi, 1e-12);
}

TEST(PerceptionModelTest, SensorPoseAddsTheBearing) {
  const Pose2 s = SensorPose({1.0, 2.0, 3.0}, 0.5);
  EXPECT_EQ(s.x, 1.0);
  EXPECT_EQ(s.y, 2.0);
  EXPECT_NEAR(s.theta, 3.5 - 2 * kPi, 1e-12);
}

TEST(PerceptionModelTest, NoEcho) {
  EXPECT_TRUE(IsNoEcho(std::nullopt, kSonar));
  EXPECT_TRUE(IsNoEcho(0.5, kSonar));
  EXPECT_TRUE(IsNoEcho(2.55, kSonar));
  EXPECT_FALSE(IsNoEcho(0.49, kSonar));
}

}  // namespace
}  // namespace nxtmap
