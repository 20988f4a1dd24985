// The replay's controls on the worker thread (SessionWorker: Pause, Resume, StepReplay,
// SeekReplay, SetReplaySpeed), the pacing hook of app::ReplaySessionLog, and the replay
// tool bar in the window, against the log of one short simulated session.

#include <gtest/gtest.h>

#include <QAction>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unistd.h>

#include "common/fake_clock.h"
#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/replay_bar.h"
#include "gui/replay_pacer.h"
#include "gui/session_worker.h"
#include "server/app/replay.h"
#include "common/testing/temp_files.h"

namespace nxtmap::gui {
namespace {

constexpr auto kTimeout = std::chrono::seconds(60);

std::string TempDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_replay_control", name).string();
}

// One short simulated session, recorded once for every test here.
class ReplayControlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    live_dir_ = TempDir("live");
    app::RunOptions o;
    o.robot = "sim:default";
    o.particles = 4;
    o.seed = 11;
    o.out_dir = live_dir_;
    app::SessionRunner runner(o);
    ASSERT_TRUE(runner.Run().ok());
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(live_dir_); }
  static std::string log_path() { return live_dir_ + "/session.log"; }
  static std::string live_map() { return test_support::ReadFile(live_dir_ + "/map.pgm"); }

  static std::string live_dir_;
};
std::string ReplayControlTest::live_dir_;

// Records what the worker reports, for waiting on it from the test's thread.
class RecordingSink final : public WorkerSink {
 public:
  void OnPhase(WorkerPhase) override {}
  void OnLink(const LinkReport&) override {}
  void OnLog(const std::string& line, bool) override {
    std::lock_guard lock(mu_);
    log_ += line + "\n";
  }
  void OnSnapshot(std::shared_ptr<const ViewSnapshot> snapshot) override {
    std::lock_guard lock(mu_);
    requests_ = snapshot->session->counters.requests;
  }
  void OnSummary(const app::RunSummary& summary) override {
    std::lock_guard lock(mu_);
    summary_ = summary;
    cv_.notify_all();
  }
  void OnReplayProgress(const ReplayProgress& p) override {
    std::lock_guard lock(mu_);
    progress_.push_back(p);
    cv_.notify_all();
  }

