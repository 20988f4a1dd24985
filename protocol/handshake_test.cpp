// The handshake over a Connection (README "Handshake and version refusal"): a major
// version mismatch is refused, and named, on both sides.

#include "protocol/connection.h"

#include <gtest/gtest.h>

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

// A peer of protocol 2 (frames with version byte 2) meeting a robot of protocol 1.
TEST(ConnectionTest, VersionMismatchIsRefusedOnBothSides) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection robot(*a, clock, FastOptions());
  Result<Hello> robot_result = MakeError(ErrorCode::kInternal, "not run");
  std::thread robot_thread([&] {
    HelloAck ack;
    robot_result = AcceptHandshake(robot, ack, std::chrono::seconds(5));
  });
  // The future server: sends a v2 Hello, acks whatever reliable frame comes back.
  const Bytes hello = EncodeFrame({2, static_cast<std::uint8_t>(MessageType::kHello), 0, 0,
                                   kFlagAckRequested},
                                  Encode(Hello{2, 3, "future"}));
  ASSERT_TRUE(b->WriteAll(hello, milliseconds(100)).ok());
  FrameParser parser(2);
  std::optional<ErrorMessage> refusal;
  bool hello_acked = false;
  const TimePoint deadline = clock.Now() + std::chrono::seconds(5);
  Bytes buf(256);
  std::uint8_t seq = 1;
  while ((!refusal || !hello_acked) && clock.Now() < deadline) {
    Result<std::size_t> n = b->ReadSome(buf, milliseconds(50));
    ASSERT_TRUE(n.ok());
    parser.Feed(std::span(buf).first(*n));
    while (std::optional<Frame> f = parser.Next()) {
      if (f->header.type == static_cast<std::uint8_t>(MessageType::kAck) && f->header.ack == 0) {
        hello_acked = true;
      }
      if (f->header.type == static_cast<std::uint8_t>(MessageType::kError)) {
        Result<Message> e = Decode(MessageType::kError, f->payload());
        ASSERT_TRUE(e.ok());
        refusal = std::get<ErrorMessage>(*e);
        const Bytes ack = EncodeFrame({2, static_cast<std::uint8_t>(MessageType::kAck), seq++,
                                       f->header.seq, kFlagHasAck}, {});
        ASSERT_TRUE(b->WriteAll(ack, milliseconds(100)).ok());
      }
    }
  }
  robot_thread.join();
  ASSERT_TRUE(refusal.has_value());
  EXPECT_TRUE(hello_acked);
  EXPECT_EQ(refusal->kind, ErrorKind::kVersionMismatch);
  EXPECT_NE(refusal->text.find("1.1"), std::string::npos) << refusal->text;
  EXPECT_NE(refusal->text.find("2.3"), std::string::npos) << refusal->text;
  ASSERT_FALSE(robot_result.ok());
  EXPECT_EQ(robot_result.error().code, ErrorCode::kProtocol);
  EXPECT_NE(robot_result.error().message.find("2.3"), std::string::npos);
  EXPECT_NE(robot_result.error().message.find("1.1"), std::string::npos);
  EXPECT_EQ(robot_result.error().message.find("not acknowledged"), std::string::npos)
      << robot_result.error().message;
}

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
  EXPECT_NE(r.error().message.find("1.1"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("3.1"), std::string::npos) << r.error().message;
  ASSERT_FALSE(robot_result.ok());
  EXPECT_EQ(robot_result.error().code, ErrorCode::kProtocol);
}

}  // namespace
}  // namespace nxtmap::protocol
