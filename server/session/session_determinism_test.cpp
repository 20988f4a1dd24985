// Determinism: the same seed gives bit-identical maps, with one mapping thread or more;
// another seed gives other maps.

#include "server/session/session.h"

#include <gtest/gtest.h>

#include <memory>
#include <tuple>

#include "server/session/scripted_robot.h"
#include "server/session/testing/session_fixtures.h"

namespace nxtmap {
namespace {

using testing::RoomWithWallEastOfCentre;
using testing::ScriptedRobot;
using testing::TestOptions;

void ExpectSameMaps(const ParticleSet& a, const ParticleSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pose, b[i].pose);
    EXPECT_EQ(a[i].weight, b[i].weight);
    const GridGeometry& g = a[i].grid.geometry();
    for (int y = 0; y < g.height(); ++y) {
      for (int x = 0; x < g.width(); ++x) {
        const double la = a[i].grid.LogOdds({x, y});
        const double lb = b[i].grid.LogOdds({x, y});
        ASSERT_EQ(la, lb) << "map " << i << " cell " << x << "," << y;
      }
    }
  }
}

TEST(SessionTest, SameSeedGivesBitIdenticalMaps) {
  auto run = [](std::uint64_t seed, int threads) {
    SessionOptions options = TestOptions();
    options.mapping.thread_count = threads;
    auto robot = std::make_unique<ScriptedRobot>(RoomWithWallEastOfCentre(), MakePose(0.0, 0.0, 0.0));
    auto rng = std::make_unique<Rng>(seed);
    auto session = std::make_unique<Session>(options, *robot, *rng);
    session->Run(1000);
    EXPECT_TRUE(session->IsFinished());
    return std::make_tuple(std::move(robot), std::move(rng), std::move(session));
  };
  const auto [robot_a, rng_a, a] = run(42, 1);
  const auto [robot_b, rng_b, b] = run(42, 1);
  const auto [robot_c, rng_c, c] = run(42, 2);
  ExpectSameMaps(a->maps(), b->maps());
  ExpectSameMaps(a->maps(), c->maps());
  EXPECT_EQ(a->snapshot()->estimated_path, b->snapshot()->estimated_path);
  ASSERT_EQ(robot_a->requests().size(), robot_b->requests().size());
  for (std::size_t i = 0; i < robot_a->requests().size(); ++i) {
    EXPECT_EQ(robot_a->requests()[i].pose, robot_b->requests()[i].pose);
  }
  // A different seed gives different maps (the motion noise differs).
  const auto [robot_d, rng_d, d] = run(43, 1);
  bool any_pose_differs = false;
  for (std::size_t i = 0; i < a->maps().size(); ++i) {
    any_pose_differs |= !(a->maps()[i].pose == d->maps()[i].pose);
  }
  EXPECT_TRUE(any_pose_differs);
}

}  // namespace
}  // namespace nxtmap
