// The simulated sonar against hand-computed geometry: the seed model's exact cone (the
// NXT model's statistics are nxt_sonar_model_test.cpp's), and SimSonar on the body.
#include "robot-client/sim/sim_sonar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/fake_clock.h"
#include "common/world/arenas.h"

namespace nxtmap::sim {
namespace {

// A sensor at (1, 1) looking along +x, in an open world.
const Pose2 kSensor = MakePose(1.0, 1.0, 0.0);

world::World With(std::vector<world::Obstacle> obstacles) {
  world::World w;
  w.name = "sonar";
  w.width_m = 3.0;
  w.height_m = 3.0;
  w.walls = false;
  w.start = kSensor;
  w.obstacles = std::move(obstacles);
  return w;
}

// The seed model's geometry alone: no noise, no spurious readings, no quantisation.
SimSonarOptions Exact() {
  SimSonarOptions o = SeedSonarOptions();
  o.noise_sigma_m = 0.0;
  o.spurious_probability = 0.0;
  o.resolution_m = 0.0;
  return o;
}

// A long straight wall whose nearest point to the sensor is `distance` away in the
// direction `normal_deg` (world frame, degrees): its normal makes that angle with the axis.
world::Obstacle WallAt(double distance, double normal_deg, world::Material m = world::Material::kNormal) {
  const double a = DegToRad(normal_deg);
  const Vec2 foot{1.0 + distance * std::cos(a), 1.0 + distance * std::sin(a)};
  const Vec2 along{-std::sin(a), std::cos(a)};
  return {world::Segment{foot - 2.0 * along, foot + 2.0 * along}, m};
}

std::optional<double> PingOnce(const world::World& w, const SimSonarOptions& o, std::uint64_t seed = 1) {
  Rng rng(seed);
  return SimulatePing(w, kSensor, o, rng);
}

TEST(SimSonarTest, WallStraightAheadAt30cm) {
  const world::World w = With({WallAt(0.3, 0.0)});
  const auto r = PingOnce(w, Exact());
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.3, 1e-9);
}

TEST(SimSonarTest, WallAheadWithNoiseStaysWithinTheErrorMargin) {
  const world::World w = With({WallAt(0.3, 0.0)});
  SimSonarOptions o = SeedSonarOptions();  // sigma 2 cm clipped to 5 cm, 1 cm steps
  o.spurious_probability = 0.0;
  Rng rng(3);
  double sum = 0.0, sum2 = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const auto r = SimulatePing(w, kSensor, o, rng);
    ASSERT_TRUE(r.has_value());
    EXPECT_LE(std::abs(*r - 0.3), 0.05 + 1e-9);
    EXPECT_NEAR(*r * 100.0, std::round(*r * 100.0), 1e-6);  // whole centimetres
    sum += *r;
    sum2 += *r * *r;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.3, 0.002);
  EXPECT_GT(sd, 0.017);
  EXPECT_LT(sd, 0.023);
}

// A side wall parallel to the axis, 0.1 m to the left: the rays meet it nearest at the
// edge of the cone, at 0.1 / sin(20 degrees) = 0.2924 m.
TEST(SimSonarTest, WallAtTheEdgeOfTheCone) {
  const world::World w = With({{world::Segment{{1.0, 1.1}, {2.5, 1.1}}, world::Material::kNormal}});
  const auto r = PingOnce(w, Exact());
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.1 / std::sin(DegToRad(20.0)), 1e-9);
  // With a 10 degree cone the nearest ray meets it at 0.1 / sin(10) = 0.576 m: out of range.
  SimSonarOptions narrow = Exact();
  narrow.half_angle_rad = DegToRad(10.0);
  narrow.rays = 21;
  EXPECT_FALSE(PingOnce(w, narrow).has_value());
}

TEST(SimSonarTest, ObstacleJustOutsideTheConeIsNotSeen) {
  // A can 0.3 m away at 25 degrees off the axis: its edge is at 25 - asin(0.03/0.3) =
  // 19.3 degrees, inside; at 30 degrees, 24.3 degrees: outside.
  auto can_at = [](double deg) {
    const double a = DegToRad(deg);
    return world::Obstacle{world::Circle{{1.0 + 0.3 * std::cos(a), 1.0 + 0.3 * std::sin(a)}, 0.03},
                    world::Material::kNormal};
  };
  const auto seen = PingOnce(With({can_at(25.0)}), Exact());
  ASSERT_TRUE(seen.has_value());
  EXPECT_GT(*seen, 0.27);
  EXPECT_LT(*seen, 0.3);
  EXPECT_FALSE(PingOnce(With({can_at(30.0)}), Exact()).has_value());
}

