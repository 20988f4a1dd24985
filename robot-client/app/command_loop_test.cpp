#include "robot-client/app/command_loop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <future>
#include <optional>
#include <thread>

#include "common/angle.h"
#include "common/fake_clock.h"
#include "common/memory_stream.h"
#include "robot-client/app/fake_hardware.h"

namespace nxtmap::robot {
namespace {

using namespace std::chrono_literals;
using protocol::Message;
using protocol::MessageType;
using testing::FakeDrive;
using testing::FakeRoomSonar;

constexpr Duration kTimeout = 5s;

// The robot's side on its own thread: a CommandLoop over one end of a memory pipe, with
// fake hardware in a 1.6 m room. The test thread plays the server on the other end.
class CommandLoopTest : public ::testing::Test {
 protected:
  void StartRobot(RobotOptions options = {}, Pose2 start = {0.8, 0.8, 0.0}, double step_m = 0.01) {
    drive_ = std::make_unique<FakeDrive>(start, step_m);
    sonar_ = std::make_unique<FakeRoomSonar>(*drive_, 1.6, 1.6);
    options_ = options;
    robot_thread_ = std::thread([this] {
      protocol::Connection connection(*robot_end_, link_clock_);
      RangeSensor& sensor = sensor_override_ != nullptr ? *sensor_override_ : *sonar_;
      CommandLoop loop(connection, {*drive_, sensor, robot_clock_, {}, set_busy_hook_, battery_mv_, {}, brake_now_},
                       link_clock_, options_);
      while (!stop_.load()) {
        if (!loop.Step()) break;
      }
      executed_moves_ = loop.executed(MessageType::kMoveTo);
      executed_sweeps_ = loop.executed(MessageType::kSweepRequest);
    });
  }

  // Ends the robot's thread (its loop's destructor included): before any hardware the
  // test body owns goes.
  void StopRobot() {
    stop_.store(true);
    server_end_->Close();
    if (robot_thread_.joinable()) robot_thread_.join();
  }

  void TearDown() override { StopRobot(); }

  protocol::HelloAck Handshake() {
    Result<protocol::HelloAck> ack = protocol::Handshake(server_, {2, 0, "test"}, kTimeout);
    EXPECT_TRUE(ack.ok()) << ack.error().ToString();
    return ack.ok() ? *ack : protocol::HelloAck{};
  }

  Message Ask(const Message& command, MessageType reply) {
    Result<Message> got = protocol::Request(server_, command, reply, kTimeout);
    EXPECT_TRUE(got.ok()) << got.error().ToString();
    return got.ok() ? *got : Message{};
  }

  // The next message that is not a heartbeat.
  Message Next() {
    for (;;) {
      Result<std::optional<Message>> got = server_.Receive(kTimeout);
      EXPECT_TRUE(got.ok() && got->has_value());
      if (!got.ok() || !got->has_value()) return Message{};
      if (!std::holds_alternative<protocol::Heartbeat>(**got)) return **got;
    }
  }

