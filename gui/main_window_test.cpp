// The main window's replay tool bar, driving a replay of one short simulated session's log
// through the host, and the window's keyboard shortcuts. The replay's controls themselves
// are tested through the host alone (server/app/host/replay_gate_test.cpp).

#include "gui/main_window.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <filesystem>
#include <string>

#include "common/testing/temp_files.h"
#include "server/app/run/testing/recorded_session.h"
#include "gui/map_view.h"
#include "gui/replay_bar.h"

namespace nxtmap::gui {
namespace {

std::string TempDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_main_window", name).string();
}

// One short simulated session, recorded once for the replay test.
class MainWindowReplayTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    live_dir_ = TempDir("live");
    app::testing::RecordShortSimSession(live_dir_);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(live_dir_); }
  static std::string log_path() { return live_dir_ + "/session.log"; }

  static std::string live_dir_;
};
std::string MainWindowReplayTest::live_dir_;

TEST_F(MainWindowReplayTest, TheReplayBarShowsAPausedReplayAndSteps) {
  const std::string out = TempDir("window");
  MainWindow window(app::RunOptions{});
  window.show();
  ReplayBar& bar = window.replay_bar();
  EXPECT_FALSE(bar.slider()->isEnabled());
  const auto* parameters = window.findChild<QPlainTextEdit*>("parameters");
  ASSERT_NE(parameters, nullptr);
  const QString own_config = parameters->toPlainText();
  ASSERT_TRUE(window.ReplayLog(QString::fromStdString(log_path()), QString::fromStdString(out)));
  // The Config box shows the replayed session's config (4 maps), not the window's.
  EXPECT_TRUE(parameters->toPlainText().contains("maps: 4\n")) << parameters->toPlainText().toStdString();
  ASSERT_TRUE(window.TogglePause());
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar.position_label()->text().contains("paused"); }, 30'000))
      << bar.position_label()->text().toStdString();
  EXPECT_TRUE(bar.slider()->isEnabled());
  EXPECT_TRUE(bar.step_action()->isEnabled());
  EXPECT_EQ(window.findChild<QLabel*>("status_phase")->text(), "session: replaying (paused)");
  EXPECT_EQ(window.findChild<QAction*>("pause_resume")->text(), "Resume");
  const int at = bar.slider()->value();
  bar.step_action()->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar.slider()->value() == at + 1; }, 30'000));
  bar.SetSpeed(4.0);
  EXPECT_DOUBLE_EQ(window.host().replay_speed(), 4.0);
  bar.Faster();
  EXPECT_DOUBLE_EQ(window.host().replay_speed(), 8.0);
  bar.Faster();
  EXPECT_DOUBLE_EQ(window.host().replay_speed(), 16.0);
  window.EmergencyStop();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, 30'000));
  EXPECT_FALSE(bar.step_action()->isEnabled());
  EXPECT_TRUE(bar.slider()->isEnabled());  // a seek replays it again
  EXPECT_EQ(parameters->toPlainText(), own_config);  // back to what a new session would use
  std::filesystem::remove_all(out);
}

// After the end the slider still seeks: the log is replayed again, paused at that step.
TEST_F(MainWindowReplayTest, ASeekAfterTheEndReplaysToThatStep) {
  MainWindow window(app::RunOptions{});
  window.show();
  ReplayBar& bar = window.replay_bar();
  ASSERT_TRUE(window.ReplayLog(QString::fromStdString(log_path())));
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, 60'000));
  ASSERT_TRUE(window.last_summary().has_value());
  const int steps = bar.slider()->maximum();
  ASSERT_GT(steps, 4);
  EXPECT_TRUE(bar.slider()->isEnabled());
  EXPECT_TRUE(bar.position_label()->text().contains("replay ended")) << bar.position_label()->text().toStdString();
  const std::string out = window.out_dir();
  emit bar.SeekRequested(3);
  EXPECT_EQ(window.phase(), host::HostPhase::kReplaying);
  EXPECT_EQ(window.out_dir(), out);  // the same folder, not a new one a seek
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.host().holding() && bar.slider()->value() == 3; }, 60'000))
      << bar.position_label()->text().toStdString();
  window.EmergencyStop();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == host::HostPhase::kIdle; }, 60'000));
  std::filesystem::remove_all(out);
}

TEST(MainWindowShortcutTest, TheCommonActionsHaveTheirKeys) {
  MainWindow window(app::RunOptions{});
  const auto keys = [&](const char* name) {
    QAction* a = window.findChild<QAction*>(name);
    return a != nullptr ? a->shortcuts() : QList<QKeySequence>{};
  };
  EXPECT_EQ(keys("fit"), QList<QKeySequence>{QKeySequence(Qt::Key_F)});
  EXPECT_TRUE(keys("zoom_in").contains(QKeySequence(Qt::Key_Plus)));
  EXPECT_TRUE(keys("zoom_out").contains(QKeySequence(Qt::Key_Minus)));
  EXPECT_EQ(keys("pause_resume"), QList<QKeySequence>{QKeySequence(Qt::Key_Space)});
  EXPECT_EQ(keys("replay_step"), QList<QKeySequence>{QKeySequence(Qt::Key_Period)});
  EXPECT_EQ(keys("follow_robot"), QList<QKeySequence>{QKeySequence(Qt::Key_R)});
  // Triggering them acts on the view.
  const double scale = window.map_view().scale();
  window.findChild<QAction*>("zoom_in")->trigger();
  EXPECT_GT(window.map_view().scale(), scale);
  window.findChild<QAction*>("follow_robot")->trigger();
  EXPECT_TRUE(window.map_view().follow_robot());
  window.findChild<QAction*>("fit")->trigger();  // a fit ends following
  EXPECT_FALSE(window.map_view().follow_robot());
  EXPECT_FALSE(window.findChild<QAction*>("follow_robot")->isChecked());
}

}  // namespace
}  // namespace nxtmap::gui
