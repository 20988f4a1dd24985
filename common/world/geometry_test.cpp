#include "common/world/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nxtmap::world {
namespace {

constexpr double kTol = 1e-9;

std::vector<Obstacle> One(Shape shape, Material m = Material::kNormal) {
  return {Obstacle{std::move(shape), m}};
}

TEST(CastRayTest, SegmentHeadOn) {
  const auto s = One(Segment{{1.0, -1.0}, {1.0, 1.0}}, Material::kSmooth);
  const auto hit = CastRay(s, {0.3, 0.0}, 0.0, 2.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 0.7, kTol);
  EXPECT_NEAR(hit->point.x, 1.0, kTol);
  EXPECT_NEAR(hit->normal.x, -1.0, kTol);  // faces the origin
  EXPECT_NEAR(hit->normal.y, 0.0, kTol);
  EXPECT_EQ(hit->material, Material::kSmooth);
  EXPECT_NEAR(IncidenceAngle(0.0, *hit), 0.0, 1e-6);
  // From the other side the normal flips: both faces of a thin wall answer.
  const auto back = CastRay(s, {1.5, 0.0}, kPi, 2.0);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->range_m, 0.5, kTol);
  EXPECT_NEAR(back->normal.x, 1.0, kTol);
}

TEST(CastRayTest, RangeLimitAndMisses) {
  const auto s = One(Segment{{1.0, -1.0}, {1.0, 1.0}});
  EXPECT_FALSE(CastRay(s, {0.0, 0.0}, 0.0, 0.99).has_value());
  EXPECT_TRUE(CastRay(s, {0.0, 0.0}, 0.0, 1.01).has_value());
  EXPECT_FALSE(CastRay(s, {0.0, 0.0}, kPi, 5.0).has_value());           // behind
  EXPECT_FALSE(CastRay(s, {0.0, 0.0}, DegToRad(60), 1.5).has_value());  // passes the end
}

TEST(CastRayTest, IncidenceAt60Degrees) {
  const auto s = One(Segment{{1.0, -5.0}, {1.0, 5.0}});
  const double heading = DegToRad(60);
  const auto hit = CastRay(s, {0.0, 0.0}, heading, 5.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 1.0 / std::cos(heading), kTol);
  EXPECT_NEAR(IncidenceAngle(heading, *hit), heading, 1e-9);
}

TEST(CastRayTest, BoxCirclePolygon) {
  const auto box = One(Box{{1.0, -0.5}, 0.5, 1.0});
  auto hit = CastRay(box, {0.0, 0.0}, 0.0, 5.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 1.0, kTol);
  EXPECT_NEAR(hit->normal.x, -1.0, kTol);
  hit = CastRay(box, {1.25, 2.0}, -kPi / 2, 5.0);  // from above: the top face
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 1.5, kTol);
  EXPECT_NEAR(hit->normal.y, 1.0, kTol);

  const auto circle = One(Circle{{1.0, 0.0}, 0.25});
  hit = CastRay(circle, {0.0, 0.0}, 0.0, 5.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 0.75, kTol);
  EXPECT_NEAR(hit->normal.x, -1.0, kTol);
  // A ray passing 0.2 from the centre: enters at sqrt(1 - 0.04) - sqrt(0.0625 - 0.04).
  const double heading = std::asin(0.2);
  hit = CastRay(circle, {0.0, 0.0}, heading, 5.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, std::sqrt(0.96) - std::sqrt(0.0225), 1e-9);

  const auto tri = One(Polygon{{{1.0, -1.0}, {2.0, 0.0}, {1.0, 1.0}}});
  hit = CastRay(tri, {0.0, 0.0}, 0.0, 5.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 1.0, kTol);
  hit = CastRay(tri, {3.0, 0.0}, kPi, 5.0);  // the apex
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 1.0, kTol);
}

TEST(CastRayTest, NearestSurfaceWinsAndIsIdentified) {
  std::vector<Obstacle> s = {{Segment{{2.0, -1.0}, {2.0, 1.0}}, Material::kNormal},
                             {Circle{{1.0, 0.0}, 0.1}, Material::kSoft}};
  const auto hit = CastRay(s, {0.0, 0.0}, 0.0, 5.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range_m, 0.9, kTol);
  EXPECT_EQ(hit->surface, 1u);
  EXPECT_EQ(hit->material, Material::kSoft);
}

