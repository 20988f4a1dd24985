// The live half of SessionHost through its API alone, against the simulated robot in
// process (sim:default): connect, start, pause and resume, stop, emergency stop, disconnect
// before a session, and the calls it refuses in the wrong phase.

#include "server/app/host/session_host.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "common/testing/temp_files.h"
#include "server/app/formats/session_log.h"
#include "server/app/host/map_files.h"
#include "server/app/host/testing/recording_sink.h"
#include "server/app/run/replay.h"

namespace nxtmap::host {
namespace {

using testing::RecordingSink;
using testing::WaitForPhase;

constexpr const char* kOutputs[] = {"map.pgm", "map.yaml", "map.png", "trajectory.csv", "session.log", "metrics.json"};

std::string TempDir(const std::string& name) { return test_support::FreshTempDir("nxtmap_host", name).string(); }

app::RunOptions SimOptions(const std::string& out_dir) {
  app::RunOptions o;
  o.robot = "sim:default";
  o.particles = 10;
  o.seed = 7;
  o.out_dir = out_dir;
  return o;
}

// The simulated robot's motions take real time, so the session is surely mid-way when the
// test acts.
app::RunOptions RealtimeSimOptions(const std::string& out_dir) {
  app::RunOptions o = SimOptions(out_dir);
  o.realtime_sim = true;
  return o;
}

void ExpectOutputsIn(const std::string& dir) {
  for (const char* f : kOutputs) EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / f)) << f;
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Connects `host` with `options`; true once it is kConnected.
bool ConnectAndWait(SessionHost& host, const app::RunOptions& options) {
  return host.Connect(options) && WaitForPhase(host, HostPhase::kConnected);
}

// Connects and starts a session; true once the session has made its first robot request.
bool StartRunning(SessionHost& host, RecordingSink& sink, const app::RunOptions& options) {
  return ConnectAndWait(host, options) && host.Start() && sink.WaitForRequests(1);
}

TEST(SessionHostTest, ConnectReachesConnectedWithAnOpenLink) {
  const std::string out = TempDir("connect");
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(host.Connect(SimOptions(out)));
  EXPECT_EQ(sink.phases().front(), HostPhase::kConnecting);
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kConnected)) << sink.log();
  const LinkReport link = sink.link();
  EXPECT_TRUE(link.open);
  EXPECT_EQ(link.state, protocol::LinkState::kConnected);
  EXPECT_FALSE(link.endpoint.empty());
  EXPECT_TRUE(std::filesystem::exists(out + "/session.log"));
  EXPECT_FALSE(sink.summary().has_value());
  ASSERT_TRUE(host.Disconnect());
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  std::filesystem::remove_all(out);
}

TEST(SessionHostTest, StartRunsToASummaryWithTheHeadlessOutputs) {
  const std::string out = TempDir("start");
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(ConnectAndWait(host, SimOptions(out))) << sink.log();
  ASSERT_TRUE(host.Start());
  ASSERT_TRUE(sink.WaitForSummary()) << sink.log();
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  const app::RunSummary summary = *sink.summary();
  EXPECT_EQ(summary.end, app::RunEnd::kFinished) << summary.message;
  EXPECT_GT(summary.counters.sweeps, 1);
  EXPECT_FALSE(sink.link().open);
  ExpectOutputsIn(out);
  // The last view is the session's end, with every map's grid.
  const std::shared_ptr<const ViewSnapshot> last = sink.snapshot();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->session->phase, SessionPhase::kFinished);
  EXPECT_EQ(last->grids.size(), 10u);
  EXPECT_EQ(last->session->counters.nodes_explored, summary.counters.nodes_explored);

  // The same session headless (the server's own runner) writes the same files, and the
  // best map saved from the last view is exactly its map.pgm.
  const std::string headless_out = TempDir("headless");
  app::SessionRunner headless(SimOptions(headless_out));
  ASSERT_TRUE(headless.Run().ok());
  for (const char* f : {"map.pgm", "map.yaml", "odometry_map.pgm", "trajectory.csv"}) {
    EXPECT_FALSE(test_support::ReadFile(out + "/" + f).empty()) << f;
    EXPECT_TRUE(test_support::ReadFile(out + "/" + f) == test_support::ReadFile(headless_out + "/" + f)) << f;
  }
  const std::string stem = out + "/saved";
  ASSERT_TRUE(SaveRosMap(*last, last->session->best_index, stem).ok());
  EXPECT_TRUE(test_support::ReadFile(stem + ".pgm") == test_support::ReadFile(out + "/map.pgm"));
  std::filesystem::remove_all(headless_out);
  std::filesystem::remove_all(out);
}

