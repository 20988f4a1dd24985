// The replay's controls on the host's thread (SessionHost: Pause, Resume, StepReplay,
// SeekReplay; ReplayGate) and the pacing hook of app::ReplaySessionLog, against the log of
// one short simulated session.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "common/fake_clock.h"
#include "common/testing/temp_files.h"
#include "server/app/run/testing/recorded_session.h"
#include "server/app/host/replay_pacer.h"
#include "server/app/host/session_host.h"
#include "server/app/host/testing/recording_sink.h"
#include "server/app/run/replay.h"

namespace nxtmap::host {
namespace {

using testing::RecordingSink;

std::string TempDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_replay_control", name).string();
}

// One short simulated session, recorded once for every test here.
class ReplayGateTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    live_dir_ = TempDir("live");
    app::testing::RecordShortSimSession(live_dir_);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(live_dir_); }
  static std::string log_path() { return live_dir_ + "/session.log"; }
  static std::string live_map() { return test_support::ReadFile(live_dir_ + "/map.pgm"); }

  static std::string live_dir_;
};
std::string ReplayGateTest::live_dir_;

// Starts the replay of `log` into `out` and pauses it: the step it is held before, or -1.
int StartPausedReplay(SessionHost& host, RecordingSink& sink, const std::string& log,
                      const std::string& out) {
  if (!host.Replay(log, out) || !host.Pause()) return -1;
  return sink.WaitForHold();
}

// Resumes a held replay and checks it runs to the end with the live session's map.
void ExpectResumedToTheEnd(SessionHost& host, RecordingSink& sink, const std::string& out,
                           const std::string& live_map) {
  ASSERT_TRUE(host.Resume());
  ASSERT_TRUE(sink.WaitForSummary());
  EXPECT_EQ(sink.summary()->end, app::RunEnd::kFinished) << sink.summary()->message;
  EXPECT_TRUE(test_support::ReadFile(out + "/map.pgm") == live_map);
}

TEST_F(ReplayGateTest, PauseStopsTheReplayAndResumeLetsItFinishWithTheLiveMap) {
  const std::string out = TempDir("pause");
  RecordingSink sink;
  SessionHost host(sink);
  const int held_at = StartPausedReplay(host, sink, log_path(), out);
  ASSERT_GE(held_at, 0) << sink.log();
  EXPECT_TRUE(host.replay_paused());
  EXPECT_TRUE(host.holding());
  const int requests = sink.requests();
  // Held: nothing moves (the host's thread waits on its condition variable).
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(sink.last_step(), held_at);
  EXPECT_EQ(sink.requests(), requests);
  EXPECT_EQ(host.phase(), HostPhase::kReplaying);

  ExpectResumedToTheEnd(host, sink, out, live_map());
  EXPECT_GT(sink.last_step(), held_at);
  std::filesystem::remove_all(out);
}

TEST_F(ReplayGateTest, StepRunsExactlyOneSessionStep) {
  const std::string out = TempDir("step");
  RecordingSink sink;
  SessionHost host(sink);
  const int held_at = StartPausedReplay(host, sink, log_path(), out);
  ASSERT_GE(held_at, 0);
  const int requests = sink.requests();

  ASSERT_TRUE(host.StepReplay());
  EXPECT_EQ(sink.WaitForHold(), held_at + 1);
  EXPECT_EQ(sink.requests(), requests + 1);  // one robot request more
  // Two steps asked quickly: two steps (held in between or not), then held again.
  ASSERT_TRUE(host.StepReplay());
  ASSERT_TRUE(host.StepReplay());
  EXPECT_EQ(sink.WaitForHold(held_at + 3), held_at + 3);
  EXPECT_EQ(sink.requests(), requests + 3);

  ASSERT_TRUE(host.Stop());
  ASSERT_TRUE(sink.WaitForSummary());
  EXPECT_EQ(sink.summary()->end, app::RunEnd::kStopped);
  std::filesystem::remove_all(out);
}

TEST_F(ReplayGateTest, SeekRunsForwardOrReplaysFromTheStartAndKeepsThePause) {
  const std::string out = TempDir("seek");
  RecordingSink sink;
  SessionHost host(sink);
  const int held_at = StartPausedReplay(host, sink, log_path(), out);
  ASSERT_GE(held_at, 0);
  const int offset = held_at - sink.requests();  // requests made before the first step

  ASSERT_TRUE(host.SeekReplay(held_at + 12));
  EXPECT_EQ(sink.WaitForHold(held_at + 12), held_at + 12);
  EXPECT_EQ(sink.requests(), held_at + 12 - offset);
  ASSERT_TRUE(host.SeekReplay(held_at + 5));  // behind: from the start
  EXPECT_EQ(sink.WaitForHold(), held_at + 5);
  EXPECT_EQ(sink.requests(), held_at + 5 - offset);
  EXPECT_NE(sink.log().find("seeking back to step " + std::to_string(held_at + 5)), std::string::npos);

  // Deterministic: resumed after the seek back, the replay still ends with the live map.
  ExpectResumedToTheEnd(host, sink, out, live_map());
  std::filesystem::remove_all(out);
}

TEST_F(ReplayGateTest, TheStepHookSeesEveryStepInLogOrderAndChangesNoOutput) {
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

}  // namespace
}  // namespace nxtmap::host
