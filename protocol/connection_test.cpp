#include "protocol/connection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

#include "common/fake_clock.h"
#include "common/memory_stream.h"
#include "common/rng.h"
#include "protocol/codec.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

using std::chrono::milliseconds;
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

// A peer that never answers: reads return nothing at once (so a FakeClock is advanced by
// the Connection), writes are recorded.
class SilentStream final : public ByteStream {
 public:
  Result<std::size_t> ReadSome(std::span<std::uint8_t>, Duration) override { return std::size_t{0}; }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration) override {
    written.emplace_back(bytes.begin(), bytes.end());
    return Status::Ok();
  }
  void Close() override {}
  bool IsOpen() const override { return true; }
  std::string Describe() const override { return "silent"; }
  std::vector<Bytes> written;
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

ConnectionOptions FastOptions() {
  ConnectionOptions o;
  o.initial_rto = milliseconds(20);
  o.min_rto = milliseconds(10);
  o.max_rto = milliseconds(60);
  o.max_tries = 12;
  o.heartbeat_interval = milliseconds(200);
  return o;
}

// The robot's side in these tests: answers commands until Stop.
void ServeRobot(Connection& robot, std::vector<MoveTo>* moves, Status* result) {
  for (;;) {
    Result<std::optional<Message>> got = robot.Receive(std::chrono::seconds(10));
    if (!got.ok()) {
      *result = got.error();
      return;
    }
    if (!got->has_value()) {
      *result = MakeError(ErrorCode::kTimeout, "robot: nothing received");
      return;
    }
    const Message& m = **got;
    Status s;
    if (const auto* move = std::get_if<MoveTo>(&m)) {
      moves->push_back(*move);
      s = robot.SendReliable(MoveResult{MoveOutcome::kArrived, move->target});
    } else if (std::holds_alternative<GetPose>(m)) {
      s = robot.SendReliable(PoseReport{WirePose(1, 2, 3)});
    } else if (const auto* sweep = std::get_if<SweepRequest>(&m)) {
      std::vector<SonarReading> readings;
      for (int i = 0; i < sweep->count; ++i) {
        readings.push_back(testing::WireReading(150 * i, i % 3 == 0 ? std::nullopt : std::optional(i),
                                                WirePose(i, -i, 0)));
      }
      s = SendSweep(robot, readings);
    } else if (std::holds_alternative<Stop>(m)) {
      s = robot.SendReliable(PoseReport{WirePose(0, 0, 0)});
      // Stay a little so the last ack can arrive before the stream goes.
      (void)robot.Receive(milliseconds(100));
      *result = s;
      return;
    }
    if (!s.ok()) {
      *result = s;
      return;
    }
  }
}

TEST(ConnectionTest, SessionExchangeOverMemoryStreams) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection server(*a, clock, FastOptions());
  Connection robot(*b, clock, FastOptions());
  std::vector<MoveTo> moves;
  Status robot_status;
  std::thread robot_thread([&] {
    HelloAck ack;
    ack.name = "robot";
    Result<Hello> hello = AcceptHandshake(robot, ack, std::chrono::seconds(5));
    if (!hello.ok()) {
      robot_status = hello.error();
      return;
    }
    ServeRobot(robot, &moves, &robot_status);
  });

  Result<HelloAck> ack = Handshake(server, Hello{1, 0, "server"}, std::chrono::seconds(5));
  ASSERT_TRUE(ack.ok()) << ack.error().ToString();
  EXPECT_EQ(ack->name, "robot");
  Result<Message> pose = Request(server, GetPose{}, MessageType::kPoseReport, std::chrono::seconds(5));
  ASSERT_TRUE(pose.ok()) << pose.error().ToString();
  EXPECT_EQ(std::get<PoseReport>(*pose).odom_pose, WirePose(1, 2, 3));
  Result<std::vector<SonarReading>> sweep = RequestSweep(server, SweepRequest{}, std::chrono::seconds(5));
  ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
  ASSERT_EQ(sweep->size(), 23u);
  EXPECT_FALSE((*sweep)[0].range_m.has_value());
  EXPECT_EQ((*sweep)[22].bearing_rad, testing::Ddeg(150 * 22));
  Result<Message> moved = Request(server, MoveTo{WirePose(500, 0, 0)}, MessageType::kMoveResult,
                                  std::chrono::seconds(5));
  ASSERT_TRUE(moved.ok()) << moved.error().ToString();
  Result<Message> wrong = Request(server, GetPose{}, MessageType::kMoveResult, std::chrono::seconds(5));
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().code, ErrorCode::kProtocol);
  EXPECT_NE(wrong.error().message.find("POSE_REPORT"), std::string::npos);
  ASSERT_TRUE(Request(server, Stop{}, MessageType::kPoseReport, std::chrono::seconds(5)).ok());
  robot_thread.join();
  EXPECT_TRUE(robot_status.ok()) << robot_status.error().ToString();
  EXPECT_EQ(server.state(), LinkState::kConnected);
  EXPECT_EQ(server.stats().crc_errors, 0u);
  EXPECT_GT(server.stats().smoothed_rtt_s, 0.0);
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

