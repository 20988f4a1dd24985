#include "gui/robot_panel.h"

#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <numbers>

#include "gui/gui_test_support.h"

namespace nxtmap::gui {
namespace {

TEST(WheelTurnsTest, AStraightMoveTurnsBothWheelsAlikeAndATurnOppositeWays) {
  protocol::Capabilities caps;
  caps.wheel_diameter_m = 0.056;
  caps.track_width_m = 0.12;
  const double deg_per_m = 360.0 / (std::numbers::pi * 0.056);
  const WheelTurns straight = WheelTurnsAlong({{0, 0, 0}, {0.1, 0, 0}}, caps);
  EXPECT_NEAR(straight.left_deg, 0.1 * deg_per_m, 1e-9);
  EXPECT_NEAR(straight.right_deg, 0.1 * deg_per_m, 1e-9);
  const WheelTurns turn = WheelTurnsAlong({{0, 0, 0}, {0, 0, std::numbers::pi / 2}}, caps);
  EXPECT_NEAR(turn.right_deg, std::numbers::pi / 2 * 0.06 * deg_per_m, 1e-9);
  EXPECT_NEAR(turn.left_deg, -turn.right_deg, 1e-9);
  EXPECT_EQ(WheelTurnsAlong({}, caps).left_deg, 0.0);
}

TEST(RobotPanelTest, ShowsTheBatteryFromTheRobotsReportAndWarnsWhenLow) {
  RobotPanel panel;
  EXPECT_EQ(panel.battery_label()->text(), "-");
  host::LinkReport r;
  r.open = true;
  r.battery_v = 7.84;
  r.stats.smoothed_rtt_s = 0.0123;
  panel.SetLink(r);
  EXPECT_EQ(panel.battery_label()->text(), "7.84 V");
  EXPECT_EQ(panel.rtt_label()->text(), "12.30 ms");
  r.battery_v = 6.21;
  panel.SetLink(r);
  EXPECT_EQ(panel.battery_label()->text(), "6.21 V (low)");
  panel.Clear();
  EXPECT_EQ(panel.battery_label()->text(), "-");
  EXPECT_EQ(panel.rtt_label()->text(), "-");
}

TEST(RobotPanelTest, ShowsTheLastSonarRangeAndTheWheels) {
  RobotPanel panel;
  auto v = std::make_shared<host::ViewSnapshot>(*testing::MakeTestSnapshot());
  auto session = std::make_shared<SessionSnapshot>(*v->session);
  session->last_readings = {SonarReading{0.0, 0.42, Pose2{}}};
  session->odometry_path = {{0, 0, 0}, {0.1, 0, 0}};
  v->session = session;
  v->last_range_m = 0.42;
  panel.SetSnapshot(v);
  EXPECT_EQ(panel.range_label()->text(), "0.420 m");
  EXPECT_EQ(panel.wheels_label()->text(), "L 205 deg, R 205 deg (from poses)");
  EXPECT_NE(panel.wheels_label()->toolTip().indexOf("poses imply"), -1);
  v->last_range_m.reset();
  panel.SetSnapshot(v);
  EXPECT_EQ(panel.range_label()->text(), "no echo");
}

// The robot's own counts win over the poses' figure once a link report carries them, and
// stay until the panel is cleared.
TEST(RobotPanelTest, TheWheelsAreTheRobotsTachoCountsWhenItReportsThem) {
  RobotPanel panel;
  EXPECT_EQ(panel.wheels_label()->text(), "-");
  auto v = std::make_shared<host::ViewSnapshot>(*testing::MakeTestSnapshot());
  auto session = std::make_shared<SessionSnapshot>(*v->session);
  session->odometry_path = {{0, 0, 0}, {0.1, 0, 0}};
  v->session = session;
  panel.SetSnapshot(v);
  host::LinkReport r;
  r.open = true;
  panel.SetLink(r);  // no tacho report yet
  EXPECT_EQ(panel.wheels_label()->text(), "L 205 deg, R 205 deg (from poses)");
  r.tacho = protocol::TachoReport{1234, 1190};
  panel.SetLink(r);
  EXPECT_EQ(panel.wheels_label()->text(), "L 1234 deg, R 1190 deg (tacho)");
  EXPECT_NE(panel.wheels_label()->toolTip().indexOf("rotation counts"), -1);
  panel.SetSnapshot(v);  // a new snapshot does not hide them
  EXPECT_EQ(panel.wheels_label()->text(), "L 1234 deg, R 1190 deg (tacho)");
  r.tacho = protocol::TachoReport{-5, 2147483647};
  panel.SetLink(r);
  EXPECT_EQ(panel.wheels_label()->text(), "L -5 deg, R 2147483647 deg (tacho)");
  panel.Clear();
  EXPECT_EQ(panel.wheels_label()->text(), "-");
  panel.SetSnapshot(v);
  EXPECT_EQ(panel.wheels_label()->text(), "L 205 deg, R 205 deg (from poses)");
}

TEST(RobotPanelTest, TheCheckButtonsAskForTheirCheckAndShowWhatItFound) {
  RobotPanel panel;
  QSignalSpy asked(&panel, &RobotPanel::CheckRequested);
  EXPECT_FALSE(panel.check_button(host::RobotCheck::kPingSonar)->isEnabled());  // until connected
  panel.SetChecksEnabled(true);
  QTest::mouseClick(panel.check_button(host::RobotCheck::kTurn90), Qt::LeftButton);
  ASSERT_EQ(asked.count(), 1);
  EXPECT_EQ(asked.front().front().value<host::RobotCheck>(), host::RobotCheck::kTurn90);
  panel.SetCheckResult({host::RobotCheck::kPingSonar, "ping the sonar: 0.310 m", 0.31, std::nullopt});
  EXPECT_EQ(panel.check_label()->text(), "ping the sonar: 0.310 m");
  EXPECT_EQ(panel.range_label()->text(), "0.310 m");
}

}  // namespace
}  // namespace nxtmap::gui
