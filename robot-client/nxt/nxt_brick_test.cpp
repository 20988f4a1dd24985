// NxtBrick against the virtual brick over a pseudo-terminal: the brick's own answers,
// error statuses as named errors, a brick that stops answering, frames in pieces.

#include "robot-client/nxt/nxt_brick.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "robot-client/virtual_nxt/virtual_nxt_fixture.h"

namespace nxtmap::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

class NxtBrickTest : public testing::VirtualNxtTest {};

TEST_F(NxtBrickTest, BrickAnswersItsIdentityBatteryAndKeepAlive) {
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"));
  auto fw = brick().GetFirmwareVersion();
  ASSERT_TRUE(fw.ok()) << fw.error().ToString();
  EXPECT_EQ(*fw, (FirmwareVersion{124, 1, 31, 1}));
  auto info = brick().GetDeviceInfo();
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->name, "NXT");
  EXPECT_EQ(info->bluetooth_address[1], 0x16);
  auto mv = brick().BatteryMillivolts();
  ASSERT_TRUE(mv.ok());
  EXPECT_EQ(*mv, 8100);
  auto sleep = brick().KeepAlive();
  ASSERT_TRUE(sleep.ok());
  EXPECT_EQ(sleep->count(), 600000);
  // A no-reply telegram gets no reply: the next exchange is not confused by one.
  ASSERT_TRUE(brick().KeepAliveNoReply().ok());
  ASSERT_TRUE(brick().BatteryMillivolts().ok());
  EXPECT_EQ(virtual_brick().RequestCount(kKeepAlive), 2);
}

TEST_F(NxtBrickTest, UnknownOpcodeIsAnsweredWithTheFirmwaresStatus) {
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"));
  const Bytes request{kDirectCommand, 0x42};
  auto reply = brick().Transact(request);
  ASSERT_TRUE(reply.ok()) << reply.error().ToString();
  EXPECT_EQ(*reply, (Bytes{0x02, 0x42, 0xBE}));
  auto status = DecodeStatusReply(0x42, *reply);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "NXT opcode 0x42 failed: unknown command opcode (status 0xBE)");
  // No program runs on the virtual brick.
  auto name = brick().Transact(EncodeGetCurrentProgramName());
  ASSERT_TRUE(name.ok());
  EXPECT_EQ(name->size(), kGetCurrentProgramNameReplyBytes);
  EXPECT_EQ((*name)[2], kStatusNoActiveProgram);
}

TEST_F(NxtBrickTest, IllegalPortsAreOutOfRangeWithPaddedReplies) {
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"));
  auto raw = brick().Transact(EncodeGetOutputState(5));
  ASSERT_TRUE(raw.ok());
  EXPECT_EQ(raw->size(), kGetOutputStateReplyBytes);  // padded with zeros, as the firmware
  EXPECT_EQ((*raw)[2], kStatusOutOfRange);
  auto state = brick().GetOutputState(5);
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.error().code, ErrorCode::kDevice);
  EXPECT_EQ(state.error().message,
            "NXT GETOUTPUTSTATE failed: data contains out-of-range values (status 0xC0)");
  auto values = brick().Transact(EncodeGetInputValues(4));
  ASSERT_TRUE(values.ok());
  EXPECT_EQ(values->size(), kGetInputValuesReplyBytes);
  auto reset = brick().ResetMotorPosition(7, true, ReplyMode::kWanted);
  ASSERT_FALSE(reset.ok());
  EXPECT_EQ(reset.error().message,
            "NXT RESETMOTORPOSITION failed: data contains out-of-range values (status 0xC0)");
}

