// A whole session against the simulated robot, driven from the GUI as a user would:
// connect, start, wait for the end; and the emergency stop, the pause, and the replay of
// the session's log into the view.

#include <gtest/gtest.h>

#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTest>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/testing/window_session.h"
#include "common/testing/temp_files.h"

namespace nxtmap::gui {
namespace {

using testing::kConnectTimeoutMs;
using testing::kSessionTimeoutMs;
using testing::Requests;
using testing::SimOptions;
using testing::TempDir;

void Click(MainWindow& w, const char* name) {
  QPushButton* b = w.findChild<QPushButton*>(name);
  ASSERT_NE(b, nullptr) << name;
  ASSERT_TRUE(b->isEnabled()) << name;
  QTest::mouseClick(b, Qt::LeftButton);
}

TEST(GuiSessionTest, ASimulatedSessionRunsToTheEndFromTheWindowAndReplaysIntoTheView) {
  const std::string out = TempDir("run");
  MainWindow window(SimOptions(out));
  window.show();
  Click(window, "connect");
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kConnected; }, kConnectTimeoutMs))
      << window.log_text().toStdString();
  EXPECT_EQ(window.findChild<QLabel*>("status_link")->text(), "link: connected");
  Click(window, "start");
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.last_summary().has_value(); }, kSessionTimeoutMs))
      << window.log_text().toStdString();
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, kConnectTimeoutMs));

  const app::RunSummary& summary = *window.last_summary();
  EXPECT_EQ(summary.end, app::RunEnd::kFinished) << summary.message;
  EXPECT_GT(summary.counters.sweeps, 1);
  EXPECT_GT(summary.counters.nodes_explored, 1);
  // The view shows the final state: every map, the explored nodes, the paths.
  ASSERT_TRUE(window.map_view().snapshot());
  const SessionSnapshot& last = *window.map_view().snapshot()->session;
  EXPECT_EQ(last.phase, SessionPhase::kFinished);
  EXPECT_EQ(window.map_view().snapshot()->grids.size(), 10u);
  EXPECT_EQ(last.counters.nodes_explored, summary.counters.nodes_explored);
  EXPECT_EQ(window.findChild<QLabel*>("status_nodes")->text(),
            QString("nodes %1/%2").arg(last.counters.nodes_explored).arg(last.counters.nodes_total));
  // The headless outputs are all there.
  for (const char* f : {"map.pgm", "map.yaml", "map.png", "trajectory.csv", "session.log", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / f)) << f;
  }
  // That these are the headless run's own files, and that a map saved from the last view
  // is its map.pgm, is in server/app/host/session_host_test.cpp.

  // Replaying the session's log rebuilds the same map into the view and a new folder.
  const std::string replay_out = TempDir("replay");
  ASSERT_TRUE(window.ReplayLog(QString::fromStdString(out + "/session.log"), QString::fromStdString(replay_out)));
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, kSessionTimeoutMs));
  EXPECT_EQ(window.last_summary()->end, app::RunEnd::kFinished) << window.last_summary()->message;
  EXPECT_FALSE(test_support::ReadFile(out + "/map.pgm").empty());
  EXPECT_TRUE(test_support::ReadFile(replay_out + "/map.pgm") == test_support::ReadFile(out + "/map.pgm"));
  EXPECT_EQ(window.map_view().snapshot()->session->counters.sweeps, summary.counters.sweeps);
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(replay_out);
}

TEST(GuiSessionTest, EmergencyStopCutsARunningSessionShortAndSavesIt) {
  const std::string out = TempDir("estop");
  MainWindow window(SimOptions(out, /*realtime=*/true));
  ASSERT_TRUE(window.ConnectRobot());
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kConnected; }, kConnectTimeoutMs));
  ASSERT_TRUE(window.StartSession());
  // The start pose is set; the first sweep, in real time, is under way.
  ASSERT_TRUE(QTest::qWaitFor([&] { return Requests(window) >= 1; }, kSessionTimeoutMs));
  Click(window, "emergency_stop");
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.last_summary().has_value(); }, kConnectTimeoutMs));
  EXPECT_EQ(window.last_summary()->end, app::RunEnd::kStopped) << window.last_summary()->message;
  EXPECT_LT(window.last_summary()->counters.nodes_explored, window.last_summary()->counters.nodes_total);
  EXPECT_TRUE(std::filesystem::exists(out + "/map.pgm"));
  EXPECT_TRUE(std::filesystem::exists(out + "/metrics.json"));
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, kConnectTimeoutMs));
  std::filesystem::remove_all(out);
}

