// The handshake over a Connection (README "Handshake and version refusal"): a major
// version mismatch is refused, and named, on both sides.

#include "protocol/connection.h"

#include <gtest/gtest.h>

#include <set>
#include <thread>

#include "common/memory_stream.h"
#include "protocol/codec.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/testing/connection_fixtures.h"

namespace nxtmap::protocol {
namespace {

using std::chrono::milliseconds;
using testing::FastOptions;
using Bytes = std::vector<std::uint8_t>;

// A server of another major version meeting a robot of this one: an older one (version 1,
// whose frames carry CRC-16) and a newer one (3). The refusal goes out in the server's own
// framing, so that it can read it, and names both versions.
class VersionRefusalTest : public ::testing::TestWithParam<int> {};

TEST_P(VersionRefusalTest, IsRefusedOnBothSidesInThePeersFraming) {
  const auto major = static_cast<std::uint8_t>(GetParam());
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection robot(*a, clock, FastOptions());
  Result<Hello> robot_result = MakeError(ErrorCode::kInternal, "not run");
  std::thread robot_thread([&] {
    HelloAck ack;
    robot_result = AcceptHandshake(robot, ack, std::chrono::seconds(5));
  });
  // The other server: sends its Hello, acks whatever reliable frame comes back.
  const Bytes hello = EncodeFrame({major, static_cast<std::uint8_t>(MessageType::kHello), 0, 0,
                                   kFlagAckRequested},
                                  Encode(Hello{major, 3, "other"}));
  ASSERT_TRUE(b->WriteAll(hello, milliseconds(100)).ok());
  FrameParser parser(major);
  std::optional<ErrorMessage> refusal;
  bool hello_acked = false;
  std::set<int> versions_seen;
  const TimePoint deadline = clock.Now() + std::chrono::seconds(5);
  Bytes buf(256);
  std::uint8_t seq = 1;
  while ((!refusal || !hello_acked) && clock.Now() < deadline) {
    Result<std::size_t> n = b->ReadSome(buf, milliseconds(50));
    ASSERT_TRUE(n.ok());
    parser.Feed(std::span(buf).first(*n));
    while (std::optional<Frame> f = parser.Next()) {
      versions_seen.insert(f->header.version);
      if (f->header.type == static_cast<std::uint8_t>(MessageType::kAck) && f->header.ack == 0) {
        hello_acked = true;
      }
      if (f->header.type == static_cast<std::uint8_t>(MessageType::kError)) {
        Result<Message> e = Decode(MessageType::kError, f->payload());
        ASSERT_TRUE(e.ok());
        refusal = std::get<ErrorMessage>(*e);
        const Bytes ack = EncodeFrame({major, static_cast<std::uint8_t>(MessageType::kAck), seq++,
                                       f->header.seq, kFlagHasAck}, {});
        ASSERT_TRUE(b->WriteAll(ack, milliseconds(100)).ok());
      }
    }
  }
  robot_thread.join();
  ASSERT_TRUE(refusal.has_value());
  EXPECT_TRUE(hello_acked);
  EXPECT_EQ(versions_seen, std::set<int>{major});
  EXPECT_EQ(refusal->kind, ErrorKind::kVersionMismatch);
  const std::string theirs = std::to_string(major) + ".3";
  EXPECT_NE(refusal->text.find("2.2"), std::string::npos) << refusal->text;
  EXPECT_NE(refusal->text.find(theirs), std::string::npos) << refusal->text;
  ASSERT_FALSE(robot_result.ok());
  EXPECT_EQ(robot_result.error().code, ErrorCode::kProtocol);
  EXPECT_NE(robot_result.error().message.find(theirs), std::string::npos);
  EXPECT_NE(robot_result.error().message.find("2.2"), std::string::npos);
  EXPECT_EQ(robot_result.error().message.find("not acknowledged"), std::string::npos)
      << robot_result.error().message;
}

INSTANTIATE_TEST_SUITE_P(OlderAndNewer, VersionRefusalTest, ::testing::Values(1, 3));

TEST(ConnectionTest, ServerNamesBothVersionsWhenRefused) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection server(*a, clock, FastOptions());
  Connection robot(*b, clock, FastOptions());
  Result<Hello> robot_result = MakeError(ErrorCode::kInternal, "not run");
  std::thread robot_thread([&] {
    HelloAck ack;
    ack.major = 3;  // a robot of protocol 3
    ack.minor = 1;
    robot_result = AcceptHandshake(robot, ack, std::chrono::seconds(5));
  });
  Result<HelloAck> r = Handshake(server, Hello{}, std::chrono::seconds(5));
  robot_thread.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kProtocol);
  EXPECT_NE(r.error().message.find("2.2"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("3.1"), std::string::npos) << r.error().message;
}

// README "Growth": each side encodes for the lower of the two minors once the handshake is
// done: a 2.0 server gets 2.0's 17-byte reading records from a 2.2 robot.
TEST(ConnectionTest, EachSideEncodesForTheLowerMinor) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection server(*a, clock, FastOptions());
  Connection robot(*b, clock, FastOptions());
  EXPECT_EQ(robot.encode_minor(), kProtocolMinor);  // before the handshake: its own
  Result<Hello> robot_result = MakeError(ErrorCode::kInternal, "not run");
  std::thread robot_thread([&] { robot_result = AcceptHandshake(robot, HelloAck{}, std::chrono::seconds(5)); });
  Hello old;
  old.minor = 0;  // a 2.0 server
  Result<HelloAck> r = Handshake(server, old, std::chrono::seconds(5));
  robot_thread.join();
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_TRUE(robot_result.ok());
  EXPECT_EQ(robot.encode_minor(), 0);
  EXPECT_EQ(server.encode_minor(), kProtocolMinor);  // the robot's 2.2, capped at its own
  SonarReading reading;
  reading.range_m = 0.5;
  reading.more_echoes_m = {0.9};
  ASSERT_TRUE(robot.SendBestEffort(SweepReadings{0, 1, {reading}, 4}).ok());
  std::optional<SweepReadings> sweep;
  for (int i = 0; i < 10 && !sweep; ++i) {  // heartbeats are delivered too
    Result<std::optional<Message>> got = server.Receive(std::chrono::seconds(5));
    ASSERT_TRUE(got.ok() && got->has_value());
    if (const auto* s = std::get_if<SweepReadings>(&**got)) sweep = *s;
  }
  ASSERT_TRUE(sweep.has_value());
  ASSERT_EQ(sweep->readings.size(), 1u);
  EXPECT_TRUE(sweep->readings[0].more_echoes_m.empty());  // 2.0's record carries none
  robot.set_peer_minor(9);  // a later minor: capped at this side's
  EXPECT_EQ(robot.encode_minor(), kProtocolMinor);
}

}  // namespace
}  // namespace nxtmap::protocol
