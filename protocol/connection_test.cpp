// The Connection itself (README "Reliability", "Heartbeats and liveness"): commands get
// through exactly once over a lossy link, a dead peer ends in a timeout, duplicates are
// acknowledged but not delivered, heartbeats and the link state, the frame tap, and
// messages refused before sending. The request helpers are in request_test.cpp, the
// handshake in handshake_test.cpp.

#include "protocol/connection.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "common/fake_clock.h"
#include "common/memory_stream.h"
#include "common/rng.h"
#include "protocol/codec.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/test_messages.h"
#include "protocol/testing/connection_fixtures.h"
#include "protocol/testing/scripted_stream.h"

namespace nxtmap::protocol {
namespace {

using std::chrono::milliseconds;
using testing::FastOptions;
using testing::ScriptedStream;
using testing::ServeRobot;
using testing::WirePose;
using Bytes = std::vector<std::uint8_t>;

// A ByteStream shim that passes, drops or corrupts each written frame (Connection writes
// one frame per WriteAll), deciding with its own seeded Rng.
class LossyStream final : public ByteStream {
 public:
  LossyStream(ByteStream& inner, std::uint64_t seed, double drop, double corrupt)
      : inner_(inner), rng_(seed), drop_(drop), corrupt_(corrupt) {}

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    return inner_.ReadSome(out, timeout);
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override {
    const double u = rng_.Uniform();
    if (u < drop_) {
      ++dropped;
      return Status::Ok();
    }
    Bytes copy(bytes.begin(), bytes.end());
    if (u < drop_ + corrupt_ && copy.size() > 2) {
      const std::size_t byte = 1 + rng_.UniformIndex(copy.size() - 2);
      copy[byte] ^= static_cast<std::uint8_t>(1u << rng_.UniformIndex(8));
      ++corrupted;
    }
    return inner_.WriteAll(copy, timeout);
  }
  void Close() override { inner_.Close(); }
  bool IsOpen() const override { return inner_.IsOpen(); }
  std::string Describe() const override { return "lossy " + inner_.Describe(); }

  int dropped = 0, corrupted = 0;

 private:
  ByteStream& inner_;
  Rng rng_;
  double drop_, corrupt_;
};

std::vector<Frame> ParseAll(const std::vector<Bytes>& frames) {
  FrameParser parser;
  std::vector<Frame> out;
  for (const Bytes& b : frames) {
    parser.Feed(b);
    while (std::optional<Frame> f = parser.Next()) out.push_back(*f);
  }
  return out;
}

TEST(ConnectionTest, CommandsGetThroughExactlyOnceOverALossyLink) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  LossyStream lossy_a(*a, 1, 0.15, 0.05), lossy_b(*b, 2, 0.15, 0.05);
  SteadyClock clock;
  Connection server(lossy_a, clock, FastOptions());
  Connection robot(lossy_b, clock, FastOptions());
  std::vector<MoveTo> moves;
  Status robot_status;
  std::atomic<bool> robot_done{false};
  std::thread robot_thread([&] {
    ServeRobot(robot, &moves, &robot_status);
    robot_done = true;
  });