  std::pair<std::unique_ptr<ByteStream>, std::unique_ptr<ByteStream>> pipe_ =
      MakeMemoryStreamPair("loop");
  std::unique_ptr<ByteStream>& server_end_ = pipe_.first;
  std::unique_ptr<ByteStream>& robot_end_ = pipe_.second;
  SteadyClock link_clock_;
  FakeClock robot_clock_;
  SteadyClock server_clock_;
  protocol::Connection server_{*server_end_, server_clock_};
  RobotOptions options_;
  std::unique_ptr<FakeDrive> drive_;
  std::unique_ptr<FakeRoomSonar> sonar_;
  // Set before StartRobot: a sensor in place of sonar_, and the hardware's busy hook.
  RangeSensor* sensor_override_ = nullptr;
  std::function<void(std::function<void()>)> set_busy_hook_;
  std::function<Result<int>()> battery_mv_;
  std::function<Status()> brake_now_;
  std::atomic<bool> stop_{false};
  std::thread robot_thread_;
  int executed_moves_ = -1;
  int executed_sweeps_ = -1;
};

TEST_F(CommandLoopTest, HandshakeCarriesTheNameAndCapabilities) {
  RobotOptions options;
  options.name = "tribot";
  options.capabilities.max_sweep_count = 30;
  StartRobot(options);
  const protocol::HelloAck ack = Handshake();
  EXPECT_EQ(ack.name, "tribot");
  EXPECT_EQ(ack.capabilities.max_sweep_count, 30);
  EXPECT_TRUE(ack.capabilities.can_move);
}

TEST_F(CommandLoopTest, AnotherMajorVersionIsRefusedAndTheRobotWaitsForTheNextHello) {
  StartRobot();
  Result<protocol::HelloAck> refused = protocol::Handshake(server_, {3, 0, "future"}, kTimeout);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("version mismatch"), std::string::npos)
      << refused.error().message;
  Handshake();
  Ask(protocol::GetPose{}, MessageType::kPoseReport);
}

TEST_F(CommandLoopTest, AnswersEveryCommand) {
  StartRobot();
  Handshake();
  auto pose = std::get<protocol::PoseReport>(Ask(protocol::GetPose{}, MessageType::kPoseReport));
  EXPECT_NEAR(pose.odom_pose.x, 0.8, 1e-3);

  const Pose2 set = MakePose(0.5, 0.6, DegToRad(90));
  pose = std::get<protocol::PoseReport>(Ask(protocol::SetPose{set}, MessageType::kPoseReport));
  EXPECT_NEAR(pose.odom_pose.y, 0.6, 1e-3);

  // The room's walls are where the fake sonar measures them; odometry is what was set.
  const auto moved = std::get<protocol::MoveResult>(
      Ask(protocol::MoveTo{MakePose(0.6, 0.7, 0.0)}, MessageType::kMoveResult));
  EXPECT_EQ(moved.outcome, protocol::MoveOutcome::kArrived);
  EXPECT_NEAR(moved.odom_pose.x, 0.6, 2e-3);
  EXPECT_NEAR(moved.odom_pose.y, 0.7, 2e-3);
  EXPECT_NEAR(moved.odom_pose.theta, 0.0, DegToRad(0.2));

  Result<std::vector<SonarReading>> sweep =
      protocol::RequestSweep(server_, protocol::SweepRequest{23, DegToRad(15)}, kTimeout);
  ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
  ASSERT_EQ(sweep->size(), 23u);
  for (int i = 0; i < 23; ++i) {
    EXPECT_NEAR(AngleDiff((*sweep)[static_cast<std::size_t>(i)].odom_pose.theta, i * DegToRad(15)),
                0.0, DegToRad(0.2))
        << i;
  }
  const auto empty = std::get<protocol::SweepReadings>(
      Ask(protocol::SweepRequest{0, DegToRad(15)}, MessageType::kSweepReadings));
  EXPECT_EQ(empty.total, 0);

  const auto reading =
      std::get<protocol::Reading>(Ask(protocol::ReadingRequest{}, MessageType::kReading));
  EXPECT_EQ(reading.reading.bearing_rad, 0.0);
  Ask(protocol::Stop{}, MessageType::kPoseReport);

  Result<Message> too_many = protocol::Request(server_, protocol::SweepRequest{49, DegToRad(15)},
                                               MessageType::kSweepReadings, kTimeout);
  ASSERT_FALSE(too_many.ok());
  EXPECT_NE(too_many.error().message.find("bad argument"), std::string::npos);

  TearDown();
  EXPECT_EQ(executed_moves_, 1);
  EXPECT_EQ(executed_sweeps_, 3);  // 23, 0 and the refused 49
}

TEST_F(CommandLoopTest, AMoveTowardAWallIsBlockedShortOfIt) {
  StartRobot();
  Handshake();
  const auto moved = std::get<protocol::MoveResult>(
      Ask(protocol::MoveTo{MakePose(1.8, 0.8, 0.0)}, MessageType::kMoveResult));
  EXPECT_EQ(moved.outcome, protocol::MoveOutcome::kBlocked);
  EXPECT_GT(moved.odom_pose.x, 1.6 - options_.move.stop_distance_m);
  EXPECT_LT(moved.odom_pose.x, 1.6 - options_.move.stop_distance_m + 0.03);
}

TEST_F(CommandLoopTest, StopEndsAMoveAndOtherCommandsAreRefusedMeanwhile) {
  StartRobot({}, {0.1, 0.8, 0.0}, /*step_m=*/1e-6);  // 1.3 m at 1 um a step: a long move
  Handshake();
  ASSERT_TRUE(server_.SendReliable(protocol::MoveTo{MakePose(1.4, 0.8, 0.0)}).ok());
  Result<Message> busy =
      protocol::Request(server_, protocol::SweepRequest{}, MessageType::kSweepReadings, kTimeout);
  ASSERT_FALSE(busy.ok());
  EXPECT_NE(busy.error().message.find("busy"), std::string::npos) << busy.error().message;
  ASSERT_TRUE(server_.SendReliable(protocol::Stop{}).ok());
  const Message first = Next();
  ASSERT_TRUE(std::holds_alternative<protocol::MoveResult>(first));
  const auto& result = std::get<protocol::MoveResult>(first);
  EXPECT_EQ(result.outcome, protocol::MoveOutcome::kStopped);
  EXPECT_LT(result.odom_pose.x, 1.0);
  const Message second = Next();
  ASSERT_TRUE(std::holds_alternative<protocol::PoseReport>(second));
  EXPECT_EQ(std::get<protocol::PoseReport>(second).odom_pose, result.odom_pose);
}

TEST_F(CommandLoopTest, ABenchRobotRefusesMotion) {
  RobotOptions options;
  options.capabilities.can_move = false;
  StartRobot(options);
  EXPECT_FALSE(Handshake().capabilities.can_move);
  Result<Message> move = protocol::Request(server_, protocol::MoveTo{MakePose(1, 1, 0)},
                                           MessageType::kMoveResult, kTimeout);
  ASSERT_FALSE(move.ok());
  EXPECT_NE(move.error().message.find("not supported"), std::string::npos);
  Ask(protocol::ReadingRequest{}, MessageType::kReading);
}

// The watchdog on a FakeClock: the robot's thread owns the clock (the link's and the
// motions'), which moves only by the loop's sleeps between motion updates, so the trip
// comes after exactly 1 s of robot time however fast the machine is.
TEST(CommandLoopWatchdogTest, ASilentServerStopsTheMotors) {
  auto [server_end, robot_end] = MakeMemoryStreamPair("watchdog");
  FakeDrive drive({0.0, 0.0, 0.0}, /*step_m=*/0.01);
  testing::FakeRoomSonar sonar(drive, 100.0, 100.0);
  struct Tripped {
    bool tripped = false;
    bool moving = true;
    int stops = 0;
    double x = 0.0;
    int watchdog_stops = 0;
    std::optional<WatchdogStop> timing;
  };
  std::promise<Tripped> tripped;
  std::atomic<bool> stop{false};
  std::thread robot([&, &robot_end = robot_end] {
    FakeClock clock;
    RobotOptions options;
    options.idle_wait = 0ms;
    options.motion_poll = 20ms;
    options.give_up_after = 0ms;
    protocol::Connection connection(*robot_end, clock);
    CommandLoop loop(connection, {drive, sonar, clock, {}, {}, {}, {}, {}}, clock, options);
    bool reported = false;
    while (!stop.load()) {
      if (!loop.Step()) break;
      if (!reported && loop.watchdog_tripped()) {
        reported = true;
        tripped.set_value({true, drive.moving(), drive.stops(), drive.pose().x,
                           loop.watchdog_stops(), loop.last_watchdog_stop()});
      }
    }
    if (!reported) tripped.set_value({});
  });

  SteadyClock server_clock;
  protocol::Connection server(*server_end, server_clock);
  ASSERT_TRUE(protocol::Handshake(server, {2, 0, "test"}, kTimeout).ok());
  // A 10 m move, then silence: not even a heartbeat (the server's Connection sends them
  // only while it is called).
  ASSERT_TRUE(server.SendReliable(protocol::MoveTo{MakePose(10.0, 0.0, 0.0)}).ok());
  std::future<Tripped> result = tripped.get_future();
  ASSERT_EQ(result.wait_for(10s), std::future_status::ready);
  const Tripped t = result.get();
  EXPECT_TRUE(t.tripped);
  EXPECT_FALSE(t.moving);
  EXPECT_GE(t.stops, 1);
  // 1 s at 20 ms and 1 cm a step: 50 steps, 0.5 m.
  EXPECT_NEAR(t.x, 0.5, 0.03);
  // The stop is timed from the server's last frame: tripped at the period (within a
  // motion poll), the motors' stop confirmed no earlier.
  EXPECT_EQ(t.watchdog_stops, 1);
  ASSERT_TRUE(t.timing.has_value());
  EXPECT_GE(t.timing->silent, 1000ms);
  EXPECT_LE(t.timing->silent, 1000ms + 2 * 20ms);
  EXPECT_GE(t.timing->stopped_after, t.timing->silent);

  // The server speaks again: the held-back MOVE_RESULT comes first, blocked where it
  // stopped, then the answer to what the server said.
  auto next = [&server]() -> Message {
    for (;;) {
      Result<std::optional<Message>> got = server.Receive(kTimeout);
      EXPECT_TRUE(got.ok() && got->has_value());
      if (!got.ok() || !got->has_value()) return Message{};
      if (!std::holds_alternative<protocol::Heartbeat>(**got)) return **got;
    }
  };
  ASSERT_TRUE(server.SendReliable(protocol::GetPose{}).ok());
  const Message first = next();
  ASSERT_TRUE(std::holds_alternative<protocol::MoveResult>(first));
  // Ended by the watchdog, not finished: the server may send it again.
  EXPECT_EQ(std::get<protocol::MoveResult>(first).outcome, protocol::MoveOutcome::kWatchdog);
  EXPECT_NEAR(std::get<protocol::MoveResult>(first).odom_pose.x, t.x, 1e-3);
  const Message second = next();
  ASSERT_TRUE(std::holds_alternative<protocol::PoseReport>(second));
  EXPECT_NEAR(std::get<protocol::PoseReport>(second).odom_pose.x, t.x, 1e-3);

  stop.store(true);
  server_end->Close();
  robot.join();
}

// A sensor as slow as the NXT's over Bluetooth: each ping blocks `ping_s` of real time, in
// 10 ms slices with the hardware's busy hook run between them (as ServingStream runs it
// while the brick client waits for a reply).
class SlowSensor final : public RangeSensor {
 public:
  // `inner` is the fixture's sonar, made by StartRobot.
  SlowSensor(const std::unique_ptr<FakeRoomSonar>& inner, std::chrono::milliseconds ping)
      : inner_(inner), ping_(ping) {}
  Result<Echoes> PingEchoes() override { return EchoesOf(FirstEcho()); }
  Result<std::optional<double>> FirstEcho() {
    for (auto waited = 0ms; waited < ping_; waited += 10ms) {
      std::this_thread::sleep_for(10ms);
      if (hook_) hook_();
    }
    return inner_->Ping();
  }
  std::function<void()> hook_;

