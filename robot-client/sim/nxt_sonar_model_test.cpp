// The NXT sonar model against the figures it is built on (robot-client/sim/README.md):
// statistics over many pings with fixed seeds.
#include "robot-client/sim/nxt_sonar_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/world/arenas.h"
#include "robot-client/sim/sim_sonar.h"

namespace nxtmap::sim {
namespace {

const Pose2 kSensor = MakePose(3.0, 3.0, 0.0);

// A board `distance` ahead whose normal makes `normal_deg` with the axis, `length` long.
world::Obstacle Board(double distance, double normal_deg = 0.0, double length = 4.0,
                      world::Material m = world::Material::kNormal) {
  const double a = DegToRad(normal_deg);
  const Vec2 foot{3.0 + distance * std::cos(a), 3.0 + distance * std::sin(a)};
  const Vec2 along{-std::sin(a), std::cos(a)};
  return {world::Segment{foot - 0.5 * length * along, foot + 0.5 * length * along}, m};
}
world::Obstacle Can(double distance, double bearing_deg, double radius = 0.033) {
  const double a = DegToRad(bearing_deg);
  return {world::Circle{{3.0 + distance * std::cos(a), 3.0 + distance * std::sin(a)}, radius},
          world::Material::kNormal};
}

SimSonarOptions NoFalseEchoes() {
  SimSonarOptions o;
  o.spurious_probability = 0.0;
  return o;
}

struct Stats {
  int pings = 0;
  int answered = 0;     // at least one echo
  double sum_error = 0.0, sum_sq_error = 0.0;  // first echo minus `truth`
  int multi = 0;        // more than one echo
};

Stats Ping(const std::vector<world::Obstacle>& surfaces, const SimSonarOptions& o, int n,
           std::uint64_t seed, double truth = 0.0, const Pose2& sensor = kSensor) {
  Rng rng(seed);
  Stats s;
  for (int i = 0; i < n; ++i) {
    const std::vector<double> e = SimulateNxtPing(surfaces, sensor, o, rng);
    ++s.pings;
    if (e.empty()) continue;
    ++s.answered;
    s.multi += e.size() > 1 ? 1 : 0;
    s.sum_error += e.front() - truth;
    s.sum_sq_error += (e.front() - truth) * (e.front() - truth);
  }
  return s;
}
double Rate(const Stats& s) { return static_cast<double>(s.answered) / s.pings; }

TEST(NxtSonarModelTest, BiasAndNoiseMatchTheCharacterisationOver8To64cm) {
  // The characterisation: a wood block head on, 2-64 cm in 1 cm steps, RMS error 1.66 cm,
  // fit 0.9757 x + 1.88 cm. Here 8-64 cm (the sensor's good range), 200 pings a step.
  const SimSonarOptions o = NoFalseEchoes();
  double sq = 0.0;
  int n = 0;
  for (int cm = 8; cm <= 64; ++cm) {
    const double truth = cm * 0.01;
    const Stats s = Ping({Board(truth, 0.0, 0.3)}, o, 200, 100 + cm, truth);
    ASSERT_EQ(s.answered, s.pings) << cm;  // a large target head on always answers
    EXPECT_NEAR(s.sum_error / s.answered, BiasedRange(truth, o) - truth, 0.003) << cm;
    sq += s.sum_sq_error;
    n += s.answered;
  }
  EXPECT_NEAR(std::sqrt(sq / n), 0.017, 0.002);
}

TEST(NxtSonarModelTest, ReadsWholeCentimetresUpTo254) {
  const auto w = world::BuiltInArena("cluttered");
  ASSERT_TRUE(w.ok());
  const auto surfaces = world::Surfaces(*w);
  const std::vector<world::Obstacle> hall = {Board(2.45)};
  Rng rng(4);
  for (int i = 0; i < 500; ++i) {
    for (const auto* s : {&surfaces, &hall}) {
      for (double e : SimulateNxtPing(*s, i % 2 ? kSensor : MakePose(0.8, 0.8, 0.3 * i), {}, rng)) {
        EXPECT_NEAR(e * 100.0, std::round(e * 100.0), 1e-9);
        EXPECT_LE(e, 2.54 + 1e-9);
        EXPECT_GE(e, 0.01);
      }
    }
  }
}

TEST(NxtSonarModelTest, AWallAnswersReliablyTo160cmAndLessOftenBeyond) {
  const SimSonarOptions o = NoFalseEchoes();
  EXPECT_EQ(Rate(Ping({Board(0.5)}, o, 500, 1)), 1.0);
  EXPECT_EQ(Rate(Ping({Board(1.0)}, o, 500, 2)), 1.0);
  EXPECT_GT(Rate(Ping({Board(1.55)}, o, 500, 3)), 0.97);
  const double at_2m = Rate(Ping({Board(2.0)}, o, 1000, 4));  // "often" within two metres
  EXPECT_GT(at_2m, 0.4);
  EXPECT_LT(at_2m, 0.75);
  EXPECT_LT(Rate(Ping({Board(2.45)}, o, 1000, 5)), 0.15);
  EXPECT_EQ(Rate(Ping({Board(2.6)}, o, 500, 6)), 0.0);  // past 254 cm: always 255
}

TEST(NxtSonarModelTest, SmallTargetsHaveAShorterRangeAndANarrowerCone) {
  const SimSonarOptions o = NoFalseEchoes();
  // Head on at 1.2 m a wall always answers, a can (6.6 cm across) never; the can answers
  // every ping to 60 cm and only sometimes at 91 cm (a user's can: reliable within 30-61 cm,
  // not at 91 cm).
  EXPECT_EQ(Rate(Ping({Board(1.2)}, o, 500, 7)), 1.0);
  EXPECT_EQ(Rate(Ping({Can(1.2, 0.0)}, o, 1000, 8)), 0.0);
  EXPECT_EQ(Rate(Ping({Can(0.6, 0.0)}, o, 500, 9)), 1.0);
  const double can_at_91cm = Rate(Ping({Can(0.91, 0.0)}, o, 1000, 24));
  EXPECT_GT(can_at_91cm, 0.3);
  EXPECT_LT(can_at_91cm, 0.8);
  // 12 degrees off the axis at 0.5 m: a large board's end answers, a can does not.
  const double a = DegToRad(12.0);
  const world::Obstacle board_end{
      world::Segment{{3.0 + 0.5 * std::cos(a), 3.0 + 0.5 * std::sin(a)}, {3.4, 3.6}},
      world::Material::kNormal};
  EXPECT_GT(Rate(Ping({board_end}, o, 500, 10)), 0.2);
  EXPECT_EQ(Rate(Ping({Can(0.5, 12.0 + RadToDeg(std::asin(0.033 / 0.5)))}, o, 500, 11)), 0.0);
}

TEST(NxtSonarModelTest, ObliqueIncidenceLowersTheEchoRate) {
  const SimSonarOptions o = NoFalseEchoes();
  // A wall whose normal is 70 degrees off the axis: its least steep ray, at the cone's
  // edge, meets it at 55 degrees.
  const double oblique = Rate(Ping({Board(0.3, 70.0)}, o, 1000, 12));
  EXPECT_GT(oblique, 0.3);
  EXPECT_LT(oblique, 0.7);
  EXPECT_LT(Rate(Ping({Board(0.3, 88.0)}, o, 1000, 13)), 0.1);
  // A smooth one reflects the sound away beyond 25 degrees (the seed's rule, kept).
  EXPECT_EQ(Rate(Ping({Board(0.3, 50.0, 4.0, world::Material::kSmooth)}, o, 500, 14)), 0.0);
  EXPECT_EQ(Rate(Ping({Board(0.3, 10.0, 4.0, world::Material::kSmooth)}, o, 500, 15)), 1.0);
}

TEST(NxtSonarModelTest, SoftTargetsAnswerLessOften) {
  const SimSonarOptions o = NoFalseEchoes();
  const double soft = Rate(Ping({Board(0.5, 0.0, 4.0, world::Material::kSoft)}, o, 2000, 16));
  EXPECT_NEAR(soft, o.soft_echo_probability, 0.04);
  // At 1.5 m a soft wall rarely answers (its range is that of a smaller target).
  EXPECT_LT(Rate(Ping({Board(1.5, 0.0, 4.0, world::Material::kSoft)}, o, 1000, 17)), 0.2);
}

TEST(NxtSonarModelTest, NearerThanTheMinimumRangeGivesNoEchoOrAnOddReading) {
  const SimSonarOptions o = NoFalseEchoes();
  Rng rng(18);
  int none = 0, right = 0, odd = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto e = SimulateNxtPing({Board(0.04)}, kSensor, o, rng);
    if (e.empty()) {
      ++none;
    } else if (std::abs(e.front() - BiasedRange(0.04, o)) <= o.max_error_m + 0.005) {
      ++right;
    } else {
      ++odd;
    }
  }
  EXPECT_NEAR(none / double(n), 0.4, 0.03);
  EXPECT_NEAR(right / double(n), 0.2 + 0.4 * (0.03 / 0.93), 0.03);  // odd ones can land right
  EXPECT_NEAR(odd / double(n), 0.4 * (0.90 / 0.93), 0.03);
}

TEST(NxtSonarModelTest, FalseEchoesAppearAtTheirRate) {
  SimSonarOptions o;
  o.spurious_probability = 0.05;
  const Stats s = Ping({}, o, 5000, 19);  // nothing in range
  EXPECT_NEAR(Rate(s), 0.05, 0.01);
  // In front of a wall a false echo nearer than it becomes the first echo.
  const Stats wall = Ping({Board(1.0)}, o, 5000, 20);
  EXPECT_EQ(wall.answered, wall.pings);
  EXPECT_NEAR(wall.multi / double(wall.pings), 0.05 * (2.54 - 0.07 - 0.1) / 2.47, 0.012);
}

TEST(NxtSonarModelTest, SeveralEchoesNearestFirstUpToTheMaximum) {
  const SimSonarOptions o = NoFalseEchoes();
  const std::vector<world::Obstacle> can_before_wall = {Can(0.5, 0.0, 0.05), Board(1.0)};
  Rng rng(21);
  int two = 0;
  for (int i = 0; i < 500; ++i) {
    const auto e = SimulateNxtPing(can_before_wall, kSensor, o, rng);
    ASSERT_FALSE(e.empty());
    EXPECT_NEAR(e.front(), BiasedRange(0.45, o), 0.036);
    if (e.size() == 2) {
      ++two;
      EXPECT_NEAR(e[1], BiasedRange(1.0, o), 0.036);
    }
  }
  EXPECT_EQ(two, 500);
  SimSonarOptions one = o;
  one.max_echoes = 1;
  EXPECT_EQ(Ping(can_before_wall, one, 200, 22).multi, 0);
  // Ten boards side by side, stepped in range: never more than eight echoes, ascending.
  std::vector<world::Obstacle> steps;
  for (int k = 0; k < 10; ++k) {
    const double y = 3.0 - 0.25 + 0.05 * k;
    steps.push_back({world::Segment{{3.3 + 0.1 * k, y}, {3.3 + 0.1 * k, y + 0.05}},
                     world::Material::kNormal});
  }
  SimSonarOptions wide = o;
  wide.large_target_m = 0.05;
  wide.half_angle_rad = DegToRad(30.0);
  Rng rng2(23);
  std::size_t most = 0;
  for (int i = 0; i < 200; ++i) {
    const auto e = SimulateNxtPing(steps, kSensor, wide, rng2);
    for (std::size_t j = 1; j < e.size(); ++j) EXPECT_GE(e[j] - e[j - 1], o.min_echo_separation_m);
    most = std::max(most, e.size());
  }
  EXPECT_EQ(most, 8u);
}

TEST(NxtSonarModelTest, TargetStrengthAndRayProbabilityTable) {
  const SimSonarOptions o;
  EXPECT_EQ(TargetExtent(Can(1.0, 0.0, 0.05)), 0.1);
  EXPECT_NEAR(TargetExtent(Board(1.0, 0.0, 0.4)), 0.4, 1e-12);
  EXPECT_EQ(TargetExtent({world::Box{{0, 0}, 0.1, 0.2}, world::Material::kNormal}), 0.2);
  EXPECT_EQ(TargetExtent({world::Polygon{{{0, 0}, {0.3, 0.1}, {0.1, 0.25}}}, world::Material::kNormal}),
            0.3);
  EXPECT_EQ(TargetStrength(1.0, world::Material::kNormal, o), 1.0);
  EXPECT_NEAR(TargetStrength(0.15, world::Material::kNormal, o), 0.5, 1e-12);
  EXPECT_EQ(TargetStrength(0.01, world::Material::kNormal, o), kMinSizeStrength);
  EXPECT_NEAR(TargetStrength(1.0, world::Material::kSoft, o), 0.5, 1e-12);
  auto ray = [](double offset_deg, double incidence_deg, double range_m) {
    ConeRayHit r;
    r.offset_rad = DegToRad(offset_deg);
    r.incidence_rad = DegToRad(incidence_deg);
    r.hit.range_m = range_m;
    return r;
  };
  EXPECT_EQ(RayAnswerProbability(ray(0, 0, 1.0), 1.0, o), 1.0);
  EXPECT_NEAR(RayAnswerProbability(ray(12, 0, 1.0), 1.0, o), 0.5, 1e-9);   // cone 9-15 deg
  EXPECT_NEAR(RayAnswerProbability(ray(0, 55, 1.0), 1.0, o), 0.5, 1e-9);   // 30-80 deg
  EXPECT_NEAR(RayAnswerProbability(ray(0, 0, 2.07), 1.0, o), 0.5, 1e-9);   // 1.6-2.54 m
  EXPECT_NEAR(RayAnswerProbability(ray(8, 0, 1.0), 0.5, o), 2.5 / 4.2, 1e-9);  // cone 10.5 deg
  EXPECT_EQ(RayAnswerProbability(ray(11, 0, 1.0), 0.5, o), 0.0);
  EXPECT_NEAR(RayAnswerProbability(ray(0, 0, 1.3), 0.5, o), (1.651 - 1.3) / (1.651 - 1.04), 1e-9);
}

TEST(NxtSonarModelTest, TheDefaultModelAndSameSeedSameEchoes) {
  EXPECT_EQ(SimSonarOptions{}.model, SonarModel::kNxt);
  const auto w = world::BuiltInArena("cluttered");
  ASSERT_TRUE(w.ok());
  const auto surfaces = world::Surfaces(*w);
  Rng a(42), b(42);
  for (int i = 0; i < 200; ++i) {
    const Pose2 p = MakePose(0.8, 0.8, DegToRad(15.0 * i));
    EXPECT_EQ(SimulateEchoes(surfaces, p, {}, a), SimulateNxtPing(surfaces, p, {}, b));
  }
}

}  // namespace
}  // namespace nxtmap::sim