TEST(SessionHostTest, PauseHoldsBetweenRequestsAndResumeContinues) {
  const std::string out = TempDir("pause");
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(ConnectAndWait(host, SimOptions(out))) << sink.log();
  ASSERT_TRUE(host.Start());
  ASSERT_TRUE(host.Pause());  // with the Start: the session holds before a request
  EXPECT_EQ(host.phase(), HostPhase::kPaused);
  EXPECT_FALSE(host.Pause());
  ASSERT_TRUE(testing::WaitUntil([&] { return host.holding(); })) << sink.log();
  const int snapshots = sink.snapshots();
  const int link_reports = sink.link_reports();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(host.holding());
  EXPECT_EQ(host.phase(), HostPhase::kPaused);
  EXPECT_EQ(sink.snapshots(), snapshots);        // no step while held
  EXPECT_GT(sink.link_reports(), link_reports);  // the link is kept alive and reported
  EXPECT_TRUE(sink.link().open);

  ASSERT_TRUE(host.Resume());
  EXPECT_FALSE(host.Resume());
  ASSERT_TRUE(sink.WaitForSummary()) << sink.log();
  EXPECT_FALSE(host.holding());
  EXPECT_EQ(sink.summary()->end, app::RunEnd::kFinished) << sink.summary()->message;
  EXPECT_GT(sink.snapshots(), snapshots);
  std::filesystem::remove_all(out);
}

TEST(SessionHostTest, StopEndsTheSessionAfterTheCurrentCommandWithEverythingSaved) {
  const std::string out = TempDir("stop");
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(StartRunning(host, sink, RealtimeSimOptions(out))) << sink.log();
  ASSERT_TRUE(host.Stop());
  EXPECT_EQ(host.phase(), HostPhase::kStopping);
  ASSERT_TRUE(sink.WaitForSummary()) << sink.log();
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  const app::RunSummary summary = *sink.summary();
  EXPECT_EQ(summary.end, app::RunEnd::kStopped) << summary.message;
  EXPECT_LT(summary.counters.nodes_explored, summary.counters.nodes_total);
  ExpectOutputsIn(out);
  // The robot's command ran to its end: no command was cut short.
  EXPECT_FALSE(Contains(sink.log(), "robot error")) << sink.log();
  EXPECT_FALSE(Contains(sink.log(), "EMERGENCY")) << sink.log();
  const Result<app::SessionLog> log = app::ReadSessionLog(out + "/session.log");
  ASSERT_TRUE(log.ok());
  ASSERT_TRUE(log->end.has_value());
  EXPECT_EQ(log->end->reason, "stopped");
  EXPECT_FALSE(sink.link().open);
  std::filesystem::remove_all(out);
}

TEST(SessionHostTest, EmergencyStopEndsARunningSessionAndReportsIt) {
  const std::string out = TempDir("estop");
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(StartRunning(host, sink, RealtimeSimOptions(out))) << sink.log();
  host.EmergencyStop();
  EXPECT_EQ(host.phase(), HostPhase::kStopping);
  EXPECT_TRUE(Contains(sink.log(), "EMERGENCY STOP"));
  ASSERT_TRUE(sink.WaitForSummary()) << sink.log();
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  const app::RunSummary summary = *sink.summary();
  EXPECT_EQ(summary.end, app::RunEnd::kStopped) << summary.message;
  EXPECT_LT(summary.counters.nodes_explored, summary.counters.nodes_total);
  EXPECT_TRUE(std::filesystem::exists(out + "/map.pgm"));
  EXPECT_TRUE(std::filesystem::exists(out + "/metrics.json"));
  EXPECT_FALSE(sink.link().open);
  std::filesystem::remove_all(out);
}

TEST(SessionHostTest, DisconnectBeforeStartClosesTheLinkAndEndsTheLog) {
  const std::string out = TempDir("disconnect");
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(ConnectAndWait(host, SimOptions(out))) << sink.log();
  ASSERT_TRUE(host.Disconnect());
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  EXPECT_FALSE(sink.link().open);
  EXPECT_FALSE(sink.summary().has_value());
  EXPECT_TRUE(Contains(sink.log(), "disconnected"));
  const Result<app::SessionLog> log = app::ReadSessionLog(out + "/session.log");
  ASSERT_TRUE(log.ok());
  ASSERT_TRUE(log->end.has_value());
  EXPECT_EQ(log->end->reason, "stopped");
  EXPECT_EQ(log->end->message, "disconnected before a session started");
  std::filesystem::remove_all(out);
}

