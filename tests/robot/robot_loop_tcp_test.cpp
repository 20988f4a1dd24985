// The command loop end to end over TCP on loopback: the
// robot host (robot_host.h) listening on a free port with the simulated robot in the
// default arena, as fast as possible, and the test playing the server through the
// protocol library.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <regex>
#include <thread>

#include "common/angle.h"
#include "common/clock.h"
#include "protocol/codec.h"
#include "protocol/connection.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/tcp_stream.h"
#include "protocol/conformance/conformance_probe.h"
#include "robot-client/app/link_sources.h"
#include "protocol/conformance/raw_link.h"
#include "robot-client/app/robot_drivers.h"
#include "robot-client/app/robot_host.h"

namespace nxtmap::robot {
namespace {

using namespace std::chrono_literals;
using protocol::Message;
using protocol::MessageType;

constexpr Duration kTimeout = 10s;

class RobotOverTcpTest : public ::testing::Test {
 protected:
  void SetUp() override {
    DriverOptions driver;
    driver.world = "default";  // 1.6 m x 1.6 m, the robot at (0.8, 0.8) facing +x
    driver.seed = 7;
    Configure(driver);
    Result<std::unique_ptr<RobotDriver>> made = MakeSimDriver(driver);
    ASSERT_TRUE(made.ok()) << made.error().ToString();
    driver_ = std::move(made).value();
    Result<transport::EndpointUri> uri = transport::ParseEndpointUri("tcp-listen://127.0.0.1:0");
    ASSERT_TRUE(uri.ok());
    Result<std::unique_ptr<ListenSource>> source = ListenSource::Bind(*uri);
    ASSERT_TRUE(source.ok()) << source.error().ToString();
    source_ = std::move(source).value();
    host_.accept_poll = 50ms;
    host_thread_ = std::thread([this] {
      host_result_ = ServeConnections(*source_, driver_->hardware(), link_clock_, host_, stop_,
                                      [this](const std::string& line) {
                                        if (line.rfind("connected", 0) == 0) ++connections_;
                                        const std::lock_guard<std::mutex> lock(log_mutex_);
                                        log_.push_back(line);
                                      });
    });
  }

  virtual void Configure(DriverOptions&) {}

  // The host's log lines so far.
  std::vector<std::string> Log() {
    const std::lock_guard<std::mutex> lock(log_mutex_);
    return log_;
  }

  void TearDown() override {
    stop_.store(true);
    if (host_thread_.joinable()) host_thread_.join();
    EXPECT_TRUE(host_result_.ok());
  }

  std::unique_ptr<ByteStream> Connect() {
    Result<std::unique_ptr<ByteStream>> stream =
        transport::ConnectTcp("127.0.0.1", source_->port(), kTimeout);
    EXPECT_TRUE(stream.ok()) << stream.error().ToString();
    return stream.ok() ? std::move(stream).value() : nullptr;
  }

  static Pose2 AskPose(protocol::Connection& c) {
    Result<Message> got =
        protocol::Request(c, protocol::GetPose{}, MessageType::kPoseReport, kTimeout);
    EXPECT_TRUE(got.ok()) << got.error().ToString();
    return got.ok() ? std::get<protocol::PoseReport>(*got).odom_pose : Pose2{};
  }

  static protocol::MoveResult MoveTo(protocol::Connection& c, const Pose2& target) {
    Result<Message> got =
        protocol::Request(c, protocol::MoveTo{target}, MessageType::kMoveResult, kTimeout);
    EXPECT_TRUE(got.ok()) << got.error().ToString();
    return got.ok() ? std::get<protocol::MoveResult>(*got) : protocol::MoveResult{};
  }

