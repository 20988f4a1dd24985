// A continued session's robot time (continuation.h): the earlier session's, then on from it
// by the live robot's time since the switch, whether the live clock restarts at the switch
// (a real robot's wall clock) or runs on (the simulator's).

#include "server/app/run/continuation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/testing/temp_files.h"

namespace nxtmap::app {
namespace {

constexpr double kEarlierS = 40.0;  // the robot's time at the earlier log's last note

// The live robot: it answers every request at once.
class AnsweringRobot final : public Robot {
 public:
  Result<RobotMoveResult> MoveTo(const Pose2& target) override {
    return RobotMoveResult{MoveOutcome::kArrived, target};
  }
  Result<Pose2> GetPose() override { return Pose2{}; }
  Status SetPose(const Pose2&) override { return Status::Ok(); }
  Result<std::vector<SonarReading>> Sweep(const SweepSpec&) override { return std::vector<SonarReading>{}; }
};

// An earlier session's log with its config, one sweep note at kEarlierS and no command: the
// continued session's first request goes to the live robot.
std::string WriteEarlierLog(const std::string& dir) {
  const std::string path = dir + "/session.log";
  SteadyClock clock;
  Result<std::unique_ptr<SessionLogWriter>> log = SessionLogWriter::Open(path, clock);
  EXPECT_TRUE(log.ok());
  const AppConfig config;
  (*log)->WriteHeader({"test", "memory", "now"});
  (*log)->WriteConfig(config.session.seed, AppConfigToYaml(config));
  SweepNote note;
  note.robot_time_s = kEarlierS;
  (*log)->WriteSweep(note);
  (*log)->WriteEnd("stopped", "");
  return path;
}

// Continues the earlier log on a live robot whose clock reads `live_s` (5 s when the switch
// comes, the replay's length); `restart_at_switch` sets it to 0 there. Returns the
// continued session's robot time and its next sweep note's, 2 s of live time later.
std::pair<double, double> ContinuedTimes(const std::string& name, bool restart_at_switch) {
  const std::string dir = test_support::FreshTempDir("nxtmap_continuation", name).string();
  std::filesystem::create_directories(dir);
  Result<std::unique_ptr<Continuation>> c = Continuation::Load(WriteEarlierLog(dir));
  EXPECT_TRUE(c.ok()) << c.error().ToString();
  if (!c.ok()) return {};
  AnsweringRobot live;
  double live_s = 5.0;
  CoreInputs in;
  in.robot = &live;
  in.robot_time_s = [&] { return live_s; };
  in.note_for_sweep = [&](int index) {
    SweepNote n;
    n.index = index;
    n.robot_time_s = live_s;
    return n;
  };
  (*c)->Continue(in, {}, [&] {
    if (restart_at_switch) live_s = 0.0;
  });
  EXPECT_TRUE(in.robot->GetPose().ok());
  EXPECT_TRUE((*c)->went_live());
  live_s += 2.0;
  const std::pair<double, double> times{in.robot_time_s(), in.note_for_sweep(1).robot_time_s};
  std::filesystem::remove_all(dir);
  return times;
}

TEST(ContinuationTest, ALiveClockRestartedAtTheSwitchRunsOnFromTheEarlierTime) {
  const auto [robot_s, note_s] = ContinuedTimes("restarted", true);
  EXPECT_DOUBLE_EQ(robot_s, kEarlierS + 2.0);
  EXPECT_DOUBLE_EQ(note_s, kEarlierS + 2.0);
}

TEST(ContinuationTest, ALiveClockRunningOnAtTheSwitchRunsOnFromTheEarlierTime) {
  const auto [robot_s, note_s] = ContinuedTimes("running", false);
  EXPECT_DOUBLE_EQ(robot_s, kEarlierS + 2.0);
  EXPECT_DOUBLE_EQ(note_s, kEarlierS + 2.0);
}

}  // namespace
}  // namespace nxtmap::app