  // Waits for a hold at a step >= `min_step`; its step, or -1.
  int WaitForHold(int min_step = 0) {
    std::unique_lock lock(mu_);
    int step = -1;
    cv_.wait_for(lock, kTimeout, [&] {
      for (std::size_t i = seen_; i < progress_.size(); ++i) {
        if (progress_[i].holding && progress_[i].step >= min_step) {
          step = progress_[i].step;
          seen_ = i + 1;
          return true;
        }
      }
      return false;
    });
    return step;
  }
  bool WaitForSummary() {
    std::unique_lock lock(mu_);
    return cv_.wait_for(lock, kTimeout, [&] { return summary_.has_value(); });
  }
  int last_step() {
    std::lock_guard lock(mu_);
    return progress_.empty() ? -1 : progress_.back().step;
  }
  int requests() {
    std::lock_guard lock(mu_);
    return requests_;
  }
  std::string log() {
    std::lock_guard lock(mu_);
    return log_;
  }
  app::RunSummary summary() {
    std::lock_guard lock(mu_);
    return *summary_;
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<ReplayProgress> progress_;
  std::size_t seen_ = 0;
  int requests_ = 0;
  std::string log_;
  std::optional<app::RunSummary> summary_;
};

// Starts the replay of `log` into `out` and pauses it: the step it is held before, or -1.
int StartPausedReplay(SessionWorker& worker, RecordingSink& sink, const std::string& log,
                      const std::string& out) {
  if (!worker.Replay(log, out) || !worker.Pause()) return -1;
  return sink.WaitForHold();
}

// Resumes a held replay and checks it runs to the end with the live session's map.
void ExpectResumedToTheEnd(SessionWorker& worker, RecordingSink& sink, const std::string& out,
                           const std::string& live_map) {
  ASSERT_TRUE(worker.Resume());
  ASSERT_TRUE(sink.WaitForSummary());
  EXPECT_EQ(sink.summary().end, app::RunEnd::kFinished) << sink.summary().message;
  EXPECT_TRUE(test_support::ReadFile(out + "/map.pgm") == live_map);
}

TEST_F(ReplayControlTest, PauseStopsTheReplayAndResumeLetsItFinishWithTheLiveMap) {
  const std::string out = TempDir("pause");
  RecordingSink sink;
  SessionWorker worker(sink);
  const int held_at = StartPausedReplay(worker, sink, log_path(), out);
  ASSERT_GE(held_at, 0) << sink.log();
  EXPECT_TRUE(worker.replay_paused());
  EXPECT_TRUE(worker.holding());
  const int requests = sink.requests();
  // Held: nothing moves (the worker waits on its condition variable).
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(sink.last_step(), held_at);
  EXPECT_EQ(sink.requests(), requests);
  EXPECT_EQ(worker.phase(), WorkerPhase::kReplaying);

  ExpectResumedToTheEnd(worker, sink, out, live_map());
  EXPECT_GT(sink.last_step(), held_at);
  std::filesystem::remove_all(out);
}

TEST_F(ReplayControlTest, StepRunsExactlyOneSessionStep) {
  const std::string out = TempDir("step");
  RecordingSink sink;
  SessionWorker worker(sink);
  const int held_at = StartPausedReplay(worker, sink, log_path(), out);
  ASSERT_GE(held_at, 0);
  const int requests = sink.requests();

  ASSERT_TRUE(worker.StepReplay());
  EXPECT_EQ(sink.WaitForHold(), held_at + 1);
  EXPECT_EQ(sink.requests(), requests + 1);  // one robot request more
  // Two steps asked quickly: two steps (held in between or not), then held again.
  ASSERT_TRUE(worker.StepReplay());
  ASSERT_TRUE(worker.StepReplay());
  EXPECT_EQ(sink.WaitForHold(held_at + 3), held_at + 3);
  EXPECT_EQ(sink.requests(), requests + 3);

  ASSERT_TRUE(worker.Stop());
  ASSERT_TRUE(sink.WaitForSummary());
  EXPECT_EQ(sink.summary().end, app::RunEnd::kStopped);
  std::filesystem::remove_all(out);
}

TEST_F(ReplayControlTest, SeekRunsForwardOrReplaysFromTheStartAndKeepsThePause) {
  const std::string out = TempDir("seek");
  RecordingSink sink;
  SessionWorker worker(sink);
  const int held_at = StartPausedReplay(worker, sink, log_path(), out);
  ASSERT_GE(held_at, 0);
  const int offset = held_at - sink.requests();  // requests made before the first step

  ASSERT_TRUE(worker.SeekReplay(held_at + 12));
  EXPECT_EQ(sink.WaitForHold(held_at + 12), held_at + 12);
  EXPECT_EQ(sink.requests(), held_at + 12 - offset);
  ASSERT_TRUE(worker.SeekReplay(held_at + 5));  // behind: from the start
  EXPECT_EQ(sink.WaitForHold(), held_at + 5);
  EXPECT_EQ(sink.requests(), held_at + 5 - offset);
  EXPECT_NE(sink.log().find("seeking back to step " + std::to_string(held_at + 5)), std::string::npos);

  // Deterministic: resumed after the seek back, the replay still ends with the live map.
  ExpectResumedToTheEnd(worker, sink, out, live_map());
  std::filesystem::remove_all(out);
}

TEST_F(ReplayControlTest, TheStepHookSeesEveryStepInLogOrderAndChangesNoOutput) {
  const std::string out = TempDir("hook");
  std::vector<app::ReplayStep> steps;
  app::ReplayOptions options;
  options.before_step = [&](const app::ReplayStep& s) { steps.push_back(s); };
  Result<app::RunSummary> summary = app::ReplaySessionLog(log_path(), out, options);
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary->end, app::RunEnd::kFinished);
  EXPECT_TRUE(test_support::ReadFile(out + "/map.pgm") == live_map());
  ASSERT_GT(steps.size(), 10u);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].index, static_cast<int>(i));
    EXPECT_EQ(steps[i].total, steps[0].total);
    if (i > 0) {
      EXPECT_GE(steps[i].log_time_s, steps[i - 1].log_time_s);
      EXPECT_GE(steps[i].robot_time_s, steps[i - 1].robot_time_s);
    }
    EXPECT_LE(steps[i].log_time_s, steps[i].log_end_s);
    EXPECT_LE(steps[i].robot_time_s, steps[i].robot_end_s);
  }
  EXPECT_DOUBLE_EQ(steps[0].robot_time_s, 0.0);
  // The simulated robot's clock, not the server's: the session ran as fast as possible, its
  // robot (sweeps of 23 readings, moves at the simulated speed) took far longer.
  EXPECT_GT(steps.back().robot_time_s, 10.0 * (steps.back().log_time_s - steps.front().log_time_s));
  // Every step but the last (which finds nothing left to explore) makes one request.
  EXPECT_GE(steps[0].total + 1, static_cast<int>(steps.size()));

  // The pacing these steps ask for (a fake clock, no work): the robot's span over the speed.
  const double span = steps.back().robot_time_s - steps.front().robot_time_s;
  ASSERT_GT(span, 0.0);
  for (double speed : {0.25, 1.0, 4.0, kAsFastAsPossible}) {
    FakeClock clock;
    ReplayPacer pacer(clock);
    double waited = 0.0;
    for (const app::ReplayStep& s : steps) {
      const Duration wait = pacer.WaitBefore(s.robot_time_s, speed);
      waited += ToSeconds(wait);
      clock.Advance(wait);
    }
    EXPECT_NEAR(waited, speed > 0.0 ? span / speed : 0.0, 1e-6) << "speed " << speed;
  }
  std::filesystem::remove_all(out);
}

TEST_F(ReplayControlTest, TheWindowsReplayBarShowsAPausedReplayAndSteps) {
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
  EXPECT_DOUBLE_EQ(window.worker().replay_speed(), 4.0);
  bar.Faster();
  EXPECT_DOUBLE_EQ(window.worker().replay_speed(), 16.0);
  window.EmergencyStop();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.phase() == WorkerPhase::kIdle; }, 30'000));
  EXPECT_FALSE(bar.slider()->isEnabled());
  EXPECT_EQ(parameters->toPlainText(), own_config);  // back to what a new session would use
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
  EXPECT_EQ(window.findChild<QPushButton*>("emergency_stop")->shortcut(), QKeySequence(Qt::Key_Escape));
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
