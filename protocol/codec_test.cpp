#include "protocol/codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <span>

#include "common/rng.h"
#include "protocol/frame.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

using testing::Ddeg;
using testing::SampleMessages;
using testing::WirePose;

TEST(CodecTest, EveryMessageRoundTripsExactly) {
  std::set<MessageType> seen;
  for (const Message& m : SampleMessages()) {
    const MessageType type = TypeOf(m);
    seen.insert(type);
    const std::vector<std::uint8_t> payload = Encode(m);
    EXPECT_LE(payload.size(), kMaxPayloadSize) << ToString(type);
    Result<Message> back = Decode(type, payload);
    ASSERT_TRUE(back.ok()) << ToString(type) << ": " << back.error().ToString();
    EXPECT_TRUE(*back == m) << ToString(type);
    EXPECT_EQ(Encode(*back), payload) << ToString(type);
  }
  EXPECT_EQ(seen.size(), std::variant_size_v<Message>);
}

TEST(CodecTest, OffGridValuesRoundTripWithinWireResolution) {
  Rng rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 pose = MakePose(rng.Uniform(-50, 50), rng.Uniform(-50, 50), rng.Uniform(-4, 4));
    SonarReading reading;
    reading.bearing_rad = rng.Uniform(-3, 6);
    reading.range_m = rng.Uniform(0.005, 2.5);  // under 0.5 cm is sent as 1 cm (0 is "failed")
    reading.odom_pose = pose;
    reading.robot_time_s = rng.Uniform(0, 4e6);
    const Message m = Reading{reading, 3};
    Result<Message> back = Decode(MessageType::kReading, Encode(m));
    ASSERT_TRUE(back.ok());
    const SonarReading& r = std::get<Reading>(*back).reading;
    EXPECT_NEAR(r.odom_pose.x, pose.x, 0.0005);
    EXPECT_NEAR(r.odom_pose.y, pose.y, 0.0005);
    EXPECT_NEAR(AngleDiff(r.odom_pose.theta, pose.theta), 0.0, Ddeg(1) / 2 + 1e-12);
    EXPECT_GT(r.odom_pose.theta, -kPi);
    EXPECT_LE(r.odom_pose.theta, kPi);
    EXPECT_NEAR(r.bearing_rad, reading.bearing_rad, Ddeg(1) / 2 + 1e-12);
    ASSERT_TRUE(r.range_m.has_value());
    EXPECT_NEAR(*r.range_m, *reading.range_m, 0.005 + 1e-12);
    EXPECT_NEAR(r.robot_time_s, reading.robot_time_s, 0.0005 + 1e-9);
    EXPECT_EQ(Encode(*back), Encode(m));  // decoding is canonical
  }
}

// README "Messages": a reading record is bearing, range, pose, the robot's clock and (2.1)
// the next four echoes; in a READING they follow the command number.
TEST(CodecTest, AReadingIs21BytesAfterTheCommandNumber) {
  SonarReading r = testing::WireReading(-150, 123, WirePose(1, -2, 3), 0x01020304);
  r.more_echoes_m = {1.5};
  const std::vector<std::uint8_t> payload = Encode(Reading{r, 0xBEEF});
  ASSERT_EQ(payload.size(), 2 + kReadingRecordSize);
  EXPECT_EQ(payload, (std::vector<std::uint8_t>{0xEF, 0xBE, 0x6A, 0xFF, 123, 1, 0, 0, 0, 0xFE,
                                                0xFF, 0xFF, 0xFF, 3, 0, 4, 3, 2, 1,
                                                150, 0xFF, 0xFF, 0xFF}));
  // To a 2.0 peer: 2.0's 17 bytes.
  const std::vector<std::uint8_t> v20 = Encode(Reading{r, 0xBEEF}, 0);
  EXPECT_EQ(v20, std::vector<std::uint8_t>(payload.begin(), payload.begin() + 2 + kReadingRecordSizeV20));
}

TEST(CodecTest, TheRobotClockWrapsAt2To32Ms) {
  SonarReading r;
  r.robot_time_s = 4294967.296 + 1.5;  // 2^32 ms + 1500 ms
  std::vector<std::uint8_t> payload = Encode(Reading{r});
  Result<Message> back = Decode(MessageType::kReading, payload);
  ASSERT_TRUE(back.ok());
  EXPECT_DOUBLE_EQ(std::get<Reading>(*back).reading.robot_time_s, 1.5);
  r.robot_time_s = -1;  // not known
  back = Decode(MessageType::kReading, Encode(Reading{r}));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::get<Reading>(*back).reading.robot_time_s, 0.0);
}

TEST(CodecTest, NoEchoIs255OnTheWireAndNulloptInside) {
  SonarReading r;
  r.range_m = std::nullopt;
  const std::vector<std::uint8_t> payload = Encode(Reading{r});
  EXPECT_EQ(payload[4], kNoEchoCm);
  Result<Message> back = Decode(MessageType::kReading, payload);
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(std::get<Reading>(*back).reading.range_m.has_value());
}