TEST_F(NxtBrickTest, LowSpeedOnAPortThatIsNotSetUpIsBusy) {
  VirtualBrickOptions seed_sensor;  // 0.5 m: no wall answers from the centre (255 below)
  seed_sensor.sonar = sim::SeedSonarOptions();
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"), {}, seed_sensor);
  // LSWRITE answers 0xE0: not started.
  auto write = brick().LsWrite({3, {0x02, 0x42}, 1});
  ASSERT_TRUE(write.ok());
  EXPECT_FALSE(*write);
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 1);
  // After SETINPUTMODE the data stays invalid for 20 ms (20 input cycles): at 10 ms per
  // telegram, the next request still finds it invalid, a later one valid. (A SETINPUTMODE
  // with a reply would cost 30 ms more before the next is handled, docs/nxt.md §1.8.)
  ASSERT_TRUE(brick().SetInputMode({3, kSensorLowSpeed9V, kSensorModeRaw},
                                   ReplyMode::kNotWanted).ok());
  auto early = brick().GetInputValues(3);
  ASSERT_TRUE(early.ok());
  EXPECT_FALSE(early->valid);
  // Changing the type again makes the data invalid again, and LSWRITE answers 0xE0.
  ASSERT_TRUE(brick().SetInputMode({3, kSensorNone, kSensorModeRaw}, ReplyMode::kNotWanted).ok());
  ASSERT_TRUE(brick().SetInputMode({3, kSensorLowSpeed9V, kSensorModeRaw},
                                   ReplyMode::kNotWanted).ok());
  auto busy = brick().LsWrite({3, {0x02, 0x42}, 1});
  ASSERT_TRUE(busy.ok());
  EXPECT_FALSE(*busy);
  auto later = brick().GetInputValues(3);
  ASSERT_TRUE(later.ok());
  EXPECT_TRUE(later->valid);
  auto started = brick().LsWrite({3, {0x02, 0x42}, 1});
  ASSERT_TRUE(started.ok());
  EXPECT_TRUE(*started);
  auto ready = brick().LsGetStatus(3);
  ASSERT_TRUE(ready.ok());
  ASSERT_TRUE(ready->has_value());
  EXPECT_EQ(**ready, 1);
  auto data = brick().LsRead(3);
  ASSERT_TRUE(data.ok());
  ASSERT_TRUE(data->has_value());
  EXPECT_EQ((*data)->size(), 1u);
  EXPECT_EQ((*data)->front(), 255);  // nothing within 0.5 m of the centre
  // LSREAD consumed the buffer.
  auto empty = brick().LsRead(3);
  ASSERT_TRUE(empty.ok());
  ASSERT_TRUE(empty->has_value());
  EXPECT_TRUE((*empty)->empty());
  // LSWRITE without a reply (0x80): no answer, and the LSREAD behind it has the byte.
  ASSERT_TRUE(brick().LsWriteNoReply({3, {0x02, 0x42}, 1}).ok());
  auto read_back = brick().LsRead(3);
  ASSERT_TRUE(read_back.ok()) << read_back.error().ToString();
  ASSERT_TRUE(read_back->has_value());
  EXPECT_EQ((*read_back)->size(), 1u);
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 4);
}

TEST_F(NxtBrickTest, ResetMotorPositionResetsBlockAndRotationCounts) {
  StartBrick(testing::EmptyArena("0.5, 0.8, 0.0"));
  SetOutputStateRequest run{kOutputPortA, 100, kModeMotorOn | kModeBrake | kModeRegulated,
                            kRegulationMotorSpeed, 0, kRunStateRunning, 360};
  ASSERT_TRUE(brick().SetOutputState(run, ReplyMode::kWanted).ok());
  OutputState s;
  for (int i = 0; i < 200; ++i) {
    auto r = brick().GetOutputState(kOutputPortA);
    ASSERT_TRUE(r.ok());
    s = *r;
    if (s.run_state == kRunStateIdle) break;
  }
  // After the limit: IDLE, the command's mode and limit, all three counts alike.
  EXPECT_EQ(s.mode, 0x07);
  EXPECT_EQ(s.run_state, kRunStateIdle);
  EXPECT_EQ(s.tacho_limit, 360u);
  EXPECT_GE(s.tacho_count, 360);
  EXPECT_EQ(s.block_tacho_count, s.tacho_count);
  EXPECT_EQ(s.rotation_count, s.tacho_count);
  // The wheel may coast on past the limit (docs/nxt.md §1.4): a braking command stops it.
  const SetOutputStateRequest brake{kOutputPortA, 0, kModeMotorOn | kModeBrake | kModeRegulated,
                                    kRegulationMotorSpeed, 0, kRunStateRunning, 0};
  ASSERT_TRUE(brick().SetOutputState(brake).ok());
  auto braked = brick().GetOutputState(kOutputPortA);
  ASSERT_TRUE(braked.ok());
  const std::int32_t at_rest = braked->tacho_count;
  EXPECT_EQ(braked->rotation_count, at_rest);
  ASSERT_TRUE(brick().ResetMotorPosition(kOutputPortA, true, ReplyMode::kWanted).ok());
  auto after_block = brick().GetOutputState(kOutputPortA);
  ASSERT_TRUE(after_block.ok());
  EXPECT_EQ(after_block->block_tacho_count, 0);
  EXPECT_EQ(after_block->rotation_count, at_rest);
  EXPECT_EQ(after_block->tacho_count, at_rest);
  ASSERT_TRUE(brick().ResetMotorPosition(kOutputPortA, false).ok());
  auto after_rotation = brick().GetOutputState(kOutputPortA);
  ASSERT_TRUE(after_rotation.ok());
  EXPECT_EQ(after_rotation->rotation_count, 0);
  EXPECT_EQ(after_rotation->tacho_count, at_rest);
  // Motor A is not a drive wheel: the body did not move.
  EXPECT_EQ(virtual_brick().TruePose(), MakePose(0.5, 0.8, 0.0));
}