TEST(ConnectionTest, DeadPeerEndsInTimeoutWithinMaxTriesTimesMaxRto) {
  SilentStream silent;
  FakeClock clock;
  ConnectionOptions options;  // defaults: 300 ms initial, 5 tries, 1 s max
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

TEST(ConnectionTest, PeerThatAcksButNeverRepliesTimesOut) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection server(*a, clock, FastOptions());
  Connection robot(*b, clock, FastOptions());
  std::atomic<bool> done{false};
  std::thread robot_thread([&] {
    while (!done) (void)robot.Receive(milliseconds(10));  // acks, answers nothing
  });
  Result<Message> r = Request(server, GetPose{}, MessageType::kPoseReport, milliseconds(300));
  done = true;
  robot_thread.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kTimeout);
  EXPECT_NE(r.error().message.find("POSE_REPORT"), std::string::npos);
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
  const Bytes first = EncodeFrame({1, type, 77, 0, kFlagAckRequested}, payload);
  const Bytes again = EncodeFrame({1, type, 77, 0, kFlagAckRequested | kFlagRetransmit}, payload);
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
  SilentStream silent;
  FakeClock clock;
  Connection c(silent, clock);  // heartbeat 1 s, stale 2 s, lost 5 s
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
  const Bytes hb = EncodeFrame({1, static_cast<std::uint8_t>(MessageType::kHeartbeat), 0, 0, 0},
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

TEST(ConnectionTest, FrameTapSeesBothDirections) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection c(*a, clock);
  std::vector<std::pair<FrameDirection, Bytes>> seen;
  c.SetFrameTap([&](FrameDirection d, TimePoint, std::span<const std::uint8_t> bytes) {
    seen.emplace_back(d, Bytes(bytes.begin(), bytes.end()));
  });
  ASSERT_TRUE(c.SendBestEffort(Heartbeat{9}).ok());
  const Bytes in = EncodeFrame({1, static_cast<std::uint8_t>(MessageType::kHeartbeat), 5, 0, 0},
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
  EXPECT_NE(refusal->text.find("1.0"), std::string::npos) << refusal->text;
  EXPECT_NE(refusal->text.find("2.3"), std::string::npos) << refusal->text;
  ASSERT_FALSE(robot_result.ok());
  EXPECT_EQ(robot_result.error().code, ErrorCode::kProtocol);
  EXPECT_NE(robot_result.error().message.find("2.3"), std::string::npos);
  EXPECT_NE(robot_result.error().message.find("1.0"), std::string::npos);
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
  EXPECT_NE(r.error().message.find("1.0"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("3.1"), std::string::npos) << r.error().message;
  ASSERT_FALSE(robot_result.ok());
  EXPECT_EQ(robot_result.error().code, ErrorCode::kProtocol);
}

TEST(ConnectionTest, UnencodableMessagesAreRefusedBeforeSending) {
  SilentStream silent;
  FakeClock clock;
  Connection c(silent, clock);
  Status s = c.Send(SweepReadings{0, 23, std::vector<SonarReading>(5)});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(silent.written.empty());
}

// The robot's frames, all read at once, then nothing, at once (so a FakeClock is advanced
// by the Connection's waits). Raises `cancel`, when given, once the clock reaches
// `cancel_at`, as a Ctrl-C would in the middle of a wait.
class ScriptedPeer final : public ByteStream {
 public:
  ScriptedPeer(const FakeClock& clock, Bytes script) : clock_(clock), script_(std::move(script)) {}
  void CancelAt(std::atomic<bool>* cancel, TimePoint at) {
    cancel_ = cancel;
    cancel_at_ = at;
  }
  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration) override {
    if (cancel_ != nullptr && clock_.Now() >= cancel_at_) cancel_->store(true);
    const std::size_t n = std::min(out.size(), script_.size() - read_);
    std::copy_n(script_.begin() + static_cast<std::ptrdiff_t>(read_), n, out.begin());
    read_ += n;
    return n;
  }
  Status WriteAll(std::span<const std::uint8_t>, Duration) override { return Status::Ok(); }
  void Close() override {}
  bool IsOpen() const override { return true; }
  std::string Describe() const override { return "scripted"; }

 private:
  const FakeClock& clock_;
  Bytes script_;
  std::size_t read_ = 0;
  std::atomic<bool>* cancel_ = nullptr;
  TimePoint cancel_at_;
};

// What a robot sends: the ack of the server's first command (seq 0), then `replies`.
Bytes AckThenReplies(const std::vector<Message>& replies) {
  Bytes script =
      EncodeFrame({1, static_cast<std::uint8_t>(MessageType::kAck), 0, 0, kFlagHasAck}, {});
  std::uint8_t seq = 1;
  for (const Message& m : replies) {
    const Bytes frame = EncodeFrame(
        {1, static_cast<std::uint8_t>(TypeOf(m)), seq++, 0, kFlagAckRequested}, Encode(m));
    script.insert(script.end(), frame.begin(), frame.end());
  }
  return script;
}

TEST(RequestTest, CancelledWaitEndsWithinOnePollInterval) {
  FakeClock clock;
  ScriptedPeer peer(clock, AckThenReplies({}));
  std::atomic<bool> cancel{false};
  const TimePoint start = clock.Now();
  peer.CancelAt(&cancel, start + milliseconds(200));
  Connection c(peer, clock);
  Result<Message> r =
      Request(c, MoveTo{WirePose(300, 0, 0)}, MessageType::kMoveResult, std::chrono::seconds(60),
              &cancel);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
  EXPECT_EQ(r.error().message,
            "stopped on request while waiting for MOVE_RESULT reply to MOVE_TO within 60000 ms");
  EXPECT_GE(clock.Now() - start, milliseconds(200));
  EXPECT_LE(clock.Now() - start, milliseconds(200) + kCancelPollInterval);
}

TEST(RequestTest, CancelledSweepSaysHowManyReadingsWereIn) {
  FakeClock clock;
  const std::vector<SonarReading> three(3, testing::WireReading(0, 40, WirePose(0, 0, 0)));
  ScriptedPeer peer(clock, AckThenReplies({SweepReadings{0, 23, three}}));
  std::atomic<bool> cancel{false};
  peer.CancelAt(&cancel, clock.Now() + milliseconds(100));
  Connection c(peer, clock);
  Result<std::vector<SonarReading>> r =
      RequestSweep(c, SweepRequest{}, std::chrono::seconds(120), &cancel);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
  EXPECT_NE(r.error().message.find("(3 of 23 in)"), std::string::npos) << r.error().message;
}

// A flag that is never raised changes nothing: the reply gets through, and a silent robot
// times out at exactly the timeout, as without a flag.
TEST(RequestTest, UnraisedFlagLeavesRepliesAndTimeoutsAsWithout) {
  std::atomic<bool> never{false};
  {
    FakeClock clock;
    ScriptedPeer peer(clock, AckThenReplies({PoseReport{WirePose(1, 2, 3)}}));
    Connection c(peer, clock);
    Result<Message> r = Request(c, GetPose{}, MessageType::kPoseReport, milliseconds(700), &never);
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    EXPECT_EQ(std::get<PoseReport>(*r).odom_pose, WirePose(1, 2, 3));
  }
  for (const std::atomic<bool>* cancel : {static_cast<const std::atomic<bool>*>(nullptr),
                                          static_cast<const std::atomic<bool>*>(&never)}) {
    FakeClock clock;
    ScriptedPeer peer(clock, AckThenReplies({}));
    Connection c(peer, clock);
    const TimePoint start = clock.Now();
    Result<Message> r = Request(c, GetPose{}, MessageType::kPoseReport, milliseconds(700), cancel);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kTimeout);
    EXPECT_EQ(r.error().message, "no POSE_REPORT reply to GET_POSE within 700 ms");
    EXPECT_EQ(clock.Now() - start, milliseconds(700));
  }
}

}  // namespace
}  // namespace nxtmap::protocol