TEST(SimSonarTest, WallBeyondRangeGivesNoEcho) {
  EXPECT_FALSE(PingOnce(With({WallAt(0.6, 0.0)}), Exact()).has_value());
  EXPECT_FALSE(PingOnce(With({WallAt(0.51, 0.0)}), Exact()).has_value());
  const auto inside = PingOnce(With({WallAt(0.49, 0.0)}), Exact());
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(*inside, 0.49, 1e-9);
  EXPECT_FALSE(PingOnce(With({}), Exact()).has_value());
}

// A wall crossing the axis 0.3 m ahead with its normal at 60 degrees to the axis: the
// perpendicular distance is 0.3 cos 60 = 0.15 m and the least steep ray, at the cone's
// edge, meets it at 40 degrees incidence, 0.15 / cos 40 = 0.1958 m away.
TEST(SimSonarTest, SmoothWallAt60DegreesGivesNoEchoWhileANormalOneAnswers) {
  const auto normal = PingOnce(With({WallAt(0.15, 60.0)}), Exact());
  ASSERT_TRUE(normal.has_value());
  EXPECT_NEAR(*normal, 0.15 / std::cos(DegToRad(40.0)), 1e-9);
  EXPECT_FALSE(PingOnce(With({WallAt(0.15, 60.0, world::Material::kSmooth)}), Exact()).has_value());
  // Near normal incidence a smooth wall answers: normal at 10 degrees, the ray at 10
  // degrees meets it head on.
  const auto smooth_ahead = PingOnce(With({WallAt(0.3 * std::cos(DegToRad(10.0)), 10.0,
                                                  world::Material::kSmooth)}),
                                     Exact());
  ASSERT_TRUE(smooth_ahead.has_value());
  EXPECT_NEAR(*smooth_ahead, 0.3 * std::cos(DegToRad(10.0)), 1e-9);
}

TEST(SimSonarTest, SmoothSurfaceLetsTheNextSurfaceAnswer) {
  // A steep smooth board in front, a normal wall 0.45 m ahead behind it and to its side:
  // the rays that miss the board find the wall.
  const world::Obstacle board{world::Segment{{1.2, 0.98}, {1.3, 1.15}}, world::Material::kSmooth};
  const auto r = PingOnce(With({board, WallAt(0.45, 0.0)}), Exact());
  ASSERT_TRUE(r.has_value());
  EXPECT_GE(*r, 0.45 - 1e-9);
  EXPECT_LE(*r, 0.45 / std::cos(DegToRad(20.0)) + 1e-9);
}

TEST(SimSonarTest, NearestSurfaceInTheConeWins) {
  const world::World w = With({WallAt(0.45, 0.0), {world::Circle{{1.3, 1.08}, 0.02}, world::Material::kNormal}});
  const auto r = PingOnce(w, Exact());
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, std::hypot(0.3, 0.08) - 0.02, 0.002);  // the can, not the wall
}

TEST(SimSonarTest, NearestPointIsExactBetweenTheEvenRays) {
  // Only three even rays (-20, 0, 20 degrees), a can 0.3 m away at 10 degrees: the ray
  // toward its centre finds its nearest point, 0.3 - 0.03.
  SimSonarOptions o = Exact();
  o.rays = 3;
  const double a = DegToRad(10.0);
  const world::World w = With({{world::Circle{{1.0 + 0.3 * std::cos(a), 1.0 + 0.3 * std::sin(a)}, 0.03},
                         world::Material::kNormal}});
  const auto r = PingOnce(w, o);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 0.27, 1e-9);
  // A short board's corner at 0.35 m, 12 degrees: its vertex is the nearest point.
  const double b = DegToRad(12.0);
  const Vec2 corner{1.0 + 0.35 * std::cos(b), 1.0 + 0.35 * std::sin(b)};
  const world::World board = With({{world::Segment{corner, corner + Vec2{0.1, 0.2}}, world::Material::kNormal}});
  const auto rb = PingOnce(board, o);
  ASSERT_TRUE(rb.has_value());
  EXPECT_NEAR(*rb, 0.35, 1e-9);
}