  std::unique_ptr<RobotDriver> driver_;
  std::unique_ptr<ListenSource> source_;
  HostOptions host_;
  SteadyClock link_clock_;
  SteadyClock server_clock_;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0};
  std::mutex log_mutex_;
  std::vector<std::string> log_;
  Status host_result_;
  std::thread host_thread_;
};

// The seed's 0.5 m sensor: the sweep below counts on its range.
class SeedSensorRobotOverTcpTest : public RobotOverTcpTest {
 protected:
  void Configure(DriverOptions& driver) override { driver.sim.sonar = sim::SeedSonarOptions(); }
};

TEST_F(SeedSensorRobotOverTcpTest, AWholeSweepHasTheBearingsAndPosesOfATurnInPlace) {
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  protocol::Connection server(*stream, server_clock_);
  ASSERT_TRUE(protocol::Handshake(server, {2, 0, "test"}, kTimeout).ok());
  const Pose2 start = AskPose(server);
  EXPECT_NEAR(start.x, 0.8, 1e-3);
  EXPECT_NEAR(start.y, 0.8, 1e-3);
  Result<std::vector<SonarReading>> sweep = protocol::RequestSweep(server, {}, kTimeout);
  ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
  ASSERT_EQ(sweep->size(), 23u);
  int echoes = 0;
  for (int i = 0; i < 23; ++i) {
    const SonarReading& r = (*sweep)[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.bearing_rad, 0.0);
    // Odometry of the simulated drive is the commanded motion: exact to the wire's 0.1 deg.
    EXPECT_NEAR(AngleDiff(r.odom_pose.theta, start.theta + i * DegToRad(15.0)), 0.0, DegToRad(0.1))
        << i;
    EXPECT_NEAR(r.odom_pose.x, start.x, 1e-3);
    EXPECT_NEAR(r.odom_pose.y, start.y, 1e-3);
    if (r.range_m) {
      ++echoes;
      EXPECT_GT(*r.range_m, 0.0);
      EXPECT_LE(*r.range_m, 0.55);
    }
  }
  // The default arena's walls are 0.8 m away, beyond the 0.5 m range, but its boxes and
  // the can answer in some directions.
  EXPECT_GT(echoes, 0);
  EXPECT_LT(echoes, 23);
}

// The default NXT sensor: the walls 0.8 m away answer, and over a 2.1 link the readings
// carry the later echoes of their ping, ascending; over a 2.0 link they carry none.
// Returns the later echoes of one sweep; checks their order.
int LaterEchoesOfASweep(ByteStream& stream, Clock& clock, std::uint8_t minor) {
  protocol::Connection server(stream, clock);
  EXPECT_TRUE(protocol::Handshake(server, {2, minor, "test"}, kTimeout).ok());
  Result<std::vector<SonarReading>> sweep = protocol::RequestSweep(server, {}, kTimeout);
  EXPECT_TRUE(sweep.ok()) << sweep.error().ToString();
  if (!sweep.ok()) return -1;
  int echoes = 0, more = 0;
  for (const SonarReading& r : *sweep) {
    echoes += r.range_m ? 1 : 0;
    more += static_cast<int>(r.more_echoes_m.size());
    double last = r.range_m.value_or(0.0);
    for (double e : r.more_echoes_m) {
      EXPECT_GT(e, last);
      last = e;
    }
  }
  EXPECT_GE(echoes, 20);  // walls 0.8-1.13 m away
  return more;
}

TEST_F(RobotOverTcpTest, ASweepCarriesTheLaterEchoesToA21Server) {
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  EXPECT_GT(LaterEchoesOfASweep(*stream, server_clock_, 1), 0);
}

TEST_F(RobotOverTcpTest, ASweepToA20ServerCarriesNoLaterEchoes) {
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  EXPECT_EQ(LaterEchoesOfASweep(*stream, server_clock_, 0), 0);
}

TEST_F(RobotOverTcpTest, AMoveTowardAWallIsBlockedShortOfIt) {
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  protocol::Connection server(*stream, server_clock_);
  ASSERT_TRUE(protocol::Handshake(server, {2, 0, "test"}, kTimeout).ok());
  // Facing +x from (0.8, 0.8): the east wall at x = 1.6, nothing on the way.
  const protocol::MoveResult result = MoveTo(server, MakePose(2.0, 0.8, 0.0));
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kBlocked);
  EXPECT_GT(result.odom_pose.x, 1.2);
  EXPECT_LT(result.odom_pose.x, 1.6 - 0.08);  // the body (radius 8 cm) never reaches it
  EXPECT_NEAR(result.odom_pose.y, 0.8, 0.01);
  const Pose2 after = AskPose(server);
  EXPECT_EQ(after, result.odom_pose);
}

TEST_F(RobotOverTcpTest, SetPoseOverwritesTheOdometry) {
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  protocol::Connection server(*stream, server_clock_);
  ASSERT_TRUE(protocol::Handshake(server, {2, 0, "test"}, kTimeout).ok());
  const Pose2 set = MakePose(0.3, -0.2, DegToRad(135.0));
  Result<Message> got =
      protocol::Request(server, protocol::SetPose{set}, MessageType::kPoseReport, kTimeout);
  ASSERT_TRUE(got.ok()) << got.error().ToString();
  const Pose2 reported = std::get<protocol::PoseReport>(*got).odom_pose;
  EXPECT_NEAR(reported.x, 0.3, 1e-3);
  EXPECT_NEAR(reported.y, -0.2, 1e-3);
  EXPECT_NEAR(reported.theta, DegToRad(135.0), DegToRad(0.1));
  EXPECT_EQ(AskPose(server), reported);
  // A move is now planned in the new odometry frame: 5 cm along 135 degrees.
  const Pose2 target = Compose(reported, MakePose(0.05, 0.0, 0.0));
  const protocol::MoveResult moved = MoveTo(server, target);
  EXPECT_EQ(moved.outcome, protocol::MoveOutcome::kArrived);
  EXPECT_NEAR(moved.odom_pose.x, target.x, 2e-3);
  EXPECT_NEAR(moved.odom_pose.y, target.y, 2e-3);
}