// A failed reading is 0 on the wire, so a real echo, however near, is at least 1 cm; both
// come back as they were sent.
TEST(CodecTest, AFailedReadingIs0OnTheWireAndARealEchoAtLeast1Cm) {
  SonarReading failed;
  failed.failed = true;
  std::vector<std::uint8_t> payload = Encode(Reading{failed});
  EXPECT_EQ(payload[4], kFailedReadingCm);
  Result<Message> back = Decode(MessageType::kReading, payload);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(std::get<Reading>(*back).reading.failed);
  EXPECT_FALSE(std::get<Reading>(*back).reading.range_m.has_value());

  SonarReading near;
  near.range_m = 0.002;
  payload = Encode(Reading{near});
  EXPECT_EQ(payload[4], 1);
  back = Decode(MessageType::kReading, payload);
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(std::get<Reading>(*back).reading.failed);
  EXPECT_DOUBLE_EQ(*std::get<Reading>(*back).reading.range_m, 0.01);
}

// README "Messages": every echo beyond 2.535 m is sent as 254, the field's end.
TEST(CodecTest, FarRangesSaturateBelowNoEcho) {
  SonarReading r;
  r.range_m = 7.0;
  EXPECT_EQ(Encode(Reading{r})[4], 254);
  r.range_m = 2.536;
  EXPECT_EQ(Encode(Reading{r})[4], 254);
  r.range_m = 2.534;
  EXPECT_EQ(Encode(Reading{r})[4], 253);
  r.range_m = -1.0;  // a real echo is at least 1 cm: 0 means a failed reading
  EXPECT_EQ(Encode(Reading{r})[4], 1);
}

TEST(CodecTest, MinusHalfTurnIsSentAsPlusHalfTurn) {
  const std::vector<std::uint8_t> payload = Encode(PoseReport{Pose2{0, 0, -kPi + 1e-6}});
  EXPECT_EQ(payload[10] | (payload[11] << 8), 1800);
  std::vector<std::uint8_t> minus = payload;
  const auto m1800 = static_cast<std::uint16_t>(-1800);
  minus[10] = static_cast<std::uint8_t>(m1800 & 0xFF);
  minus[11] = static_cast<std::uint8_t>(m1800 >> 8);
  EXPECT_FALSE(Decode(MessageType::kPoseReport, minus).ok());
}

TEST(CodecTest, NamesAndTextsAreTruncated) {
  const Hello hello{2, 0, "a-name-much-longer-than-sixteen-bytes"};
  Result<Message> back = Decode(MessageType::kHello, Encode(hello));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::get<Hello>(*back).name, "a-name-much-long");
  const ErrorMessage e{ErrorKind::kHardware, std::string(100, 'x')};
  back = Decode(MessageType::kError, Encode(e));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::get<ErrorMessage>(*back).text.size(), kMaxErrorTextLength);
}

TEST(CodecTest, LongestMessagesFitOnePayload) {
  HelloAck ack;
  ack.name = std::string(kMaxNameLength, 'n');
  EXPECT_EQ(Encode(ack).size(), kMaxPayloadSize);  // HELLO_ACK is full with a 16-byte name
  Hello hello;
  hello.name = std::string(kMaxNameLength, 'n');
  EXPECT_EQ(Encode(hello).size(), 43u);
  EXPECT_EQ(Encode(ErrorMessage{ErrorKind::kBusy, std::string(kMaxErrorTextLength, 't')}).size(),
            44u);
  SweepReadings sweep{0, 3, std::vector<SonarReading>(kMaxReadingsPerFrame)};
  EXPECT_EQ(Encode(sweep).size(), 6 + 2 * kReadingRecordSize);
}

TEST(CodecTest, OutOfRangeValuesAreRefused) {
  EXPECT_FALSE(Decode(MessageType::kError, std::vector<std::uint8_t>{0, 0, 0, 0}).ok());  // kind 0
  EXPECT_FALSE(Decode(MessageType::kError, std::vector<std::uint8_t>{8, 0, 0, 0}).ok());  // kind 8
  EXPECT_TRUE(Decode(MessageType::kError, std::vector<std::uint8_t>{7, 0, 0, 0}).ok());
  std::vector<std::uint8_t> move_result = Encode(MoveResult{});
  for (std::uint8_t outcome : {0, 1, 2, 3}) {
    move_result[2] = outcome;
    Result<Message> back = Decode(MessageType::kMoveResult, move_result);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(static_cast<int>(std::get<MoveResult>(*back).outcome), outcome);
  }
  move_result[2] = 4;
  EXPECT_FALSE(Decode(MessageType::kMoveResult, move_result).ok());
  std::vector<std::uint8_t> sweep = Encode(SweepReadings{21, 23, {SonarReading{}, SonarReading{}}});
  sweep[2] = 22;  // 22 + 2 > 23
  EXPECT_FALSE(Decode(MessageType::kSweepReadings, sweep).ok());
  sweep = Encode(SweepReadings{0, 23, {SonarReading{}, SonarReading{}}});
  sweep[4] = 3;  // n over 2
  EXPECT_FALSE(Decode(MessageType::kSweepReadings, sweep).ok());
  std::vector<std::uint8_t> hello_ack = Encode(HelloAck{});
  hello_ack[13] |= 0x80;  // a reserved capability bit
  EXPECT_FALSE(Decode(MessageType::kHelloAck, hello_ack).ok());
  hello_ack = Encode(HelloAck{});
  hello_ack.back() |= 0x02;  // a reserved HELLO_ACK flag
  EXPECT_FALSE(Decode(MessageType::kHelloAck, hello_ack).ok());
}

