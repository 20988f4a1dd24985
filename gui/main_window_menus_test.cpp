// The Session menu holds every session action, each mirroring its button; the replay bar's
// Pause is the replay's alone; replays write to a temporary folder.

#include <gtest/gtest.h>

#include <QAction>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QTest>
#include <filesystem>

#include "gui/main_window.h"
#include "gui/replay_bar.h"
#include "gui/testing/window_session.h"
#include "server/app/run/testing/recorded_session.h"

namespace nxtmap::gui {
namespace {

QAction* Action(MainWindow& w, const char* name) {
  QAction* a = w.findChild<QAction*>(name);
  EXPECT_NE(a, nullptr) << name;
  return a;
}

TEST(MainWindowMenusTest, TheSessionMenuHasEverySessionActionAndMirrorsTheButtons) {
  const std::string out = testing::TempDir("menu");
  MainWindow window(testing::SimOptions(out, /*realtime=*/true));
  window.show();
  QMenu* session = nullptr;
  for (QAction* m : window.menuBar()->actions()) {
    if (m->text() == "&Session") session = m->menu();
  }
  ASSERT_NE(session, nullptr);
  for (const char* name : {"session_connect", "session_disconnect", "session_start", "session_pause",
                           "session_resume", "session_stop", "session_emergency_stop"}) {
    QAction* a = Action(window, name);
    ASSERT_NE(a, nullptr);
    EXPECT_TRUE(session->actions().contains(a)) << name;
  }
  EXPECT_TRUE(Action(window, "session_connect")->isEnabled());
  EXPECT_FALSE(Action(window, "session_start")->isEnabled());
  EXPECT_TRUE(Action(window, "session_emergency_stop")->isEnabled());
  Action(window, "session_connect")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kConnected; }, testing::kConnectTimeoutMs));
  EXPECT_FALSE(Action(window, "session_connect")->isEnabled());
  EXPECT_TRUE(Action(window, "session_start")->isEnabled());
  Action(window, "session_start")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return testing::Requests(window) >= 1; }, testing::kSessionTimeoutMs));
  EXPECT_TRUE(Action(window, "session_pause")->isEnabled());
  EXPECT_TRUE(Action(window, "session_stop")->isEnabled());

  // The replay bar's Pause names the replay: it neither shows nor pauses a live session.
  QAction* replay_pause = window.replay_bar().pause_action();
  EXPECT_FALSE(replay_pause->isEnabled());
  replay_pause->trigger();
  EXPECT_EQ(window.phase(), host::HostPhase::kRunning);

  Action(window, "session_emergency_stop")->trigger();
  ASSERT_TRUE(testing::WaitIdle(window));
  std::filesystem::remove_all(out);
}

TEST(MainWindowMenusTest, AReplayWritesIntoATemporaryFolderNotTheWorkingOne) {
  const std::string live = testing::TempDir("menu_replay_live");
  app::testing::RecordShortSimSession(live);
  MainWindow window(app::RunOptions{});
  ASSERT_TRUE(window.ReplayLog(QString::fromStdString(live + "/session.log")));
  const QString out = QString::fromStdString(window.out_dir());
  EXPECT_TRUE(out.startsWith(QDir::tempPath() + "/nxtmap-replays/")) << out.toStdString();
  EXPECT_TRUE(window.replay_bar().pause_action()->isEnabled());
  ASSERT_TRUE(testing::WaitIdle(window));
  EXPECT_TRUE(std::filesystem::exists(out.toStdString() + "/map.pgm"));
  std::filesystem::remove_all(live);
  std::filesystem::remove_all(out.toStdString());
}

}  // namespace
}  // namespace nxtmap::gui