 private:
  const std::unique_ptr<FakeRoomSonar>& inner_;
  std::chrono::milliseconds ping_;
};

// One filtered reading (5 pings of 350 ms) takes longer than the 1 s watchdog. The loop
// serves the link from the busy hook meanwhile, so the server's heartbeats keep the
// watchdog quiet and the whole sweep is answered; without it the watchdog would cut the
// sweep short after its first reading.
TEST_F(CommandLoopTest, TheLinkIsServedWhileTheHardwareBlocks) {
  SlowSensor slow(sonar_, 350ms);
  sensor_override_ = &slow;
  set_busy_hook_ = [&slow](std::function<void()> hook) { slow.hook_ = std::move(hook); };
  RobotOptions options;
  ASSERT_GT(options.sonar.filter.pings * 350ms, options.watchdog);
  StartRobot(options);
  Handshake();
  Result<std::vector<SonarReading>> sweep =
      protocol::RequestSweep(server_, protocol::SweepRequest{2, DegToRad(15)}, 30s);
  ASSERT_TRUE(sweep.ok()) << sweep.error().ToString();
  EXPECT_EQ(sweep->size(), 2u);
  EXPECT_EQ(server_.state(), protocol::LinkState::kConnected);
  // The loop is alive and answers at once afterwards.
  Ask(protocol::GetPose{}, MessageType::kPoseReport);
  StopRobot();  // before `slow` goes
}


// The server falls silent while a 1.75 s reading blocks: the busy hook brakes the motors
// (hardware.brake_now) once the 1 s period has run out, not when the reading ends, and
// the sweep is then ended as the watchdog ends it.
TEST_F(CommandLoopTest, TheWatchdogBrakesInsideALongStep) {
  SlowSensor slow(sonar_, 350ms);
  sensor_override_ = &slow;
  set_busy_hook_ = [&slow](std::function<void()> hook) { slow.hook_ = std::move(hook); };
  std::atomic<int> brakes{0};
  std::atomic<std::int64_t> braked_at_ms{-1};
  const auto t0 = std::chrono::steady_clock::now();
  brake_now_ = [&] {
    ++brakes;
    braked_at_ms.store(std::chrono::duration_cast<std::chrono::milliseconds>(
                           std::chrono::steady_clock::now() - t0)
                           .count());
    return Status::Ok();
  };
  StartRobot();
  Handshake();
  // A sweep, then silence: the server's Connection sends nothing while it is not called.
  ASSERT_TRUE(server_.SendReliable(protocol::SweepRequest{3, DegToRad(15)}).ok());
  const auto silent_from = std::chrono::duration_cast<std::chrono::milliseconds>(
                               std::chrono::steady_clock::now() - t0)
                               .count();
  std::this_thread::sleep_for(2500ms);
  ASSERT_EQ(brakes.load(), 1);
  const std::int64_t after_ms = braked_at_ms.load() - silent_from;
  // At the period, within the hook's 10 ms slices (and a loaded machine's delays), and
  // well before the reading under way ends.
  EXPECT_GE(after_ms, 1000);
  EXPECT_LT(after_ms, 1200);
  // Speaking again: the sweep was cut short at its first reading, held back until now.
  ASSERT_TRUE(server_.SendReliable(protocol::GetPose{}).ok());
  const Message first = Next();
  ASSERT_TRUE(std::holds_alternative<protocol::SweepReadings>(first));
  EXPECT_EQ(std::get<protocol::SweepReadings>(first).total, 1);
  EXPECT_TRUE(std::holds_alternative<protocol::PoseReport>(Next()));
  StopRobot();  // before `slow` goes
}

}  // namespace
}  // namespace nxtmap::robot
