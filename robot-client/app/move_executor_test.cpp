#include "robot-client/app/move_executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "common/angle.h"
#include "common/fake_clock.h"
#include "robot-client/app/fake_hardware.h"

namespace nxtmap::robot {
namespace {

using testing::FakeDrive;
using testing::FakeRoomSonar;

// Steps the move to its end (bounded, so a move that never ends fails the test).
protocol::MoveResult RunMove(MoveExecutor& move) {
  for (int i = 0; i < 100000 && move.active(); ++i) {
    Result<bool> moving = move.Step();
    EXPECT_TRUE(moving.ok());
    if (!moving.ok()) break;
  }
  EXPECT_FALSE(move.active());
  EXPECT_TRUE(move.result().has_value());
  return move.result().value_or(protocol::MoveResult{});
}

TEST(TurnToFaceTest, FacesTheTargetOrStaysWhenAlreadyThere) {
  EXPECT_NEAR(TurnToFace({0, 0, 0}, {0, 1, 0}, 0.002), kPi / 2, 1e-12);
  EXPECT_NEAR(TurnToFace({0, 0, kPi / 2}, {1, 0, 0}, 0.002), -kPi / 2, 1e-12);
  EXPECT_NEAR(TurnToFace({1, 1, 3.0}, {0, 1, 0}, 0.002), kPi - 3.0, 1e-12);
  EXPECT_EQ(TurnToFace({1, 1, 0.3}, {1.001, 1, 0}, 0.002), 0.0);
}

TEST(MoveExecutorTest, RotateTranslateRotateArrivesAtTheTarget) {
  FakeDrive drive({0.8, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveExecutor move(drive, sonar, MoveOptions{});
  ASSERT_TRUE(move.Start({0.8, 1.1, kPi}).ok());
  const protocol::MoveResult result = RunMove(move);
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kArrived);
  EXPECT_NEAR(result.odom_pose.x, 0.8, 1e-9);
  EXPECT_NEAR(result.odom_pose.y, 1.1, 1e-9);
  EXPECT_NEAR(std::abs(result.odom_pose.theta), kPi, 1e-9);
  EXPECT_EQ(drive.rotations(), 2);
  EXPECT_EQ(drive.travels(), 1);
  EXPECT_GT(sonar.pings(), 20);  // polled while travelling
}

TEST(MoveExecutorTest, StopsShortOfAWallAndReportsBlocked) {
  FakeDrive drive({0.8, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveOptions options;
  options.stop_distance_m = 0.15;
  MoveExecutor move(drive, sonar, options);
  ASSERT_TRUE(move.Start({1.7, 0.8, 0.0}).ok());  // beyond the wall at x = 1.6
  const protocol::MoveResult result = RunMove(move);
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kBlocked);
  // Two close pings at 1 cm per update: stopped within 2 cm inside the stop distance.
  EXPECT_GT(result.odom_pose.x, 1.6 - 0.15);
  EXPECT_LT(result.odom_pose.x, 1.6 - 0.15 + 0.02 + 1e-9);
  EXPECT_FALSE(drive.moving());
  EXPECT_GE(drive.stops(), 1);
}

TEST(MoveExecutorTest, BlockedAtOnceWhenTheObstacleIsAlreadyTooClose) {
  FakeDrive drive({1.5, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveOptions options;
  options.stop_distance_m = 0.15;
  options.blocked_pings = 1;
  MoveExecutor move(drive, sonar, options);
  ASSERT_TRUE(move.Start({1.55, 0.8, 0.0}).ok());
  EXPECT_FALSE(move.active());
  ASSERT_TRUE(move.result().has_value());
  EXPECT_EQ(move.result()->outcome, protocol::MoveOutcome::kBlocked);
  EXPECT_EQ(drive.travels(), 0);
  EXPECT_NEAR(move.result()->odom_pose.x, 1.5, 1e-12);
}

TEST(MoveExecutorTest, AbortStopsTheMotorsAndReportsThePoseReached) {
  FakeDrive drive({0.2, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveExecutor move(drive, sonar, MoveOptions{});
  ASSERT_TRUE(move.Start({1.2, 0.8, 0.0}).ok());
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(move.Step().ok());
  ASSERT_TRUE(move.Abort().ok());
  EXPECT_FALSE(move.active());
  EXPECT_FALSE(drive.moving());
  ASSERT_TRUE(move.result().has_value());
  EXPECT_EQ(move.result()->outcome, protocol::MoveOutcome::kBlocked);
  EXPECT_NEAR(move.result()->odom_pose.x, 0.2 + 0.10, 1e-9);
}

TEST(MoveExecutorTest, AMoveToTheCurrentPoseArrivesWithoutDriving) {
  FakeDrive drive({0.5, 0.5, 0.25});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  MoveExecutor move(drive, sonar, MoveOptions{});
  ASSERT_TRUE(move.Start({0.5, 0.5, 0.25}).ok());
  EXPECT_FALSE(move.active());
  ASSERT_TRUE(move.result().has_value());
  EXPECT_EQ(move.result()->outcome, protocol::MoveOutcome::kArrived);
  EXPECT_EQ(drive.travels() + drive.rotations(), 0);
}

// A robot on a slow link, along x towards a wall at `wall_x_m`, with the NXT driver's costs
// (docs/nxt.md §1.8) on a FakeClock while it drives on at `speed_m_per_s`: a poll (Update,
// OdometryPose, after a Stop) is two round trips, a ping waits 15 ms after its no-reply
// LSWRITE and reads in one round trip (the range measured as the reply leaves the brick, no
// echo beyond the simulator's reliable 0.5 m), a motor command lands half a round trip after
// it is sent and a brake then rolls 20 ms more.
class SlowLinkRobot final : public Drive, public RangeSensor {
 public:
  SlowLinkRobot(double x_m, double wall_x_m, Duration round_trip, double speed_m_per_s = 0.2)
      : x_m_(x_m), wall_x_m_(wall_x_m), round_trip_(round_trip), speed_(speed_m_per_s) {}

  Status StartRotate(double) override { return Status::Ok(); }  // not used: facing the wall
  Status StartTravel(double distance_m) override {
    x_m_ = XAt(clock_.Now());
    clock_.Advance(round_trip_ / 2);
    motion_start_ = clock_.Now();
    motion_end_ = motion_start_ + FromSeconds(std::max(0.0, distance_m) / speed_);
    return Status::Ok();
  }
  Result<bool> Update() override {
    clock_.Advance(2 * round_trip_);
    return clock_.Now() < motion_end_ && XAt(clock_.Now()) < wall_x_m_;
  }
  Status Stop() override {
    const TimePoint hold = clock_.Now() + round_trip_ / 2 + std::chrono::milliseconds(20);
    motion_end_ = std::min(motion_end_, hold);
    clock_.Advance(2 * round_trip_);
    return Status::Ok();
  }
  Result<Pose2> OdometryPose() override {
    clock_.Advance(2 * round_trip_);
    return Pose2{XAt(clock_.Now()), 0.0, 0.0};
  }
  Status SetOdometryPose(const Pose2& pose) override {
    x_m_ = pose.x;
    return Status::Ok();
  }
  Result<Echoes> PingEchoes() override { return EchoesOf(FirstEcho()); }
  Result<std::optional<double>> FirstEcho() {
    clock_.Advance(std::chrono::milliseconds(15) + round_trip_ / 2);
    const double range_m = wall_x_m_ - XAt(clock_.Now());
    clock_.Advance(round_trip_ / 2);
    if (range_m > kMaxRangeM) return std::optional<double>();
    return std::optional<double>(range_m);
  }

  // Where the robot is once its last motion has ended.
  double RestingRangeM() const { return wall_x_m_ - XAt(motion_end_); }

 private:
  static constexpr double kMaxRangeM = 0.5;
  // The position at `t`, the wall a hard stop.
  double XAt(TimePoint t) const {
    const TimePoint end = std::min(t, motion_end_);
    if (end <= motion_start_) return x_m_;
    return std::min(wall_x_m_, x_m_ + speed_ * ToSeconds(end - motion_start_));
  }

  FakeClock clock_;
  double x_m_, wall_x_m_;
  Duration round_trip_;
  double speed_;
  TimePoint motion_start_, motion_end_;
};

// The range to the wall at which a travel towards it comes to rest, from 1 m away, after a
// first travel of 0.5 m in the open when `warm_up`.
double RestingRangeOnSlowLink(Duration round_trip, bool predict_stop, bool warm_up = true) {
  SlowLinkRobot robot(0.3, 1.8, round_trip);
  MoveOptions options;
  options.stop_distance_m = 0.15;
  options.predict_stop = predict_stop;
  MoveExecutor move(robot, robot, options);
  if (warm_up) {
    EXPECT_TRUE(move.Start({0.8, 0.0, 0.0}).ok());
    EXPECT_EQ(RunMove(move).outcome, protocol::MoveOutcome::kArrived);
  } else {
    EXPECT_TRUE(robot.SetOdometryPose({0.8, 0.0, 0.0}).ok());
  }
  EXPECT_TRUE(move.Start({2.3, 0.0, 0.0}).ok());
  const protocol::MoveResult result = RunMove(move);
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kBlocked);
  const double range_m = robot.RestingRangeM();
  ::testing::Test::RecordProperty(
      "resting_range_m_" + std::to_string(round_trip / std::chrono::milliseconds(1)) + "ms" +
          (predict_stop ? "" : "_unpredicted") + (warm_up ? "" : "_first_travel"),
      std::to_string(range_m));
  return range_m;
}

TEST(MoveExecutorLatencyTest, KeepsTheStopDistanceAt10To150MsARoundTrip) {
  for (const int ms : {10, 60, 150}) {
    const double range_m = RestingRangeOnSlowLink(std::chrono::milliseconds(ms), true);
    EXPECT_GE(range_m, 0.12) << ms << " ms";
    // Early by at most about one check's travel (0.2 m/s x 3 round trips and 15 ms).
    EXPECT_LE(range_m, 0.15 + 0.2 * (3 * ms + 15) * 1e-3 + 0.01) << ms << " ms";
  }
}

TEST(MoveExecutorLatencyTest, AFirstTravelKeepsTheStopDistanceToo) {
  // No rate learned from an earlier travel: the echoes within the sonar's 0.5 m measure it.
  for (const int ms : {10, 60, 150}) {
    EXPECT_GE(RestingRangeOnSlowLink(std::chrono::milliseconds(ms), true, false), 0.12)
        << ms << " ms";
  }
}

TEST(MoveExecutorLatencyTest, WithoutPredictionTheRobotDrivesPastTheStopDistance) {
  EXPECT_GE(RestingRangeOnSlowLink(std::chrono::milliseconds(10), false), 0.12);
  EXPECT_LT(RestingRangeOnSlowLink(std::chrono::milliseconds(60), false), 0.12);
  EXPECT_LT(RestingRangeOnSlowLink(std::chrono::milliseconds(150), false), 0.12);
}

// A sonar that answers the room's range but for one spurious short echo.
class OneSpuriousEchoSonar final : public RangeSensor {
 public:
  OneSpuriousEchoSonar(RangeSensor& sonar, int spurious_ping, double spurious_range_m)
      : sonar_(sonar), spurious_ping_(spurious_ping), spurious_range_m_(spurious_range_m) {}
  Result<Echoes> PingEchoes() override { return EchoesOf(FirstEcho()); }
  Result<std::optional<double>> FirstEcho() {
    Result<std::optional<double>> range = sonar_.Ping();
    if (++pings_ == spurious_ping_) return std::optional<double>(spurious_range_m_);
    return range;
  }

 private:
  RangeSensor& sonar_;
  int spurious_ping_;
  double spurious_range_m_;
  int pings_ = 0;
};

TEST(MoveExecutorLatencyTest, OneSpuriousEchoDoesNotStopAPredictedTravel) {
  // 5 cm a check, so the prediction is at work; the echo at 0.3 m while the wall is 1 m off.
  FakeDrive drive({0.2, 0.8, 0.0}, 0.05);
  FakeRoomSonar room(drive, 1.6, 1.6, 2.5);
  OneSpuriousEchoSonar sonar(room, 8, 0.3);
  MoveExecutor move(drive, sonar, MoveOptions{});
  ASSERT_TRUE(move.Start({1.7, 0.8, 0.0}).ok());
  const protocol::MoveResult result = RunMove(move);
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kBlocked);
  // Stopped by the wall, not by the echo: within one check's travel of the stop distance.
  EXPECT_GT(result.odom_pose.x, 1.6 - 0.15 - 0.05 * 3.5);
  EXPECT_LE(result.odom_pose.x, 1.6 - 0.15 + 0.02);
}

TEST(MoveExecutorLatencyTest, StopMarginCoversTheChecksUntilTheBrakeHolds) {
  MoveOptions options;
  EXPECT_DOUBLE_EQ(StopMargin(0.0, options), 0.0);
  EXPECT_DOUBLE_EQ(StopMargin(0.005, options), 0.0);  // 1.4 cm: within the tolerance
  EXPECT_NEAR(StopMargin(0.1, options), 0.1 * 2.75 - 0.02, 1e-12);
  options.predict_stop = false;
  EXPECT_DOUBLE_EQ(StopMargin(0.1, options), 0.0);
}

}  // namespace
}  // namespace nxtmap::robot
