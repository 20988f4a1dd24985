// NxtDrive's round trip on a link where no-reply commands queue at the brick: a real brick
// handles telegrams one after another, so a GETOUTPUTSTATE sent right behind a start or a
// brake (no reply, the sender does not wait) is answered only after that command's time
// too. Such a request says nothing of the link; timed from it, every brake would go out a
// telegram early and each turn end short (on the real-time virtual brick at 150 ms a
// telegram a 45 degree turn ended 4 degrees short). The in-process brick hands each write
// over at once, so here a stream adds the queue's wait to a request that follows one.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <span>
#include <string>

#include "common/angle.h"
#include "common/byte_stream.h"
#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/world/world.h"
#include "common/world/world_file.h"
#include "robot-client/nxt/direct_command.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/nxt/nxt_drive.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/virtual_nxt/loopback_brick_stream.h"
#include "robot-client/virtual_nxt/virtual_brick.h"

namespace nxtmap::nxt {
namespace {

using std::chrono::milliseconds;

// The loopback brick, with a request that follows no-reply telegrams answered `queued`
// later for each of them: the time the brick still spends on them.
class QueueingStream final : public ByteStream {
 public:
  QueueingStream(LoopbackBrickStream& inner, FakeClock& clock, Duration queued)
      : inner_(inner), clock_(clock), queued_(queued) {}
  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    return inner_.ReadSome(out, timeout);
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override {
    // A Bluetooth frame: 2 length bytes, then the telegram's type byte.
    const bool wants_reply = bytes.size() >= 3 && (bytes[2] & kNoReplyBit) == 0;
    if (!wants_reply) {
      ++unanswered_;
    } else {
      clock_.Advance(unanswered_ * queued_);
      unanswered_ = 0;
    }
    return inner_.WriteAll(bytes, timeout);
  }
  void Close() override {}
  bool IsOpen() const override { return true; }
  std::string Describe() const override { return "queueing loopback brick"; }

 private:
  LoopbackBrickStream& inner_;
  FakeClock& clock_;
  Duration queued_;
  int unanswered_ = 0;
};

TEST(NxtDriveQueueTest, ARequestQueuedBehindACommandDoesNotTimeTheBrakes) {
  const milliseconds telegram(150);
  auto world = world::ParseWorld(
      "name: empty\nsize: [1.6, 1.6]\nwalls: true\nstart: [0.8, 0.8, 0.0]\n", "test world");
  ASSERT_TRUE(world.ok());
  Rng body_rng(20261213), sonar_rng(4);
  FakeClock clock;
  sim::SimRobot body(*world, sim::SimRobotOptions{}, body_rng);
  VirtualBrickOptions options;
  options.telegram_duration = telegram;
  VirtualBrick virtual_brick(body, clock, sonar_rng, options);
  LoopbackBrickStream loopback(virtual_brick);
  QueueingStream stream(loopback, clock, telegram);
  NxtBrick brick(stream);
  auto drive = NxtDrive::Create(brick, clock);
  ASSERT_TRUE(drive.ok()) << drive.error().ToString();
  for (int turn = 0; turn < 4; ++turn) {
    ASSERT_TRUE((*drive)->StartRotate(DegToRad(45.0)).ok());
    for (int i = 0; i < 1000; ++i) {
      Result<bool> moving = (*drive)->Update();
      ASSERT_TRUE(moving.ok()) << moving.error().ToString();
      if (!*moving) break;
      clock.Advance(milliseconds(20));
    }
    const double left_error = (*drive)->left_tacho_count() - (*drive)->left_target_count();
    const double right_error = (*drive)->right_tacho_count() - (*drive)->right_target_count();
    EXPECT_LE(std::abs(left_error), 2.0) << "turn " << turn;
    EXPECT_LE(std::abs(right_error), 2.0) << "turn " << turn;
  }
}

TEST(NxtBrickQueueTest, ANoReplyTelegramIsOutstandingUntilTheNextReply) {
  auto world = world::ParseWorld("name: empty\nsize: [1.0, 1.0]\nstart: [0.5, 0.5, 0.0]\n",
                                 "test world");
  ASSERT_TRUE(world.ok());
  Rng body_rng(1), sonar_rng(2);
  FakeClock clock;
  sim::SimRobot body(*world, sim::SimRobotOptions{}, body_rng);
  VirtualBrick virtual_brick(body, clock, sonar_rng, VirtualBrickOptions{});
  LoopbackBrickStream loopback(virtual_brick);
  NxtBrick brick(loopback);
  EXPECT_FALSE(brick.sent_since_reply());
  ASSERT_TRUE(brick.KeepAliveNoReply().ok());
  EXPECT_TRUE(brick.sent_since_reply());
  ASSERT_TRUE(brick.GetOutputState(kOutputPortB).ok());
  EXPECT_FALSE(brick.sent_since_reply());
}

}  // namespace
}  // namespace nxtmap::nxt