  std::vector<MoveTo> sent;
  for (int i = 0; i < 40; ++i) {
    const MoveTo move{WirePose(100 * i, -10 * i, 10 * i)};
    sent.push_back(move);
    Result<Message> r = Request(server, move, MessageType::kMoveResult, std::chrono::seconds(10));
    ASSERT_TRUE(r.ok()) << "move " << i << ": " << r.error().ToString();
    EXPECT_EQ(std::get<MoveResult>(*r).odom_pose, move.target) << "move " << i;
  }
  Result<Message> stop = Request(server, Stop{}, MessageType::kPoseReport, std::chrono::seconds(10));
  ASSERT_TRUE(stop.ok()) << stop.error().ToString();
  // Keep acknowledging until the robot is done: our ack of its last reply may be lost.
  while (!robot_done) ASSERT_TRUE(server.Receive(milliseconds(10)).ok());
  robot_thread.join();
  EXPECT_TRUE(robot_status.ok()) << robot_status.error().ToString();
  EXPECT_EQ(moves, sent);  // each exactly once, in order
  EXPECT_GT(lossy_a.dropped + lossy_b.dropped, 0);
  EXPECT_GT(lossy_a.corrupted + lossy_b.corrupted, 0);
  EXPECT_GT(server.stats().retransmits + robot.stats().retransmits, 0u);
  EXPECT_GT(server.stats().crc_errors + robot.stats().crc_errors + server.stats().framing_errors +
                robot.stats().framing_errors,
            0u);
}

TEST(ConnectionTest, WithATryLimitADeadPeerEndsInTimeoutWithinMaxTriesTimesMaxRto) {
  ScriptedStream silent;
  FakeClock clock;
  ConnectionOptions options;  // 1 s max
  options.initial_rto = milliseconds(300);
  options.max_tries = 5;
  Connection c(silent, clock, options);
  const TimePoint start = clock.Now();
  Status s = c.SendReliable(MoveTo{WirePose(1000, 0, 0)});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kTimeout);
  EXPECT_NE(s.error().message.find("MOVE_TO"), std::string::npos);
  EXPECT_NE(s.error().message.find("5 tries"), std::string::npos);
  EXPECT_EQ(clock.Now() - start, milliseconds(3900));  // 300 + 600 + 1000 + 1000 + 1000
  EXPECT_LE(clock.Now() - start, options.max_tries * options.max_rto);
  const std::vector<Frame> frames = ParseAll(silent.written);
  int moves = 0;
  for (const Frame& f : frames) {
    if (f.header.type != static_cast<std::uint8_t>(MessageType::kMoveTo)) continue;
    EXPECT_EQ(f.header.seq, frames[0].header.seq);  // the same seq every time
    EXPECT_EQ(f.header.retransmit(), moves > 0);
    EXPECT_TRUE(f.header.ack_requested());
    ++moves;
  }
  EXPECT_EQ(moves, 5);
  EXPECT_EQ(c.stats().retransmits, 4u);
  EXPECT_EQ(c.state(), LinkState::kConnecting);
}

// The default: a frame is never given up while the link lives; only a link silent for
// lost_after ends the send.
TEST(ConnectionTest, ByDefaultASendIsGivenUpOnlyWhenTheLinkIsLost) {
  ScriptedStream silent;
  FakeClock clock;
  ConnectionOptions options;  // lost after 5 s
  options.initial_rto = milliseconds(300);
  Connection c(silent, clock, options);
  const TimePoint start = clock.Now();
  Status s = c.SendReliable(MoveTo{WirePose(1000, 0, 0)});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kTimeout);
  EXPECT_NE(s.error().message.find("link lost"), std::string::npos) << s.error().message;
  EXPECT_GE(clock.Now() - start, options.lost_after);
  EXPECT_LE(clock.Now() - start, options.lost_after + options.heartbeat_interval);
  int moves = 0;
  for (const Frame& f : ParseAll(silent.written)) {
    if (f.header.type == static_cast<std::uint8_t>(MessageType::kMoveTo)) ++moves;
  }
  EXPECT_EQ(moves, 7);  // at 0, 0.3, 0.9, 1.9, 2.9, 3.9 and 4.9 s: past a limit of 5 tries
  EXPECT_EQ(c.state(), LinkState::kLost);
}

// A reply that arrived acknowledges its command even when every ACK was lost.
TEST(ConnectionTest, AnAnswerAcknowledgesTheCommandWhenItsAckIsLost) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  FakeClock clock;
  Connection server(*a, clock);
  // The robot's answer is already on its way; no ACK ever comes.
  PoseReport report{WirePose(10, 20, 0)};
  report.command = 7;
  const Bytes reply = EncodeFrame(
      {kProtocolMajor, static_cast<std::uint8_t>(MessageType::kPoseReport), 0, 0, kFlagAckRequested},
      Encode(report));
  ASSERT_TRUE(b->WriteAll(reply, milliseconds(100)).ok());
  SendOptions send;
  send.answered = [](const Message& m) { return Answers(m, MessageType::kGetPose, 7); };
  GetPose ask;
  ask.command = 7;
  const TimePoint start = clock.Now();
  ASSERT_TRUE(server.SendReliable(ask, send).ok());
  EXPECT_LT(clock.Now() - start, milliseconds(300));  // before its first retransmission
  Result<std::optional<Message>> got = server.Receive(milliseconds(0));
  ASSERT_TRUE(got.ok() && got->has_value());
  EXPECT_EQ(std::get<PoseReport>(**got), report);
}

// HELLO is resent for as long as the connect time allows, however many sends are lost,
// and a HELLO_ACK whose ACK never came still completes the handshake.
TEST(ConnectionTest, HelloIsRetriedWithinTheConnectTime) {
  ScriptedStream silent;
  FakeClock clock;
  ConnectionOptions options;
  options.initial_rto = milliseconds(300);
  options.lost_after = milliseconds(2000);  // shorter than the connect time: not used for HELLO
  Connection c(silent, clock, options);
  const TimePoint start = clock.Now();
  Result<HelloAck> r = Handshake(c, Hello{}, std::chrono::seconds(20));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(clock.Now() - start, std::chrono::seconds(20));
  int hellos = 0;
  for (const Frame& f : ParseAll(silent.written)) {
    if (f.header.type == static_cast<std::uint8_t>(MessageType::kHello)) ++hellos;
  }
  EXPECT_GE(hellos, 20);  // 300, 600, then every 1 s
  EXPECT_NE(r.error().message.find("1.x"), std::string::npos) << r.error().message;
}

