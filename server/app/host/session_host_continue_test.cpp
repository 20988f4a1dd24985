// SessionHost::Continue against the simulated robot in process: a short session stopped
// after two sweeps is continued at once, without Start, through its replay to the end with
// the robot; the new folder's log replays to its map.pgm. Continue asks for a log, and an
// idle host.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/testing/temp_files.h"
#include "server/app/host/session_host.h"
#include "server/app/host/testing/recording_sink.h"
#include "server/app/run/replay.h"
#include "server/app/run/testing/recorded_session.h"

namespace nxtmap::host {
namespace {

using testing::RecordingSink;
using testing::WaitForPhase;

std::string TempDir(const std::string& name) { return test_support::FreshTempDir("nxtmap_host", name).string(); }

TEST(SessionHostContinueTest, ContinueReplaysTheSavedLogThenGoesOnWithTheRobot) {
  const std::string earlier = TempDir("continue_earlier");
  app::testing::RecordShortSimSession(earlier, 2);
  const std::string out = TempDir("continue_on");
  RecordingSink sink;
  SessionHost host(sink);
  app::RunOptions o;
  o.robot = "sim:default";
  o.out_dir = out;
  EXPECT_FALSE(host.Continue(o));  // no log to continue
  o.continue_log = earlier + "/session.log";
  ASSERT_TRUE(host.Continue(o));
  EXPECT_FALSE(host.Continue(o));  // one at a time
  ASSERT_TRUE(sink.WaitForSummary()) << sink.log();
  ASSERT_TRUE(WaitForPhase(host, HostPhase::kIdle));
  const app::RunSummary summary = *sink.summary();
  EXPECT_EQ(summary.end, app::RunEnd::kFinished) << summary.message;
  EXPECT_GT(summary.counters.sweeps, 2);
  const std::string log = sink.log();
  EXPECT_NE(log.find("session started"), std::string::npos) << log;
  EXPECT_NE(log.find("going on with the robot"), std::string::npos) << log;

  const std::string replay_out = TempDir("continue_replay");
  Result<app::RunSummary> replayed = app::ReplaySessionLog(out + "/session.log", replay_out);
  ASSERT_TRUE(replayed.ok()) << replayed.error().ToString();
  EXPECT_EQ(replayed->end, app::RunEnd::kFinished) << replayed->message;
  EXPECT_FALSE(test_support::ReadFile(out + "/map.pgm").empty());
  EXPECT_TRUE(test_support::ReadFile(replay_out + "/map.pgm") == test_support::ReadFile(out + "/map.pgm"));
  for (const std::string& dir : {earlier, out, replay_out}) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nxtmap::host
