#include "server/app/robot/odometry_recorder.h"

#include <gtest/gtest.h>

#include "common/angle.h"

namespace nxtmap::app {
namespace {

// A robot whose odometry is exact and which SetPose re-anchors, like the real one.
class FakeRobot final : public Robot {
 public:
  Result<RobotMoveResult> MoveTo(const Pose2& target) override {
    odom_ = target;
    return RobotMoveResult{MoveOutcome::kArrived, odom_};
  }
  Result<Pose2> GetPose() override { return odom_; }
  Status SetPose(const Pose2& pose) override {
    odom_ = pose;
    return {};
  }
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override {
    std::vector<SonarReading> out;
    for (int i = 0; i < spec.count; ++i) {
      out.push_back({0.0, 0.3, MakePose(odom_.x, odom_.y, odom_.theta + i * spec.step_rad)});
    }
    odom_ = out.back().odom_pose;
    return out;
  }

 private:
  Pose2 odom_;
};

TEST(OdometryRecorderTest, ChainsOdometryAcrossResynchronisations) {
  FakeRobot inner;
  const GridGeometry geometry = GridGeometry::Centred({0.0, 0.0}, GridOptions{0.02, 2.0, 2.0});
  int sweeps_seen = 0;
  OdometryRecorder r(inner, geometry, SonarOptions{},
                     [&](int index, const std::vector<SonarReading>& readings) {
                       EXPECT_EQ(index, sweeps_seen++);
                       EXPECT_EQ(readings.size(), 4u);
                     });
  ASSERT_TRUE(r.SetPose({0.0, 0.0, 0.0}).ok());
  ASSERT_TRUE(r.MoveTo({0.3, 0.0, 0.0}).ok());
  EXPECT_NEAR(r.dead_reckoned().x, 0.3, 1e-12);
  // The session re-synchronises the robot to a corrected pose: odometry alone ignores it.
  ASSERT_TRUE(r.SetPose({0.25, 0.05, 0.1}).ok());
  EXPECT_NEAR(r.dead_reckoned().x, 0.3, 1e-12);
  // A move of 0.3 m along the new frame's heading 0.1 is a move of 0.3 m straight on for
  // odometry alone too (its heading was 0 there).
  ASSERT_TRUE(r.MoveTo({0.25 + 0.3 * std::cos(0.1), 0.05 + 0.3 * std::sin(0.1), 0.1}).ok());
  EXPECT_NEAR(r.dead_reckoned().x, 0.6, 1e-9);
  EXPECT_NEAR(r.dead_reckoned().y, 0.0, 1e-9);
  EXPECT_NEAR(r.dead_reckoned().theta, 0.0, 1e-9);
  ASSERT_TRUE(r.Sweep({4, DegToRad(90)}).ok());
  EXPECT_EQ(r.sweeps(), 1);
  EXPECT_EQ(sweeps_seen, 1);
  // The readings went into the odometry-only map ahead of the odometry-only pose (0.6, 0):
  // 0.3 m east is a surface, 0.15 m east free space.
  const OccupancyGrid& map = r.odometry_map();
  EXPECT_GT(map.Probability(geometry.WorldToCell({0.9, 0.0})), 0.5);
  EXPECT_LT(map.Probability(geometry.WorldToCell({0.75, 0.0})), 0.5);
  EXPECT_DOUBLE_EQ(map.Probability(geometry.WorldToCell({-0.9, -0.9})), 0.5);
}

}  // namespace
}  // namespace nxtmap::app
