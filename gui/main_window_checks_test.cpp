// The robot panel's checks from the window: enabled while connected, a sonar ping shown in
// the panel, disabled while mapping.

#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>
#include <QTest>
#include <filesystem>

#include "gui/main_window.h"
#include "gui/robot_panel.h"
#include "gui/testing/window_session.h"

namespace nxtmap::gui {
namespace {

TEST(MainWindowChecksTest, TheRobotCanBeCheckedBeforeMappingButNotWhileMapping) {
  const std::string out = testing::TempDir("checks");
  MainWindow window(testing::SimOptions(out, /*realtime=*/true));
  window.show();
  QPushButton* ping = window.robot_panel().check_button(host::RobotCheck::kPingSonar);
  EXPECT_FALSE(ping->isEnabled());  // no robot yet
  ASSERT_TRUE(testing::Connect(window)) << window.log_text().toStdString();
  ASSERT_TRUE(ping->isEnabled());
  QTest::mouseClick(ping, Qt::LeftButton);
  EXPECT_FALSE(ping->isEnabled());  // one check at a time
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.robot_panel().check_label()->text().startsWith("ping the sonar"); },
                              testing::kSessionTimeoutMs))
      << window.log_text().toStdString();
  EXPECT_TRUE(ping->isEnabled());
  EXPECT_TRUE(window.log_text().contains("check ping the sonar"));
  ASSERT_TRUE(window.StartSession());
  EXPECT_FALSE(ping->isEnabled());
  EXPECT_FALSE(window.robot_panel().check_button(host::RobotCheck::kDrive10cm)->isEnabled());
  window.EmergencyStop();
  ASSERT_TRUE(testing::WaitIdle(window));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace nxtmap::gui