TEST(SessionHostTest, CallsInTheWrongPhaseReturnFalse) {
  const std::string out = TempDir("phases");
  RecordingSink sink;
  SessionHost host(sink);
  // Idle: only Connect and Replay.
  EXPECT_FALSE(host.Start());
  EXPECT_FALSE(host.Pause());
  EXPECT_FALSE(host.Resume());
  EXPECT_FALSE(host.Stop());
  EXPECT_FALSE(host.Disconnect());
  EXPECT_FALSE(host.StepReplay());
  EXPECT_FALSE(host.SeekReplay(0));
  EXPECT_FALSE(host.replay_paused());
  EXPECT_TRUE(sink.phases().empty());
  // Connected: neither a second link nor a replay, and no session to pause or stop yet.
  ASSERT_TRUE(ConnectAndWait(host, SimOptions(out))) << sink.log();
  EXPECT_FALSE(host.Connect(SimOptions(out)));
  EXPECT_FALSE(host.Replay(out + "/session.log", out + "/replay"));
  EXPECT_FALSE(host.Pause());
  EXPECT_FALSE(host.Resume());
  EXPECT_FALSE(host.Stop());
  EXPECT_FALSE(host.StepReplay());
  EXPECT_FALSE(host.SeekReplay(0));
  ASSERT_TRUE(host.Disconnect());
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  EXPECT_FALSE(host.Start());
  EXPECT_FALSE(host.Disconnect());
  std::filesystem::remove_all(out);
}

TEST(SessionHostTest, AnUnreachableRobotIsReportedAndTheHostIsIdleAgain) {
  const std::string out = TempDir("unreachable");
  app::RunOptions o = SimOptions(out);
  o.robot = "tcp://127.0.0.1:1";
  o.connect_timeout_override = std::chrono::seconds(2);
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(host.Connect(o));
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  EXPECT_TRUE(Contains(sink.log(), "cannot reach the robot")) << sink.log();
  EXPECT_FALSE(sink.link().open);
  ASSERT_TRUE(ConnectAndWait(host, SimOptions(out)));  // ready again
  ASSERT_TRUE(host.Disconnect());
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  std::filesystem::remove_all(out);
}

// Checks before mapping move the robot and read its sonar, stay out of the session log, and
// the session afterwards replays to the same map; while it maps they are refused.
TEST(SessionHostTest, RobotChecksRunWhileConnectedAndStayOutOfTheSessionLog) {
  const std::string out = TempDir("checks");
  const std::string replayed = TempDir("checks_replay");
  RecordingSink sink;
  SessionHost host(sink);
  ASSERT_TRUE(ConnectAndWait(host, SimOptions(out))) << sink.log();
  ASSERT_TRUE(host.CheckRobot(RobotCheck::kPingSonar));
  ASSERT_TRUE(sink.WaitForChecks(1)) << sink.log();
  ASSERT_TRUE(host.CheckRobot(RobotCheck::kTurn90));
  ASSERT_TRUE(sink.WaitForChecks(2)) << sink.log();
  ASSERT_TRUE(host.CheckRobot(RobotCheck::kDrive10cm));
  ASSERT_TRUE(sink.WaitForChecks(3)) << sink.log();
  const std::vector<CheckResult> checks = sink.checks();
  EXPECT_TRUE(Contains(checks[0].text, "ping the sonar")) << checks[0].text;
  ASSERT_TRUE(checks[1].pose && checks[2].pose) << checks[1].text << "\n" << checks[2].text;
  EXPECT_NEAR(checks[1].pose->theta, kCheckTurnRad, 0.1) << checks[1].text;  // from heading 0
  EXPECT_TRUE(Contains(checks[2].text, "drive 0.1 m")) << checks[2].text;
  ASSERT_TRUE(host.Start());
  EXPECT_FALSE(host.CheckRobot(RobotCheck::kPingSonar));  // not while mapping
  ASSERT_TRUE(sink.WaitForSummary()) << sink.log();
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  EXPECT_EQ(sink.summary()->end, app::RunEnd::kFinished) << sink.summary()->message;
  const Result<app::RunSummary> replay = app::ReplaySessionLog(out + "/session.log", replayed);
  ASSERT_TRUE(replay.ok()) << replay.error().ToString();
  EXPECT_EQ(replay->end, app::RunEnd::kFinished) << replay->message;
  EXPECT_TRUE(test_support::ReadFile(out + "/map.pgm") == test_support::ReadFile(replayed + "/map.pgm"));
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(replayed);
}

}  // namespace
}  // namespace nxtmap::host