TEST(ConnectionTest, PeerThatGoesAwayIsDisconnected) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection server(*a, clock, FastOptions());
  b->Close();
  Result<std::optional<Message>> r = server.Receive(milliseconds(100));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDisconnected);
}

TEST(ConnectionTest, RetransmittedCommandIsAcknowledgedButNotDeliveredTwice) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection robot(*a, clock);
  const Bytes payload = Encode(MoveTo{WirePose(10, 20, 30)});
  const std::uint8_t type = static_cast<std::uint8_t>(MessageType::kMoveTo);
  const Bytes first = EncodeFrame({kProtocolMajor, type, 77, 0, kFlagAckRequested}, payload);
  const Bytes again = EncodeFrame({kProtocolMajor, type, 77, 0, kFlagAckRequested | kFlagRetransmit}, payload);
  ASSERT_TRUE(b->WriteAll(first, milliseconds(100)).ok());
  ASSERT_TRUE(b->WriteAll(again, milliseconds(100)).ok());
  ASSERT_TRUE(b->WriteAll(again, milliseconds(100)).ok());
  Result<std::optional<Message>> got = robot.Receive(milliseconds(200));
  ASSERT_TRUE(got.ok() && got->has_value());
  EXPECT_TRUE(std::holds_alternative<MoveTo>(**got));
  got = robot.Receive(milliseconds(50));
  ASSERT_TRUE(got.ok());
  EXPECT_FALSE(got->has_value());
  EXPECT_EQ(robot.stats().duplicates, 2u);
  // Three acks of seq 77 came back.
  std::vector<Bytes> replies(1, Bytes(1024));
  Result<std::size_t> n = b->ReadSome(replies[0], milliseconds(100));
  ASSERT_TRUE(n.ok());
  replies[0].resize(*n);
  int acks = 0;
  for (const Frame& f : ParseAll(replies)) {
    if (f.header.type == static_cast<std::uint8_t>(MessageType::kAck)) {
      EXPECT_TRUE(f.header.has_ack());
      EXPECT_EQ(f.header.ack, 77);
      ++acks;
    }
  }
  EXPECT_EQ(acks, 3);
}

TEST(ConnectionTest, HeartbeatsWhenIdleAndLinkStateFromTheLastValidFrame) {
  ScriptedStream silent;
  FakeClock clock;
  ConnectionOptions options;  // stale 2 s, lost 5 s
  options.heartbeat_interval = milliseconds(1000);
  Connection c(silent, clock, options);
  EXPECT_EQ(c.state(), LinkState::kConnecting);
  Result<std::optional<Message>> r = c.Receive(milliseconds(3500));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->has_value());
  const std::vector<Frame> frames = ParseAll(silent.written);
  ASSERT_EQ(frames.size(), 3u);  // at 1, 2 and 3 s
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].header.type, static_cast<std::uint8_t>(MessageType::kHeartbeat));
    EXPECT_FALSE(frames[i].header.ack_requested());
    EXPECT_EQ(frames[i].header.seq, i);
    Result<Message> hb = Decode(MessageType::kHeartbeat, frames[i].payload());
    ASSERT_TRUE(hb.ok());
    EXPECT_EQ(std::get<Heartbeat>(*hb).uptime_ms, 1000 * (i + 1));
  }
  clock.Advance(milliseconds(1500));
  EXPECT_EQ(c.state(), LinkState::kLost);
}

TEST(ConnectionTest, StaleThenLostAfterThePeerFallsSilent) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  FakeClock clock;
  Connection c(*a, clock);
  const Bytes hb = EncodeFrame({kProtocolMajor, static_cast<std::uint8_t>(MessageType::kHeartbeat), 0, 0, 0},
                               Encode(Heartbeat{1}));
  ASSERT_TRUE(b->WriteAll(hb, milliseconds(100)).ok());
  ASSERT_TRUE(c.Poll().ok());
  EXPECT_EQ(c.state(), LinkState::kConnected);
  clock.Advance(milliseconds(2000));
  EXPECT_EQ(c.state(), LinkState::kStale);
  clock.Advance(milliseconds(3000));
  EXPECT_EQ(c.state(), LinkState::kLost);
  ASSERT_TRUE(b->WriteAll(hb, milliseconds(100)).ok());
  ASSERT_TRUE(c.Poll().ok());
  EXPECT_EQ(c.state(), LinkState::kConnected);
}