TEST(GuiSessionTest, PauseHoldsTheSessionAndResumeLetsItGoOn) {
  const std::string out = TempDir("pause");
  MainWindow window(SimOptions(out));
  ASSERT_TRUE(window.ConnectRobot());
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kConnected; }, kConnectTimeoutMs));
  ASSERT_TRUE(window.StartSession());
  ASSERT_TRUE(QTest::qWaitFor([&] { return Requests(window) >= 1; }, kSessionTimeoutMs));
  Click(window, "pause");
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.host().holding(); }, kSessionTimeoutMs));
  EXPECT_EQ(window.phase(), host::HostPhase::kPaused);
  QTest::qWait(100);  // the last snapshot before the hold reaches the view
  const int held_at = Requests(window);
  QTest::qWait(500);
  EXPECT_EQ(Requests(window), held_at);
  EXPECT_TRUE(window.host().holding());
  EXPECT_EQ(window.findChild<QLabel*>("status_link")->text(), "link: connected");  // kept alive
  Click(window, "resume");
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.last_summary().has_value(); }, kSessionTimeoutMs));
  EXPECT_EQ(window.last_summary()->end, app::RunEnd::kFinished);
  EXPECT_GT(window.last_summary()->counters.requests, held_at);
  std::filesystem::remove_all(out);
}

TEST(GuiSessionTest, AnUnreachableRobotIsReportedAndTheWindowIsReadyAgain) {
  const std::string out = TempDir("unreachable");
  app::RunOptions o = SimOptions(out);
  o.robot = "tcp://127.0.0.1:1";
  o.connect_timeout_override = std::chrono::seconds(2);
  MainWindow window(o);
  ASSERT_TRUE(window.ConnectRobot());
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.log_text().contains("cannot reach the robot"); }, kConnectTimeoutMs))
      << window.log_text().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, kConnectTimeoutMs));
  EXPECT_TRUE(window.findChild<QPushButton*>("connect")->isEnabled());
  EXPECT_TRUE(window.findChild<QPushButton*>("emergency_stop")->isEnabled());
  std::filesystem::remove_all(out);
}

TEST(GuiSessionTest, ABadConfigIsRefusedWithItsMessageAndParametersShowOnLoad) {
  const std::string dir = TempDir("config");
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir + "/good.yaml") << "mapping:\n  maps: 42\n";
    std::ofstream(dir + "/bad.yaml") << "mapping:\n  maps: -3\n";
  }
  app::RunOptions o = SimOptions(dir + "/out");
  o.particles.reset();  // the Maps box at "from the config"
  MainWindow window(o);
  EXPECT_TRUE(window.LoadConfig(QString::fromStdString(dir + "/good.yaml")));
  EXPECT_TRUE(window.findChild<QPlainTextEdit*>("parameters")->toPlainText().contains("42"));
  EXPECT_FALSE(window.LoadConfig(QString::fromStdString(dir + "/bad.yaml")));
  EXPECT_TRUE(window.log_text().contains("maps"));
  std::filesystem::remove_all(dir);
}

// The command line's --overwrite is for its folder once: a second session in the window
// never replaces the first one's outputs, and says why in the window's own words.
TEST(GuiSessionTest, ASecondSessionNeverOverwritesTheFirstOnesFolder) {
  const std::string out = TempDir("second");
  app::RunOptions o = SimOptions(out);
  o.overwrite = true;
  MainWindow window(o);
  ASSERT_TRUE(testing::Connect(window)) << window.log_text().toStdString();
  Click(window, "disconnect");
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, kConnectTimeoutMs));
  const std::string first_log = test_support::ReadFile(out + "/session.log");
  ASSERT_FALSE(first_log.empty());
  EXPECT_FALSE(window.ConnectRobot());
  EXPECT_EQ(window.phase(), host::HostPhase::kIdle);
  EXPECT_TRUE(window.log_text().contains("holds an earlier session")) << window.log_text().toStdString();
  EXPECT_FALSE(window.log_text().contains("--overwrite"));
  EXPECT_EQ(test_support::ReadFile(out + "/session.log"), first_log);
  std::filesystem::remove_all(out);
}

// The estimated path goes through the best map's pose after every request, not one vertex
// a sweep, so it does not cut corners through walls.
TEST(GuiSessionTest, TheEstimatedPathHasAVertexForEveryReportedPose) {
  const std::string out = TempDir("trail");
  MainWindow window(SimOptions(out));
  ASSERT_TRUE(testing::Connect(window)) << window.log_text().toStdString();
  ASSERT_TRUE(window.StartSession());
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.last_summary().has_value(); }, kSessionTimeoutMs));
  const auto& v = *window.map_view().snapshot();
  const int sweeps = v.session->counters.sweeps;
  EXPECT_GT(v.estimated_trail->size(), v.session->estimated_path.size());
  EXPECT_GT(static_cast<int>(v.estimated_trail->size()), sweeps + v.session->counters.nodes_explored - 1);
  // One chart point a sweep; the simulation knows the truth.
  ASSERT_EQ(static_cast<int>(v.sweep_stats->size()), sweeps);
  EXPECT_TRUE(v.sweep_stats->back().filter_error_m.has_value());
  EXPECT_LT(*v.sweep_stats->back().filter_error_m, 0.5);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace nxtmap::gui
