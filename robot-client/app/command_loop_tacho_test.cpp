// The command loop's TACHO_REPORTs (protocol/README.md "What 2.2 adds"): one after the
// handshake and after every move and sweep, carrying what the drive's wheels turned; none
// to a server of minor 1, also one that takes a session over; none, and the drive asked
// once, when the drive cannot count.

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <optional>
#include <span>
#include <thread>
#include <vector>

#include "common/angle.h"
#include "common/fake_clock.h"
#include "common/memory_stream.h"
#include "protocol/frame_parser.h"
#include "robot-client/app/command_loop.h"
#include "robot-client/app/fake_hardware.h"
#include "robot-client/hardware/wheel_degrees.h"

namespace nxtmap::robot {
namespace {

using namespace std::chrono_literals;
using protocol::Message;
using protocol::MessageType;
using protocol::TachoReport;

constexpr Duration kTimeout = 5s;
// The fake drive's 56 mm wheels, 0.12 m apart.
constexpr double kWheelDiameterM = 0.056;
constexpr double kTrackWidthM = 0.12;
const double kTenCentimetresDeg = WheelDegreesForDistance(0.1, kWheelDiameterM);  // 204.6
constexpr double kToleranceDeg = 1.0;

// Frames read by one end, counted by their type byte as it is on the wire, so a frame is
// seen whether or not that end would decode and deliver it.
class FrameTypeCount {
 public:
  explicit FrameTypeCount(protocol::Connection& connection) {
    connection.SetFrameTap(
        [this](protocol::FrameDirection d, TimePoint, std::span<const std::uint8_t> bytes) {
          if (d != protocol::FrameDirection::kIncoming) return;
          protocol::FrameParser parser;
          parser.Feed(bytes);
          while (std::optional<protocol::Frame> f = parser.Next()) ++counts_[f->header.type];
        });
  }
  int of(MessageType type) const { return counts_[static_cast<std::uint8_t>(type)]; }

 private:
  std::array<int, 256> counts_{};
};

class CommandLoopTachoTest : public ::testing::Test {
 protected:
  // `takeover`: when the first link ends, the session goes on over a second one whose
  // HELLO the host has already read (robot_host.h), as in a takeover.
  void StartRobot(bool counts = true, std::optional<protocol::Hello> takeover = {}) {
    drive_.set_counts_supported(counts);
    robot_thread_ = std::thread([this, takeover] {
      CommandLoop loop(nullptr, {drive_, sonar_, robot_clock_, {}, {}, {}, {}, {}}, link_clock_,
                       RobotOptions{});
      protocol::Connection connection(*pipe_.second, link_clock_);
      loop.Attach(connection);
      Serve(loop);
      if (takeover) {
        protocol::Connection second(*takeover_pipe_.second, link_clock_);
        loop.Attach(second, takeover);
        Serve(loop);
        loop.Detach();
      }
      unavailable_ = loop.tacho().unavailable();
      sent_ = loop.tacho().sent();
    });
    server_.SetStatusHandler([this](const Message& m) {
      if (const auto* t = std::get_if<TachoReport>(&m)) reports_.push_back(*t);
    });
  }
  // Steps until the link ends or the test stops the robot.
  void Serve(CommandLoop& loop) {
    while (!stop_.load()) {
      if (!loop.Step()) break;
    }
  }
  void StopRobot() {
    stop_.store(true);
    pipe_.first->Close();
    takeover_pipe_.first->Close();
    if (robot_thread_.joinable()) robot_thread_.join();
  }
  void TearDown() override { StopRobot(); }