TEST(FreeTravelTest, DiscStopsAtAWallAtItsRadius) {
  const auto s = One(Segment{{1.0, -1.0}, {1.0, 1.0}});
  EXPECT_NEAR(FreeTravel(s, {0.0, 0.0}, {1.0, 0.0}, 2.0, 0.1), 0.9, 1e-8);
  EXPECT_DOUBLE_EQ(FreeTravel(s, {0.0, 0.0}, {1.0, 0.0}, 0.5, 0.1), 0.5);  // short of it
  EXPECT_DOUBLE_EQ(FreeTravel(s, {0.0, 0.0}, {-1.0, 0.0}, 2.0, 0.1), 2.0);  // away
  // At 45 degrees the centre travels 0.9 / cos 45.
  EXPECT_NEAR(FreeTravel(s, {0.0, 0.0}, {1.0, 1.0}, 2.0, 0.1), 0.9 * std::sqrt(2.0), 1e-8);
}

TEST(FreeTravelTest, InContactMovingInIsZeroAwayOrAlongIsFree) {
  const auto s = One(Segment{{1.0, -1.0}, {1.0, 1.0}});
  const Vec2 touching{0.9, 0.0};
  EXPECT_DOUBLE_EQ(FreeTravel(s, touching, {1.0, 0.0}, 0.5, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(FreeTravel(s, touching, {1.0, 1.0}, 0.5, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(FreeTravel(s, touching, {-1.0, 0.0}, 0.5, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(FreeTravel(s, touching, {0.0, 1.0}, 0.5, 0.1), 0.5);  // sliding along
}

TEST(FreeTravelTest, CornersAndCircles) {
  // A box corner at (1, 0.05): a disc of 0.1 moving along y = 0 meets it where
  // (x - 1)^2 + 0.05^2 = 0.1^2.
  const auto box = One(Box{{1.0, 0.05}, 0.5, 0.5});
  EXPECT_NEAR(FreeTravel(box, {0.0, 0.0}, {1.0, 0.0}, 2.0, 0.1),
              1.0 - std::sqrt(0.01 - 0.0025), 1e-8);
  // Passing 0.11 below the corner: free.
  EXPECT_DOUBLE_EQ(FreeTravel(box, {0.0, -0.06}, {1.0, 0.0}, 2.0, 0.1), 2.0);
  const auto can = One(Circle{{1.0, 0.0}, 0.033});
  EXPECT_NEAR(FreeTravel(can, {0.0, 0.0}, {1.0, 0.0}, 2.0, 0.08), 1.0 - 0.113, 1e-8);
}

TEST(DiscCollidesTest, OverlapInsideAndClear) {
  const auto box = One(Box{{1.0, 0.0}, 0.5, 0.5});
  EXPECT_TRUE(DiscCollides(box, {0.95, 0.25}, 0.1));   // overlaps the left face
  EXPECT_TRUE(DiscCollides(box, {1.25, 0.25}, 0.01));  // inside
  EXPECT_FALSE(DiscCollides(box, {0.85, 0.25}, 0.1));
  EXPECT_FALSE(DiscCollides(box, {0.9, 0.25}, 0.1));   // touching does not count
}

TEST(ScoringGeometryTest, InsideAndDistance) {
  World w;
  w.width_m = 2.0;
  w.height_m = 1.0;
  w.obstacles = {{Box{{0.5, 0.25}, 0.5, 0.5}, Material::kNormal},
                 {Circle{{1.5, 0.5}, 0.1}, Material::kNormal},
                 {Segment{{0.1, 0.1}, {0.1, 0.4}}, Material::kNormal}};
  EXPECT_TRUE(PointInsideObstacle(w, {0.75, 0.5}));
  EXPECT_TRUE(PointInsideObstacle(w, {1.55, 0.5}));
  EXPECT_FALSE(PointInsideObstacle(w, {0.1, 0.2}));  // a segment has no inside
  EXPECT_FALSE(PointInsideObstacle(w, {1.2, 0.5}));
  EXPECT_NEAR(DistanceToNearestSurface(w, {0.75, 0.5}), 0.25, kTol);  // the box's faces
  EXPECT_NEAR(DistanceToNearestSurface(w, {1.3, 0.5}), 0.1, kTol);    // the circle
  EXPECT_NEAR(DistanceToNearestSurface(w, {1.9, 0.5}), 0.1, kTol);    // the right wall
}

}  // namespace
}  // namespace nxtmap::world