TEST_F(RobotOverTcpTest, ARetransmittedMoveIsAcknowledgedTwiceAndExecutedOnce) {
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  conformance::RawLink link(*stream, server_clock_);
  conformance::Probe probe(link, kTimeout);
  ASSERT_TRUE(probe.Ask(protocol::Hello{2, 0, "test"}, MessageType::kHelloAck, kTimeout).ok());
  // A move of 10 cm, sent, then sent again with the same seq as a retransmission would be.
  const protocol::MoveTo move{MakePose(0.9, 0.8, 0.0)};
  const std::uint8_t seq = link.next_seq();
  ASSERT_TRUE(link.Send(move).ok());
  ASSERT_TRUE(link.Resend(move, seq).ok());
  Result<Message> result = probe.Expect(MessageType::kMoveResult, kTimeout);
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(std::get<protocol::MoveResult>(*result).outcome, protocol::MoveOutcome::kArrived);
  // The next reply is the one to GET_POSE: no second MOVE_RESULT came before it.
  Result<Message> pose = probe.Ask(protocol::GetPose{}, MessageType::kPoseReport, kTimeout);
  ASSERT_TRUE(pose.ok()) << pose.error().ToString();
  EXPECT_EQ(probe.AcksOf(seq), 2);
  EXPECT_NEAR(std::get<protocol::PoseReport>(*pose).odom_pose.x, 0.9, 2e-3);
}

TEST_F(RobotOverTcpTest, AReconnectingServerFindsTheOdometryWhereItWas) {
  Pose2 before;
  {
    std::unique_ptr<ByteStream> stream = Connect();
    ASSERT_TRUE(stream);
    protocol::Connection server(*stream, server_clock_);
    ASSERT_TRUE(protocol::Handshake(server, {2, 0, "test"}, kTimeout).ok());
    const protocol::MoveResult moved = MoveTo(server, MakePose(1.0, 0.9, DegToRad(90.0)));
    ASSERT_EQ(moved.outcome, protocol::MoveOutcome::kArrived);
    before = moved.odom_pose;
    stream->Close();  // the link drops
  }
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  protocol::Connection server(*stream, server_clock_);
  ASSERT_TRUE(protocol::Handshake(server, {2, 0, "test"}, kTimeout).ok());
  EXPECT_EQ(AskPose(server), before);
  EXPECT_EQ(connections_.load(), 2);
}

// The robot in real time, so that a move lasts longer than the watchdog's period.
class RealTimeRobotOverTcpTest : public RobotOverTcpTest {
 protected:
  void Configure(DriverOptions& driver) override { driver.realtime = true; }
};

// A server that falls silent in the middle of a move (not even a heartbeat): the robot's
// watchdog stops the motors, confirmed stopped within 1.5 s of the server's last frame,
// and the move's result says it was the watchdog once the server speaks again.
TEST_F(RealTimeRobotOverTcpTest, TheWatchdogStopsTheMotorsWithin1500msOfASilentServer) {
  std::unique_ptr<ByteStream> stream = Connect();
  ASSERT_TRUE(stream);
  protocol::Connection server(*stream, server_clock_);
  ASSERT_TRUE(protocol::Handshake(server, {2, 0, "test"}, kTimeout).ok());
  protocol::MoveTo far{MakePose(1.4, 0.8, 0.0)};  // 0.6 m: several seconds in real time
  far.command = 1;
  ASSERT_TRUE(server.SendReliable(far).ok());
  std::this_thread::sleep_for(2500ms);  // silence: the Connection is not called
  std::optional<int> confirmed_ms;
  for (const std::string& line : Log()) {
    std::smatch m;
    if (std::regex_search(line, m, std::regex(R"(watchdog: .* confirmed (\d+) ms)"))) {
      confirmed_ms = std::stoi(m[1].str());
    }
  }
  ASSERT_TRUE(confirmed_ms.has_value()) << "no watchdog line in the robot's log";
  EXPECT_GE(*confirmed_ms, 1000);
  EXPECT_LT(*confirmed_ms, 1500);
  Result<Message> result = protocol::NextReply(server, server.now() + kTimeout, "MOVE_RESULT");
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  ASSERT_TRUE(std::holds_alternative<protocol::MoveResult>(*result));
  EXPECT_EQ(std::get<protocol::MoveResult>(*result).outcome, protocol::MoveOutcome::kWatchdog);
  EXPECT_LT(std::get<protocol::MoveResult>(*result).odom_pose.x, 1.3);
}

}  // namespace
}  // namespace nxtmap::robot
