// Why NxtDrive never moves by tacho limit: on the strict virtual brick, as on the firmware
// (docs/nxt.md §1.4), the limit's goal is cumulative and the motor coasts past it, so moves
// by limit run the wrong amount (the old driver's way: one limited SETOUTPUTSTATE per wheel,
// the NXT drive's tacho limit of 193 degrees for 90 degrees of turn, 614 for 0.3 m). The
// same moves through NxtDrive land within 2 degrees.

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"
#include "robot-client/nxt/loopback_brick_fixture.h"
#include "robot-client/nxt/nxt_drive.h"

namespace nxtmap::nxt {
namespace {

using std::chrono::milliseconds;

constexpr std::uint8_t kDriveMode = kModeMotorOn | kModeBrake | kModeRegulated;
constexpr std::uint32_t kTurnLimitDeg = 193;    // a 90 degree turn in place
constexpr std::uint32_t kTravelLimitDeg = 614;  // a 0.3 m travel

class TachoLimitMovesTest : public testing::LoopbackBrickTest {
 protected:
  void SetUp() override { StartBrick(Arena(), milliseconds(60)); }
  static std::string Arena() {
    return "name: empty\nsize: [1.6, 1.6]\nwalls: true\nstart: [0.8, 0.8, 0.0]\n";
  }
  // The old driver's command: `power` toward a tacho limit (0: run forever).
  void Command(std::uint8_t port, int power, std::uint32_t limit) {
    const SetOutputStateRequest r{port, static_cast<std::int8_t>(power), kDriveMode,
                                  kRegulationMotorSpeed, 0, kRunStateRunning, limit};
    ASSERT_TRUE(brick().SetOutputState(r).ok());
  }
  std::int32_t Count(std::uint8_t port) {
    auto s = brick().GetOutputState(port);
    EXPECT_TRUE(s.ok());
    return s.ok() ? s->tacho_count : 0;
  }
  // Polls until both wheels have stopped turning.
  void WaitForRest() {
    std::int32_t left = Count(kOutputPortB), right = Count(kOutputPortC);
    for (int i = 0; i < 200; ++i) {
      const std::int32_t l = Count(kOutputPortB), r = Count(kOutputPortC);
      if (l == left && r == right) return;
      left = l;
      right = r;
    }
    FAIL() << "the wheels did not come to rest";
  }
};

TEST_F(TachoLimitMovesTest, ALimitedMoveCoastsPastItsLimitAndSpoilsTheNextMove) {
  Command(kOutputPortB, 50, kTravelLimitDeg);
  Command(kOutputPortC, 50, kTravelLimitDeg);
  WaitForRest();
  // At the limit the run state went IDLE and the wheel coasted on from 360 deg/s.
  EXPECT_EQ(brick().GetOutputState(kOutputPortB)->run_state, kRunStateIdle);
  const std::int32_t left_start = Count(kOutputPortB), right_start = Count(kOutputPortC);
  EXPECT_GT(left_start, static_cast<std::int32_t>(kTravelLimitDeg) + 25);
  // A turn: its limits are added to the old goals (614), not to where the wheels rest, so
  // the left wheel (backwards) turns too far and the right one too little.
  Command(kOutputPortB, -30, kTurnLimitDeg);
  Command(kOutputPortC, 30, kTurnLimitDeg);
  WaitForRest();
  const std::int32_t left = left_start - Count(kOutputPortB);
  const std::int32_t right = Count(kOutputPortC) - right_start;
  EXPECT_GT(left, static_cast<std::int32_t>(kTurnLimitDeg) + 40) << left;
  EXPECT_LT(right, static_cast<std::int32_t>(kTurnLimitDeg) - 10) << right;
}

TEST_F(TachoLimitMovesTest, ATurnCutShortSpoilsTheNextLimitedTravelOnBothWheels) {
  Command(kOutputPortB, -30, kTurnLimitDeg);
  Command(kOutputPortC, 30, kTurnLimitDeg);
  for (int i = 0; i < 3; ++i) Count(kOutputPortB);  // about 80 of the 193 degrees
  Command(kOutputPortB, 0, 0);                       // the brake cuts the turn short
  Command(kOutputPortC, 0, 0);
  WaitForRest();
  const std::int32_t left_start = Count(kOutputPortB), right_start = Count(kOutputPortC);
  ASSERT_GT(left_start, -static_cast<std::int32_t>(kTurnLimitDeg) + 50);
  Command(kOutputPortB, 50, kTravelLimitDeg);
  Command(kOutputPortC, 50, kTravelLimitDeg);
  WaitForRest();
  const std::int32_t left = Count(kOutputPortB) - left_start;
  const std::int32_t right = Count(kOutputPortC) - right_start;
  // The left wheel's goal was still behind it (-193), the right one's ahead (+193): the
  // travel curves, the left wheel running short and the right one too far.
  EXPECT_LT(left, static_cast<std::int32_t>(kTravelLimitDeg) - 50) << left;
  EXPECT_GT(right, static_cast<std::int32_t>(kTravelLimitDeg) + 50) << right;
}

TEST_F(TachoLimitMovesTest, TheSameMovesThroughNxtDriveLand) {
  auto drive = NxtDrive::Create(brick(), clock_);
  ASSERT_TRUE(drive.ok()) << drive.error().ToString();
  ASSERT_TRUE((*drive)->StartRotate(DegToRad(90.0)).ok());
  for (int i = 0; i < 2; ++i) ASSERT_TRUE((*drive)->Update().ok());
  ASSERT_TRUE((*drive)->Stop().ok());  // the turn cut short
  for (int move = 0; move < 2; ++move) {
    ASSERT_TRUE((*drive)->StartTravel(0.3).ok());
    for (int i = 0; i < 500; ++i) {
      auto moving = (*drive)->Update();
      ASSERT_TRUE(moving.ok());
      if (!*moving) break;
    }
    ASSERT_TRUE((*drive)->OdometryPose().ok());
    EXPECT_NEAR((*drive)->left_tacho_count(), (*drive)->left_target_count(), 2.0) << move;
    EXPECT_NEAR((*drive)->right_tacho_count(), (*drive)->right_target_count(), 2.0) << move;
  }
  ASSERT_TRUE((*drive)->StartRotate(DegToRad(90.0)).ok());
  for (int i = 0; i < 500; ++i) {
    auto moving = (*drive)->Update();
    ASSERT_TRUE(moving.ok());
    if (!*moving) break;
  }
  ASSERT_TRUE((*drive)->OdometryPose().ok());
  EXPECT_NEAR((*drive)->left_tacho_count(), (*drive)->left_target_count(), 2.0);
  EXPECT_NEAR((*drive)->right_tacho_count(), (*drive)->right_target_count(), 2.0);
}

}  // namespace
}  // namespace nxtmap::nxt