  void Handshake(std::uint8_t minor, std::uint32_t session_id = 0) {
    protocol::Hello hello{2, minor, "test", session_id};
    Result<protocol::HelloAck> ack = protocol::Handshake(server_, hello, kTimeout);
    ASSERT_TRUE(ack.ok()) << ack.error().ToString();
  }
  // Receives until `n` reports are in (or a second passes).
  void AwaitReports(std::size_t n) {
    for (int i = 0; i < 50 && reports_.size() < n; ++i) {
      ASSERT_TRUE(server_.Receive(20ms).ok());
    }
  }
  void Move(const Pose2& target) { Move(server_, target); }
  void Move(protocol::Connection& server, const Pose2& target) {
    Result<Message> got =
        protocol::Request(server, protocol::MoveTo{target}, MessageType::kMoveResult, kTimeout);
    ASSERT_TRUE(got.ok()) << got.error().ToString();
    EXPECT_EQ(std::get<protocol::MoveResult>(*got).outcome, protocol::MoveOutcome::kArrived);
  }

  testing::FakeDrive drive_{MakePose(0.8, 0.8, 0.0), 0.01, 0.05};
  testing::FakeRoomSonar sonar_{drive_, 1.6, 1.6};
  std::pair<std::unique_ptr<ByteStream>, std::unique_ptr<ByteStream>> pipe_ =
      MakeMemoryStreamPair("loop");
  std::pair<std::unique_ptr<ByteStream>, std::unique_ptr<ByteStream>> takeover_pipe_ =
      MakeMemoryStreamPair("takeover");
  SteadyClock link_clock_;
  FakeClock robot_clock_;
  SteadyClock server_clock_;
  protocol::Connection server_{*pipe_.first, server_clock_};
  std::atomic<bool> stop_{false};
  std::thread robot_thread_;
  FrameTypeCount frames_in_{server_};
  std::vector<TachoReport> reports_;
  std::optional<Error> unavailable_;
  int sent_ = -1;
};

TEST_F(CommandLoopTachoTest, AfterTheHandshakeAndEveryMoveAndSweep) {
  StartRobot();
  Handshake(protocol::kProtocolMinor);
  AwaitReports(1);
  ASSERT_EQ(reports_.size(), 1u);
  EXPECT_EQ(reports_[0], (TachoReport{0, 0}));

  Move(MakePose(0.9, 0.8, 0.0));  // 0.1 m straight ahead
  AwaitReports(2);
  ASSERT_EQ(reports_.size(), 2u);
  EXPECT_NEAR(reports_[1].left_deg, kTenCentimetresDeg, kToleranceDeg);
  EXPECT_NEAR(reports_[1].right_deg, kTenCentimetresDeg, kToleranceDeg);

  // A sweep of 3 x 15 degrees turns the robot 30 degrees in place: the wheels part.
  Result<std::vector<SonarReading>> sweep =
      protocol::RequestSweep(server_, protocol::SweepRequest{3, DegToRad(15)}, kTimeout);
  ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
  AwaitReports(3);
  ASSERT_EQ(reports_.size(), 3u);
  const double turn_deg = WheelDegreesForTurn(DegToRad(30), kTrackWidthM, kWheelDiameterM);  // 64.3
  EXPECT_NEAR(reports_[2].left_deg, kTenCentimetresDeg - turn_deg, kToleranceDeg);
  EXPECT_NEAR(reports_[2].right_deg, kTenCentimetresDeg + turn_deg, kToleranceDeg);

  // A command that moves nothing owes none.
  ASSERT_TRUE(protocol::Request(server_, protocol::GetPose{}, MessageType::kPoseReport, kTimeout).ok());
  AwaitReports(4);
  EXPECT_EQ(reports_.size(), 3u);
  EXPECT_EQ(frames_in_.of(MessageType::kTachoReport), 3);
  StopRobot();
  EXPECT_EQ(sent_, 3);
}

TEST_F(CommandLoopTachoTest, AServerOfMinor1NeverGetsOne) {
  StartRobot();
  Handshake(1);
  Move(MakePose(0.9, 0.8, 0.0));
  ASSERT_TRUE(protocol::RequestSweep(server_, protocol::SweepRequest{3, DegToRad(15)}, kTimeout).ok());
  AwaitReports(1);  // a second of listening
  EXPECT_TRUE(reports_.empty());
  EXPECT_EQ(frames_in_.of(MessageType::kTachoReport), 0);
  EXPECT_GT(frames_in_.of(MessageType::kMoveResult), 0);  // the tap saw the robot's frames
  StopRobot();
  EXPECT_EQ(sent_, 0);
  EXPECT_EQ(drive_.count_reads(), 0);  // not even asked
}

// A takeover by the session's server, now of minor 1, over a new link: the HELLO the host
// read there sets that link's minor as a handshake's does, so it carries no TACHO_REPORT.
TEST_F(CommandLoopTachoTest, ATakeoverByAServerOfMinor1GetsNone) {
  constexpr std::uint32_t kSession = 77;
  StartRobot(/*counts=*/true, protocol::Hello{2, 1, "test", kSession});
  Handshake(protocol::kProtocolMinor, kSession);
  AwaitReports(1);
  ASSERT_EQ(reports_.size(), 1u);  // to the first server, of minor 2
  pipe_.first->Close();            // the first link dies

  protocol::Connection server(*takeover_pipe_.first, server_clock_);
  server.set_peer_minor(1);
  FrameTypeCount frames_in(server);
  Result<Message> ack = protocol::NextReply(server, server.now() + kTimeout, "HELLO_ACK");
  ASSERT_TRUE(ack.ok()) << ack.error().ToString();
  ASSERT_TRUE(std::holds_alternative<protocol::HelloAck>(*ack));
  EXPECT_TRUE(std::get<protocol::HelloAck>(*ack).resumed);
  Move(server, MakePose(0.9, 0.8, 0.0));
  ASSERT_TRUE(protocol::RequestSweep(server, protocol::SweepRequest{3, DegToRad(15)}, kTimeout).ok());
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(server.Receive(20ms).ok());  // a second of listening
  EXPECT_EQ(frames_in.of(MessageType::kTachoReport), 0);
  EXPECT_GT(frames_in.of(MessageType::kMoveResult), 0);
  StopRobot();
  EXPECT_EQ(sent_, 1);
}

// A read of the counts that fails for now (kIo) drops that report only: the next
// one reads them again.
TEST_F(CommandLoopTachoTest, AFailedReadSkipsOneReportOnly) {
  drive_.fail_count_reads(1);
  StartRobot();
  Handshake(protocol::kProtocolMinor);
  Move(MakePose(0.9, 0.8, 0.0));
  AwaitReports(1);
  ASSERT_EQ(reports_.size(), 1u);  // the move's; the handshake's was dropped
  EXPECT_NEAR(reports_[0].left_deg, kTenCentimetresDeg, kToleranceDeg);
  Move(MakePose(1.0, 0.8, 0.0));
  AwaitReports(2);
  EXPECT_EQ(reports_.size(), 2u);
  StopRobot();
  EXPECT_EQ(drive_.count_reads(), 3);
  EXPECT_EQ(sent_, 2);
  EXPECT_FALSE(unavailable_.has_value());  // nothing for the log to call permanent
}

TEST_F(CommandLoopTachoTest, ADriveWithoutCountsSendsNoneAndIsAskedOnce) {
  StartRobot(/*counts=*/false);
  Handshake(protocol::kProtocolMinor);
  Move(MakePose(0.9, 0.8, 0.0));
  Move(MakePose(1.0, 0.8, 0.0));
  AwaitReports(1);
  EXPECT_TRUE(reports_.empty());
  StopRobot();
  ASSERT_TRUE(unavailable_.has_value());
  EXPECT_EQ(unavailable_->code, ErrorCode::kUnsupported);
  EXPECT_EQ(drive_.count_reads(), 1);
  EXPECT_EQ(sent_, 0);
}

}  // namespace
}  // namespace nxtmap::robot
