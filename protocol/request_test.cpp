// The request helpers over a Connection (README "Session flow"): a whole session's
// exchange, a reply that never comes, and a wait cut short by a cancel flag.

#include "protocol/connection.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "common/fake_clock.h"
#include "common/memory_stream.h"
#include "protocol/codec.h"
#include "protocol/frame.h"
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

  Result<HelloAck> ack = Handshake(server, Hello{2, 0, "server"}, std::chrono::seconds(5));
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

// Raises `cancel` once `clock` reaches `at`, as a Ctrl-C would in the middle of a wait.
void CancelAt(ScriptedStream& peer, const FakeClock& clock, std::atomic<bool>* cancel, TimePoint at) {
  peer.SetReadHook([&clock, cancel, at] {
    if (clock.Now() >= at) cancel->store(true);
  });
}

// What a robot sends: the ack of the server's first command (seq 0), then `replies`.
Bytes AckThenReplies(const std::vector<Message>& replies) {
  Bytes script =
      EncodeFrame({kProtocolMajor, static_cast<std::uint8_t>(MessageType::kAck), 0, 0, kFlagHasAck}, {});
  std::uint8_t seq = 1;
  for (const Message& m : replies) {
    const Bytes frame = EncodeFrame(
        {kProtocolMajor, static_cast<std::uint8_t>(TypeOf(m)), seq++, 0, kFlagAckRequested},
        Encode(m));
    script.insert(script.end(), frame.begin(), frame.end());
  }
  return script;
}

TEST(RequestTest, CancelledWaitEndsWithinOnePollInterval) {
  FakeClock clock;
  ScriptedStream peer(AckThenReplies({}));
  std::atomic<bool> cancel{false};
  const TimePoint start = clock.Now();
  CancelAt(peer, clock, &cancel, start + milliseconds(200));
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
  const std::vector<SonarReading> two(2, testing::WireReading(0, 40, WirePose(0, 0, 0)));
  ScriptedStream peer(AckThenReplies({SweepReadings{0, 23, two}}));
  std::atomic<bool> cancel{false};
  CancelAt(peer, clock, &cancel, clock.Now() + milliseconds(100));
  Connection c(peer, clock);
  Result<std::vector<SonarReading>> r =
      RequestSweep(c, SweepRequest{}, std::chrono::seconds(120), &cancel);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
  EXPECT_NE(r.error().message.find("(2 of 23 in)"), std::string::npos) << r.error().message;
}

// A flag that is never raised changes nothing: the reply gets through, and a silent robot
// times out at exactly the timeout, as without a flag.
TEST(RequestTest, UnraisedFlagLeavesRepliesAndTimeoutsAsWithout) {
  std::atomic<bool> never{false};
  {
    FakeClock clock;
    ScriptedStream peer(AckThenReplies({PoseReport{WirePose(1, 2, 3)}}));
    Connection c(peer, clock);
    Result<Message> r = Request(c, GetPose{}, MessageType::kPoseReport, milliseconds(700), &never);
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    EXPECT_EQ(std::get<PoseReport>(*r).odom_pose, WirePose(1, 2, 3));
  }
  for (const std::atomic<bool>* cancel : {static_cast<const std::atomic<bool>*>(nullptr),
                                          static_cast<const std::atomic<bool>*>(&never)}) {
    FakeClock clock;
    ScriptedStream peer(AckThenReplies({}));
    Connection c(peer, clock);
    const TimePoint start = clock.Now();
    Result<Message> r = Request(c, GetPose{}, MessageType::kPoseReport, milliseconds(700), cancel);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kTimeout);
    EXPECT_EQ(r.error().message, "no POSE_REPORT reply to GET_POSE within 700 ms");
    EXPECT_EQ(clock.Now() - start, milliseconds(700));
  }
}

// Replies are matched by their command number: a late answer to an earlier command (sent
// again by a robot after a reconnect) is passed over, not taken for this one's.
TEST(RequestTest, AnswersToOtherCommandNumbersArePassedOver) {
  FakeClock clock;
  PoseReport stale{WirePose(9, 9, 9)};
  stale.command = 4;
  PoseReport ours{WirePose(1, 2, 3)};
  ours.command = 5;
  ScriptedStream peer(AckThenReplies({stale, ours}));
  Connection c(peer, clock);
  GetPose ask;
  ask.command = 5;
  Result<Message> r = Request(c, ask, MessageType::kPoseReport, milliseconds(700));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(std::get<PoseReport>(*r), ours);
}

// A sweep's frames sent twice (a robot re-delivering its reply) count once; an interrupted
// sweep (total below the count) returns the readings it has.
TEST(RequestTest, SweepFramesSentAgainCountOnceAndAShortTotalEndsTheSweep) {
  FakeClock clock;
  const std::vector<SonarReading> two(2, testing::WireReading(0, 40, WirePose(0, 0, 0)));
  std::vector<SonarReading> one(1, testing::WireReading(0, 90, WirePose(0, 0, 0)));
  const SweepReadings first{0, 3, two, 8}, again{0, 3, two, 8}, last{2, 3, one, 8};
  ScriptedStream peer(AckThenReplies({first, again, last}));
  Connection c(peer, clock);
  SweepRequest ask;
  ask.count = 23;
  ask.command = 8;
  Result<std::vector<SonarReading>> r = RequestSweep(c, ask, std::chrono::seconds(5));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->size(), 3u);  // interrupted after 3 of 23
  EXPECT_EQ((*r)[2].range_m, one[0].range_m);
}

}  // namespace
}  // namespace nxtmap::protocol
