#include "robot-client/sim/sonar_cone.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nxtmap::sim {
namespace {

const std::vector<world::Obstacle> kWallAhead = {
    {world::Segment{{1.5, -1.0}, {1.5, 1.0}}, world::Material::kNormal}};

TEST(SonarConeTest, EvenRaysThenFeatureRaysWithOffsetAndIncidence) {
  const auto hits = CastCone(kWallAhead, MakePose(1.0, 0.0, 0.0), DegToRad(10.0), 3, 2.0);
  // Three even rays (-10, 0, 10 degrees), then the perpendicular foot's ray (0 degrees).
  ASSERT_EQ(hits.size(), 4u);
  EXPECT_NEAR(hits[0].offset_rad, DegToRad(-10.0), 1e-12);
  EXPECT_NEAR(hits[0].hit.range_m, 0.5 / std::cos(DegToRad(10.0)), 1e-12);
  EXPECT_NEAR(hits[0].incidence_rad, DegToRad(10.0), 1e-9);
  EXPECT_NEAR(hits[1].hit.range_m, 0.5, 1e-12);
  EXPECT_NEAR(hits[1].incidence_rad, 0.0, 1e-9);
  EXPECT_NEAR(hits[3].offset_rad, 0.0, 1e-12);
}

TEST(SonarConeTest, RaysBeyondRangeMeetNothing) {
  EXPECT_TRUE(CastCone(kWallAhead, MakePose(1.0, 0.0, 0.0), DegToRad(10.0), 5, 0.4).empty());
  EXPECT_TRUE(CastCone(kWallAhead, MakePose(1.0, 0.0, kPi), DegToRad(10.0), 5, 2.0).empty());
  EXPECT_EQ(CastCone(kWallAhead, MakePose(1.0, 0.0, 0.0), DegToRad(10.0), 1, 2.0).size(), 2u);
}

}  // namespace
}  // namespace nxtmap::sim