// The state handler hears each change once, when it happens: a Receive that waits through
// a silence ends its waits at the moments the link turns stale and lost, not at its end.
TEST(ConnectionTest, TheStateHandlerHearsEachChangeAsItHappens) {
  ScriptedStream peer(EncodeFrame(
      {kProtocolMajor, static_cast<std::uint8_t>(MessageType::kHeartbeat), 0, 0, 0}, Encode(Heartbeat{1})));
  FakeClock clock;
  // Heartbeats far apart, so no heartbeat wakes the wait at the moments of change: only
  // the state's own deadlines can.
  ConnectionOptions options;
  options.heartbeat_interval = std::chrono::milliseconds(10000);
  Connection c(peer, clock, options);
  std::vector<std::pair<LinkState, TimePoint>> heard;
  c.SetStateHandler([&](LinkState s) { heard.push_back({s, clock.Now()}); });
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0].first, LinkState::kConnecting);
  ASSERT_TRUE(c.Poll().ok());
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_EQ(heard[1].first, LinkState::kConnected);
  ASSERT_TRUE(c.Receive(milliseconds(0))->has_value());  // the heartbeat itself
  const auto proof = clock.Now();
  // Silence for 6 s inside one Receive.
  Result<std::optional<Message>> r = c.Receive(milliseconds(6000));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->has_value());
  ASSERT_EQ(heard.size(), 4u);
  EXPECT_EQ(heard[2].first, LinkState::kStale);
  EXPECT_EQ(heard[2].second - proof, milliseconds(2000));
  EXPECT_EQ(heard[3].first, LinkState::kLost);
  EXPECT_EQ(heard[3].second - proof, milliseconds(5000));
  // Polling again with nothing new tells nothing.
  ASSERT_TRUE(c.Poll().ok());
  EXPECT_EQ(heard.size(), 4u);
}

TEST(ConnectionTest, FrameTapSeesBothDirections) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection c(*a, clock);
  std::vector<std::pair<FrameDirection, Bytes>> seen;
  c.SetFrameTap([&](FrameDirection d, TimePoint, std::span<const std::uint8_t> bytes) {
    seen.emplace_back(d, Bytes(bytes.begin(), bytes.end()));
  });
  ASSERT_TRUE(c.SendBestEffort(Heartbeat{9}).ok());
  const Bytes in = EncodeFrame({kProtocolMajor, static_cast<std::uint8_t>(MessageType::kHeartbeat), 5, 0, 0},
                               Encode(Heartbeat{7}));
  ASSERT_TRUE(b->WriteAll(in, milliseconds(100)).ok());
  Result<std::optional<Message>> got = c.Receive(milliseconds(200));
  ASSERT_TRUE(got.ok() && got->has_value());
  EXPECT_EQ(std::get<Heartbeat>(**got).uptime_ms, 7u);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].first, FrameDirection::kOutgoing);
  EXPECT_EQ(seen[1].first, FrameDirection::kIncoming);
  EXPECT_EQ(seen[1].second, in);
}

TEST(ConnectionTest, UnencodableMessagesAreRefusedBeforeSending) {
  ScriptedStream silent;
  FakeClock clock;
  Connection c(silent, clock);
  Status s = c.Send(SweepReadings{0, 23, std::vector<SonarReading>(5)});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(silent.written.empty());
}

// A session's counters over its reconnects: every count summed, the RTT the newest known.
TEST(ConnectionTest, LinkStatsOfTwoConnectionsSum) {
  LinkStats first;
  first.frames_sent = 10;
  first.crc_errors = 3;
  first.bad_payloads = 1;
  first.smoothed_rtt_s = 0.020;
  LinkStats second;
  second.frames_sent = 5;
  second.crc_errors = 4;
  second.version_errors = 2;
  LinkStats sum = first;
  sum += second;
  EXPECT_EQ(sum.frames_sent, 15u);
  EXPECT_EQ(sum.crc_errors, 7u);
  EXPECT_EQ(sum.bad_payloads, 1u);
  EXPECT_EQ(sum.version_errors, 2u);
  EXPECT_DOUBLE_EQ(sum.smoothed_rtt_s, 0.020);  // the second connection measured none
  second.smoothed_rtt_s = 0.005;
  sum += second;
  EXPECT_DOUBLE_EQ(sum.smoothed_rtt_s, 0.005);
}

}  // namespace
}  // namespace nxtmap::protocol