TEST(CodecTest, CheckEncodableRefusesWhatCannotBeSent) {
  EXPECT_TRUE(CheckEncodable(SweepRequest{}).ok());
  EXPECT_FALSE(CheckEncodable(SweepRequest{256, 0.1}).ok());
  EXPECT_FALSE(CheckEncodable(SweepRequest{-1, 0.1}).ok());
  EXPECT_FALSE(CheckEncodable(SweepReadings{0, 23, std::vector<SonarReading>(3)}).ok());
  EXPECT_FALSE(CheckEncodable(SweepReadings{22, 23, std::vector<SonarReading>(2)}).ok());
  EXPECT_EQ(CheckEncodable(SweepReadings{0, 300, {}}).error().code, ErrorCode::kInvalidArgument);
}

TEST(CodecTest, SplitSweepCoversEveryReadingInOrder) {
  std::vector<SonarReading> readings;
  for (int i = 0; i < kSweepReadings; ++i) {
    readings.push_back(testing::WireReading(0, i + 1, WirePose(i, 0, 150 * i), 1000 * i));
  }
  const std::vector<SweepReadings> parts = SplitSweep(readings);
  ASSERT_EQ(parts.size(), 12u);  // ceil(23 / 2)
  std::vector<SonarReading> joined;
  for (const SweepReadings& p : parts) {
    EXPECT_EQ(p.total, kSweepReadings);
    EXPECT_EQ(p.first_index, static_cast<int>(joined.size()));
    EXPECT_TRUE(CheckEncodable(p).ok());
    EXPECT_LE(Encode(p).size(), kMaxPayloadSize);
    joined.insert(joined.end(), p.readings.begin(), p.readings.end());
  }
  EXPECT_EQ(joined, readings);
  EXPECT_EQ(SplitSweep({}).size(), 1u);
  EXPECT_TRUE(SplitSweep({}).front().readings.empty());
}

TEST(MessagesTest, TypesNamesAndReliability) {
  for (const Message& m : SampleMessages()) {
    const MessageType t = TypeOf(m);
    EXPECT_EQ(ToMessageType(static_cast<std::uint8_t>(t)), t);
    EXPECT_STRNE(ToString(t), "UNKNOWN");
    const bool status = t == MessageType::kBatteryReport || t == MessageType::kTachoReport;
    const bool best_effort = t == MessageType::kHeartbeat || t == MessageType::kAck || status;
    EXPECT_EQ(IsStatusReport(t), status) << ToString(t);
    EXPECT_EQ(IsReliable(t), !best_effort) << ToString(t);
  }
  EXPECT_FALSE(ToMessageType(0x00));
  EXPECT_FALSE(ToMessageType(0x06));
  EXPECT_FALSE(ToMessageType(0xFF));
  EXPECT_STREQ(ToString(MessageType::kMoveTo), "MOVE_TO");
}

TEST(MessagesTest, CommandNumbersOfCommandsAndReplies) {
  for (const Message& m : SampleMessages()) {
    const MessageType t = TypeOf(m);
    const bool numbered = IsCommand(t) || t == MessageType::kMoveResult ||
                          t == MessageType::kPoseReport || t == MessageType::kSweepReadings ||
                          t == MessageType::kReading || t == MessageType::kError;
    EXPECT_EQ(CommandOf(WithCommand(m, 4242)), numbered ? 4242 : 0) << ToString(t);
  }
  EXPECT_TRUE(Answers(MoveResult{MoveOutcome::kStopped, {}, 5}, MessageType::kMoveTo, 5));
  EXPECT_FALSE(Answers(MoveResult{MoveOutcome::kStopped, {}, 4}, MessageType::kMoveTo, 5));
  EXPECT_TRUE(Answers(ErrorMessage{ErrorKind::kBusy, "", 5}, MessageType::kMoveTo, 5));
  EXPECT_FALSE(Answers(PoseReport{{}, 5}, MessageType::kMoveTo, 5));
  EXPECT_TRUE(Answers(PoseReport{{}, 6}, MessageType::kStop, 6));
  EXPECT_TRUE(Answers(SweepReadings{0, 0, {}, 7}, MessageType::kSweepRequest, 7));
  EXPECT_STREQ(ToString(MoveOutcome::kWatchdog), "stopped by the watchdog");
  EXPECT_STREQ(ToString(ErrorKind::kNotAuthorised), "not authorised");
}

}  // namespace
}  // namespace nxtmap::protocol
