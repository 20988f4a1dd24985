// What one connection or replay showed never outlives it, and the link's warnings reach the
// status bar.

#include <gtest/gtest.h>

#include <QLabel>
#include <QStatusBar>
#include <QTest>
#include <filesystem>
#include <thread>

#include "gui/gui_test_support.h"
#include "gui/main_window.h"
#include "gui/map_set_panel.h"
#include "gui/map_view.h"
#include "gui/robot_panel.h"
#include "gui/testing/window_session.h"
#include "server/app/run/testing/recorded_session.h"

namespace nxtmap::gui {
namespace {

QString Label(MainWindow& w, const char* name) { return w.findChild<QLabel*>(name)->text(); }

// The host's reports of an earlier session, as the bridge delivers them.
void ShowAnEarlierSession(MainWindow& w) {
  auto v = std::make_shared<host::ViewSnapshot>(*testing::MakeTestSnapshot());
  auto s = std::make_shared<SessionSnapshot>(*v->session);
  s->counters.nodes_explored = 6;
  s->counters.nodes_total = 9;
  s->counters.sweeps = 14;
  v->session = s;
  host::LinkReport link;
  link.open = true;
  link.state = protocol::LinkState::kConnected;
  link.stats.smoothed_rtt_s = 0.004;
  link.stats.seq_gaps = 3;
  link.battery_v = 7.5;
  app::RunSummary summary;
  summary.end = app::RunEnd::kFinished;
  summary.map_yaml = "/somewhere/map.yaml";
  std::thread host_thread([&] {
    w.bridge().OnSnapshot(v);
    w.bridge().OnLink(link);
    w.bridge().OnSummary(summary);
    link.open = false;
    w.bridge().OnLink(link);
  });
  host_thread.join();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.last_summary().has_value(); }, 5000));
  ASSERT_EQ(Label(w, "status_nodes"), "nodes 6/9");
}

TEST(MainWindowReportsTest, ANewConnectionForgetsTheLastSessionsMapCountersAndMessage) {
  const std::string out = testing::TempDir("stale");
  MainWindow window(testing::SimOptions(out));
  window.show();
  ShowAnEarlierSession(window);
  EXPECT_FALSE(window.statusBar()->currentMessage().isEmpty());
  ASSERT_TRUE(window.ConnectRobot());
  EXPECT_EQ(window.map_view().snapshot(), nullptr);
  EXPECT_EQ(Label(window, "status_nodes"), "nodes -");
  EXPECT_EQ(Label(window, "status_sweeps"), "sweeps -");
  EXPECT_TRUE(window.statusBar()->currentMessage().isEmpty());
  EXPECT_FALSE(window.last_summary().has_value());
  EXPECT_EQ(Label(window, "robot_battery"), "-");
  EXPECT_EQ(Label(window, "status_link"), "link: connecting");
  window.EmergencyStop();
  ASSERT_TRUE(testing::WaitIdle(window));
  std::filesystem::remove_all(out);
}

TEST(MainWindowReportsTest, AReplayShowsNoLinkFigures) {
  const std::string live = testing::TempDir("stale_replay_live");
  const std::string out = testing::TempDir("stale_replay_out");
  app::testing::RecordShortSimSession(live);
  MainWindow window(app::RunOptions{});
  window.show();
  ShowAnEarlierSession(window);
  ASSERT_TRUE(window.ReplayLog(QString::fromStdString(live + "/session.log"), QString::fromStdString(out)));
  host::LinkReport old_link;  // a late report of the last live link
  old_link.stats.smoothed_rtt_s = 0.004;
  old_link.stats.seq_gaps = 3;
  window.bridge().OnLink(old_link);
  QTest::qWait(100);
  EXPECT_EQ(Label(window, "status_rtt"), "RTT -");
  EXPECT_EQ(Label(window, "status_lost"), "lost -, retx -");
  EXPECT_EQ(Label(window, "status_link"), "link: none");
  window.EmergencyStop();
  ASSERT_TRUE(testing::WaitIdle(window));
  std::filesystem::remove_all(live);
  std::filesystem::remove_all(out);
}

// A robot restarted mid-session starts its odometry over: the link's warning must not hide
// in the log.
TEST(MainWindowReportsTest, TheLinksWarningsShowInTheStatusBar) {
  MainWindow window(app::RunOptions{});
  window.bridge().OnLog("warning: the robot did not keep this session (was it restarted?): the command runs afresh",
                        false);
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.statusBar()->currentMessage().contains("restarted"); }, 5000));
  EXPECT_TRUE(window.log_text().contains("did not keep this session"));
}

}  // namespace
}  // namespace nxtmap::gui
