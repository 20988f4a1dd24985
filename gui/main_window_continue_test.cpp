// File > Continue session...: the action is there and only while no session runs; choosing a
// short saved session's log in its non-modal dialog replays it, connects to the robot the
// chooser names and goes on to the end, into a new folder.

#include <gtest/gtest.h>

#include <QAction>
#include <QFileDialog>
#include <QMenu>
#include <QMenuBar>
#include <QTest>
#include <filesystem>

#include "common/testing/temp_files.h"
#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/testing/window_session.h"
#include "server/app/run/testing/recorded_session.h"

namespace nxtmap::gui {
namespace {

QAction* ContinueAction(MainWindow& w) {
  for (QAction* m : w.menuBar()->actions()) {
    if (m->text() != "&File") continue;
    for (QAction* a : m->menu()->actions()) {
      if (a->objectName() == "continue_session") return a;
    }
  }
  return nullptr;
}

TEST(MainWindowContinueTest, TheActionIsInTheFileMenuAndOffWhileASessionRuns) {
  const std::string out = testing::TempDir("continue_running");
  MainWindow window(testing::SimOptions(out, /*realtime=*/true));
  window.show();
  QAction* action = ContinueAction(window);
  ASSERT_NE(action, nullptr);
  EXPECT_TRUE(action->isEnabled());
  ASSERT_TRUE(testing::Connect(window));
  EXPECT_FALSE(action->isEnabled());
  ASSERT_TRUE(window.StartSession());
  ASSERT_TRUE(QTest::qWaitFor([&] { return testing::Requests(window) >= 1; }, testing::kSessionTimeoutMs));
  EXPECT_FALSE(action->isEnabled());
  EXPECT_FALSE(window.ContinueSession("any/session.log"));
  window.EmergencyStop();
  ASSERT_TRUE(testing::WaitIdle(window));
  EXPECT_TRUE(action->isEnabled());
  std::filesystem::remove_all(out);
}

TEST(MainWindowContinueTest, ContinuingAShortSavedLogReplaysItThenTheRobotGoesOn) {
  const std::string earlier = testing::TempDir("continue_earlier");
  app::testing::RecordShortSimSession(earlier, 2);
  const std::string out = testing::TempDir("continue_on");
  // The dock's Maps and Seed are set: the earlier session's own are used all the same.
  MainWindow window(testing::SimOptions(out));
  window.show();
  ContinueAction(window)->trigger();
  QFileDialog* dialog = nullptr;
  ASSERT_TRUE(QTest::qWaitFor([&] { return (dialog = window.findChild<QFileDialog*>("file_dialog")) != nullptr; }, 5000));
  EXPECT_FALSE(dialog->isModal());
  dialog->selectFile(QString::fromStdString(earlier + "/session.log"));
  QMetaObject::invokeMethod(dialog, "accept");
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() != host::HostPhase::kIdle; }, 5000))
      << window.log_text().toStdString();
  EXPECT_FALSE(ContinueAction(window)->isEnabled());
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.last_summary().has_value(); }, testing::kSessionTimeoutMs))
      << window.log_text().toStdString();
  ASSERT_TRUE(testing::WaitIdle(window));
  const app::RunSummary& summary = *window.last_summary();
  EXPECT_EQ(summary.end, app::RunEnd::kFinished) << summary.message;
  EXPECT_GT(summary.counters.sweeps, 2);
  EXPECT_EQ(window.out_dir(), out);
  const QString log = window.log_text();
  EXPECT_TRUE(log.contains("going on with the robot")) << log.toStdString();
  // The view shows the continued session's end, with the earlier session's maps in it.
  ASSERT_TRUE(window.map_view().snapshot());
  EXPECT_EQ(window.map_view().snapshot()->session->counters.sweeps, summary.counters.sweeps);
  EXPECT_EQ(window.map_view().snapshot()->grids.size(), 4u);  // the earlier session's 4 maps, not the dock's 10
  EXPECT_NE(test_support::ReadFile(out + "/session.log").find("\"type\":\"continue\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/map.pgm"));
  std::filesystem::remove_all(earlier);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace nxtmap::gui