TEST_F(NxtBrickTest, ABrickThatStopsAnsweringIsATimeout) {
  NxtBrickOptions options;
  options.reply_timeout = std::chrono::milliseconds(200);
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"), options);
  ASSERT_TRUE(brick().BatteryMillivolts().ok());
  virtual_brick().SetSilent(true);
  auto mv = brick().BatteryMillivolts();
  ASSERT_FALSE(mv.ok());
  EXPECT_EQ(mv.error().code, ErrorCode::kTimeout);
  EXPECT_EQ(mv.error().message, "NXT on serial://" + pty_->slave_path() +
                                    "?baud=115200 did not answer GETBATTERYLEVEL within 200 ms");
  // Answering again, the brick is usable again.
  virtual_brick().SetSilent(false);
  EXPECT_TRUE(brick().BatteryMillivolts().ok());
}

// Splits every write into 1-byte writes and hands out reads 1 byte at a time.
class OneByteAtATimeStream final : public ByteStream {
 public:
  explicit OneByteAtATimeStream(ByteStream& inner) : inner_(inner) {}
  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    ++reads_;
    return inner_.ReadSome(out.first(std::min<std::size_t>(out.size(), 1)), timeout);
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override {
    for (std::uint8_t b : bytes) {
      if (auto s = inner_.WriteAll(std::span(&b, 1), timeout); !s) return s;
    }
    return Status::Ok();
  }
  void Close() override { inner_.Close(); }
  bool IsOpen() const override { return inner_.IsOpen(); }
  std::string Describe() const override { return inner_.Describe(); }
  int reads() const { return reads_; }

 private:
  ByteStream& inner_;
  int reads_ = 0;
};

class NxtBrickPiecesTest : public testing::VirtualNxtTest {
 protected:
  ByteStream& ClientStream() override {
    shim_ = std::make_unique<OneByteAtATimeStream>(*client_);
    return *shim_;
  }
  std::unique_ptr<OneByteAtATimeStream> shim_;
};

TEST_F(NxtBrickPiecesTest, FramesDeliveredInPiecesAreReadWhole) {
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"));
  auto info = brick().GetDeviceInfo();  // a 35-byte frame, read one byte at a time
  ASSERT_TRUE(info.ok()) << info.error().ToString();
  EXPECT_EQ(info->name, "NXT");
  EXPECT_GE(shim_->reads(), 35);
  auto state = brick().GetOutputState(kOutputPortB);
  ASSERT_TRUE(state.ok()) << state.error().ToString();
  EXPECT_EQ(state->port, kOutputPortB);
  auto mv = brick().BatteryMillivolts();
  ASSERT_TRUE(mv.ok());
  EXPECT_EQ(*mv, 8100);
}

}  // namespace
}  // namespace nxtmap::nxt
