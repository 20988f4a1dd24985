// The emergency stop from anywhere: with a dialog open nothing is modal, and Esc in the
// dialog stops the robot (the STOP is in the session log) while the dialog stays open.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QPushButton>
#include <QTest>
#include <filesystem>

#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/testing/logged_messages.h"
#include "gui/testing/window_session.h"

namespace nxtmap::gui {
namespace {

using testing::SimOptions;

TEST(EmergencyStopTest, EscInAnOpenSaveDialogStopsTheRobot) {
  const std::string out = testing::TempDir("estop_dialog");
  MainWindow window(SimOptions(out, /*realtime=*/true));
  window.show();
  ASSERT_TRUE(testing::StartMidway(window)) << window.log_text().toStdString();
  window.findChild<QAction*>("save_map_as")->trigger();
  QFileDialog* dialog = nullptr;
  ASSERT_TRUE(QTest::qWaitFor([&] { return (dialog = window.findChild<QFileDialog*>("file_dialog")) != nullptr; }, 5000));
  ASSERT_TRUE(dialog->isVisible());
  // Nothing blocks the window: its E-stop button can be clicked as well.
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
  EXPECT_TRUE(window.findChild<QPushButton*>("emergency_stop")->isEnabled());
  // The dialog has the focus, as a window manager gives it.
  dialog->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(dialog));
  QTest::keyClick(dialog, Qt::Key_Escape);
  EXPECT_NE(window.phase(), host::HostPhase::kRunning);  // asked at once, on the GUI thread
  ASSERT_TRUE(testing::WaitIdle(window)) << window.log_text().toStdString();
  EXPECT_TRUE(testing::SentA(out + "/session.log", protocol::MessageType::kStop));
  ASSERT_TRUE(window.last_summary().has_value());
  EXPECT_EQ(window.last_summary()->end, app::RunEnd::kStopped);
  // The user's own stop is no robot error.
  EXPECT_FALSE(window.log_text().contains("robot error: cancelled")) << window.log_text().toStdString();
  std::filesystem::remove_all(out);
}

TEST(EmergencyStopTest, EscWithNothingToStopLeavesADialogItsEsc) {
  MainWindow window(app::RunOptions{});
  window.show();
  window.findChild<QAction*>("open_session_log")->trigger();
  QFileDialog* dialog = window.findChild<QFileDialog*>("file_dialog");
  ASSERT_NE(dialog, nullptr);
  ASSERT_TRUE(dialog->isVisible());
  dialog->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(dialog));
  QTest::keyClick(dialog, Qt::Key_Escape);
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.findChild<QFileDialog*>("file_dialog") == nullptr; }, 5000));
}

TEST(EmergencyStopTest, EscInTheWindowStopsTheRobotAtOnce) {
  const std::string out = testing::TempDir("estop_window");
  MainWindow window(SimOptions(out, /*realtime=*/true));
  window.show();
  window.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  ASSERT_TRUE(testing::StartMidway(window)) << window.log_text().toStdString();
  QTest::keyClick(&window.map_view(), Qt::Key_Escape);
  EXPECT_EQ(window.phase(), host::HostPhase::kStopping);  // no click animation first
  ASSERT_TRUE(testing::WaitIdle(window));
  EXPECT_TRUE(testing::SentA(out + "/session.log", protocol::MessageType::kStop));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace nxtmap::gui
