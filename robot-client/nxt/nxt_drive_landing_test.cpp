// NxtDrive's moves are exact on the strict virtual brick (docs/nxt.md §1.4): after a move
// cut short (Stop() mid-move, a new StartTravel while a rotate runs, a stall against a
// wall), ten mixed rotations and travels each land within 2 degrees of wheel travel of
// their targets on both wheels, at Bluetooth-like telegram latencies of 10, 60 and 150 ms
// (docs/nxt.md §1.8). Brick and driver share one fake clock (loopback_brick_fixture.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "common/angle.h"
#include "robot-client/nxt/loopback_brick_fixture.h"
#include "robot-client/nxt/nxt_drive.h"

namespace nxtmap::nxt {
namespace {

using std::chrono::milliseconds;

constexpr double kLandingToleranceDeg = 2.0;
constexpr int kMaxUpdates = 5000;
// The robot client's loop sleeps this between motion steps (command_loop.h motion_poll).
constexpr auto kMotionPoll = milliseconds(20);

enum class CutShort { kStop, kPreempt, kStall };

struct Move {
  bool rotate = false;
  double amount = 0.0;  // rad or m
};

// Mixed rotations and travels (backwards too, and short ones) that stay inside the 1.6 m
// arena from its centre or from its right-hand wall.
const std::vector<Move> kTenMoves = {
    {true, DegToRad(180.0)}, {false, 0.30},  {true, DegToRad(-90.0)}, {false, 0.20},
    {true, DegToRad(45.0)},  {false, -0.10}, {true, DegToRad(-135.0)}, {false, 0.05},
    {true, DegToRad(10.0)},  {false, -0.25}};

const char* Name(CutShort cut) {
  switch (cut) {
    case CutShort::kStop: return "Stop";
    case CutShort::kPreempt: return "Preempt";
    case CutShort::kStall: return "Stall";
  }
  return "";
}

std::string Arena(const std::string& start) {
  return "name: empty\nsize: [1.6, 1.6]\nwalls: true\nstart: [" + start + "]\n";
}

class NxtDriveLandingTest : public testing::LoopbackBrickTest,
                            public ::testing::WithParamInterface<std::tuple<int, CutShort>> {
 protected:
  Duration latency() const { return milliseconds(std::get<0>(GetParam())); }

  // Steps the motion as the command loop does until Update() reports it done.
  void RunToEnd(NxtDrive& drive) {
    for (int i = 0; i < kMaxUpdates; ++i) {
      auto moving = drive.Update();
      ASSERT_TRUE(moving.ok()) << moving.error().ToString();
      if (!*moving) return;
      clock_.Advance(kMotionPoll);
    }
    FAIL() << "motion did not end";
  }
  // Steps the motion until `left_degrees` of left-wheel travel are done.
  void RunUntil(NxtDrive& drive, double left_degrees) {
    const double start = drive.left_tacho_count();
    for (int i = 0; i < kMaxUpdates && std::abs(drive.left_tacho_count() - start) < left_degrees;
         ++i) {
      ASSERT_TRUE(drive.Update().ok());
      clock_.Advance(kMotionPoll);
    }
  }
  // Both motors are braked: power 0, no limit, running (docs/nxt.md §1.4's braking command).
  void ExpectBraked() {
    for (std::uint8_t port : {kOutputPortB, kOutputPortC}) {
      const OutputState s = virtual_brick().MotorState(port);
      EXPECT_EQ(s.power, 0) << "port " << int{port};
      EXPECT_EQ(s.tacho_limit, 0u) << "port " << int{port};
      EXPECT_EQ(s.run_state, kRunStateRunning) << "port " << int{port};
    }
  }
  // Runs the started motion to its end and returns the worse wheel's landing error.
  double LandingErrorDeg(NxtDrive& drive, const std::string& what) {
    RunToEnd(drive);
    EXPECT_FALSE(drive.last_motion_stalled()) << what;
    EXPECT_TRUE(drive.OdometryPose().ok());  // a later reading: the wheels are at rest
    const double left = drive.left_tacho_count() - drive.left_target_count();
    const double right = drive.right_tacho_count() - drive.right_target_count();
    EXPECT_LE(std::abs(left), kLandingToleranceDeg) << what << ": left wheel";
    EXPECT_LE(std::abs(right), kLandingToleranceDeg) << what << ": right wheel";
    ExpectBraked();
    return std::max(std::abs(left), std::abs(right));
  }
};

TEST_P(NxtDriveLandingTest, TenMovesAfterACutShortMoveLandWithinTwoDegrees) {
  const CutShort cut = std::get<1>(GetParam());
  // The stall starts 0.35 m before the right-hand wall, the others at the centre.
  StartBrick(Arena(cut == CutShort::kStall ? "1.25, 0.8, 0.0" : "0.8, 0.8, 0.0"), latency());
  auto created = NxtDrive::Create(brick(), clock_);
  ASSERT_TRUE(created.ok()) << created.error().ToString();
  NxtDrive& drive = **created;
  double worst_deg = 0.0;
  switch (cut) {
    case CutShort::kStop:
      ASSERT_TRUE(drive.StartTravel(0.4).ok());
      RunUntil(drive, 250.0);
      ASSERT_TRUE(drive.Stop().ok());
      ExpectBraked();
      break;
    case CutShort::kPreempt:
      ASSERT_TRUE(drive.StartRotate(DegToRad(90.0)).ok());
      RunUntil(drive, 90.0);
      ASSERT_TRUE(drive.moving());
      ASSERT_TRUE(drive.StartTravel(0.15).ok());  // lands too: it is the first move
      worst_deg = LandingErrorDeg(drive, "the pre-empting travel");
      break;
    case CutShort::kStall:
      ASSERT_TRUE(drive.StartTravel(0.6).ok());
      RunToEnd(drive);
      ASSERT_TRUE(drive.last_motion_stalled());
      ExpectBraked();
      break;
  }
  for (std::size_t i = 0; i < kTenMoves.size(); ++i) {
    const Move& m = kTenMoves[i];
    ASSERT_TRUE((m.rotate ? drive.StartRotate(m.amount) : drive.StartTravel(m.amount)).ok());
    worst_deg = std::max(worst_deg, LandingErrorDeg(drive, "move " + std::to_string(i + 1)));
  }
  std::printf("[landing] latency %d ms, cut short by %s: worst landing error %.2f degrees\n",
              std::get<0>(GetParam()), Name(cut), worst_deg);
}

INSTANTIATE_TEST_SUITE_P(
    Latencies, NxtDriveLandingTest,
    ::testing::Combine(::testing::Values(10, 60, 150),
                       ::testing::Values(CutShort::kStop, CutShort::kPreempt, CutShort::kStall)),
    [](const ::testing::TestParamInfo<std::tuple<int, CutShort>>& info) {
      return std::to_string(std::get<0>(info.param)) + "msAfter" + Name(std::get<1>(info.param));
    });

}  // namespace
}  // namespace nxtmap::nxt