TEST(SimSonarTest, SoftSurfacesOftenGiveNoEcho) {
  const world::World w = With({WallAt(0.3, 0.0, world::Material::kSoft)});
  SimSonarOptions o = Exact();
  Rng rng(8);
  int echoes = 0;
  for (int i = 0; i < 2000; ++i) {
    if (SimulatePing(w, kSensor, o, rng)) ++echoes;
  }
  EXPECT_NEAR(echoes / 2000.0, o.soft_echo_probability, 0.04);
}

TEST(SimSonarTest, RareSpuriousReadings) {
  const world::World w = With({WallAt(0.3, 0.0)});
  SimSonarOptions o = Exact();
  o.spurious_probability = 0.02;
  Rng rng(9);
  int off = 0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const auto r = SimulatePing(w, kSensor, o, rng);
    ASSERT_TRUE(r.has_value());
    EXPECT_LE(*r, o.max_range_m);
    if (std::abs(*r - 0.3) > 0.01) ++off;
  }
  // 2 % spurious, of which 96 % land more than 1 cm from the wall.
  EXPECT_NEAR(static_cast<double>(off) / n, 0.02 * 0.96, 0.006);
}

TEST(SimSonarTest, SameSeedSameReadings) {
  const auto w = world::BuiltInArena("cluttered");
  ASSERT_TRUE(w.ok());
  Rng a(42), b(42);
  for (int i = 0; i < 200; ++i) {
    const Pose2 p = MakePose(0.8, 0.8, DegToRad(15.0 * i));
    EXPECT_EQ(SimulatePing(*w, p, {}, a), SimulatePing(*w, p, {}, b));
  }
}

TEST(SimSonarTest, RangeSensorOnTheSimulatedBody) {
  const world::World w = With({WallAt(0.3, 0.0)});
  Rng rng(2);
  SimRobot robot(w, {}, rng);
  FakeClock clock;
  SimSonar sonar(robot, Exact(), rng, Pose2{}, &clock, 0.03);
  auto r = sonar.Ping();
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->has_value());
  EXPECT_NEAR(**r, 0.3, 1e-9);
  EXPECT_NEAR(ToSeconds(clock.Now() - TimePoint{}), 0.03, 1e-9);  // a ping takes robot time
  // A sensor mounted 5 cm ahead of the centre reads 5 cm less.
  SimSonar front(robot, Exact(), rng, MakePose(0.05, 0.0, 0.0));
  r = front.Ping();
  ASSERT_TRUE(r.ok() && r->has_value());
  EXPECT_NEAR(**r, 0.25, 1e-9);
  // Facing away from the wall: nothing.
  robot.SetTruePose(MakePose(1.0, 1.0, kPi));
  r = sonar.Ping();
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->has_value());
}

TEST(SimSonarTest, TheDefaultNxtSensorAnswersEveryEchoOfAPing) {
  // A can 0.3 m ahead and the wall 0.5 m ahead: two echoes, nearest first.
  const world::World w = With({WallAt(0.5, 0.0), {world::Circle{{1.33, 1.0}, 0.03}, world::Material::kNormal}});
  Rng rng(6);
  SimRobot robot(w, {}, rng);
  SimSonarOptions o;
  o.spurious_probability = 0.0;
  SimSonar sonar(robot, o, rng);
  for (int i = 0; i < 20; ++i) {
    auto echoes = sonar.PingEchoes();
    ASSERT_TRUE(echoes.ok());
    ASSERT_EQ(echoes->size(), 2u);
    EXPECT_NEAR((*echoes)[0], 0.976 * 0.30 + 0.019, 0.036);
    EXPECT_NEAR((*echoes)[1], 0.976 * 0.5 + 0.019, 0.036);
  }
  // Ping(), the first echo alone, makes the same draws.
  Rng a(9), b(9);
  SimRobot ra(w, {}, a), rb(w, {}, b);
  SimSonar sa(ra, o, a), sb(rb, o, b);
  EXPECT_EQ(*sa.Ping(), std::optional<double>(sb.PingEchoes()->front()));
}

}  // namespace
}  // namespace nxtmap::sim
