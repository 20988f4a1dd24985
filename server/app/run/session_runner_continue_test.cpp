// --stop-after-sweeps on a continued session (session_runner.h): its end message says how
// many sweeps were done, also when the earlier log held as many or more, whose replay is
// not stopped part-way.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/testing/temp_files.h"
#include "server/app/run/session_runner.h"
#include "server/app/run/testing/recorded_session.h"

namespace nxtmap::app {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_session_runner_continue", name).string();
}

// An earlier session stopped after 2 sweeps, continued with --stop-after-sweeps `sweeps`.
RunSummary ContinueStoppingAfter(const std::string& name, int sweeps) {
  const std::string earlier = TempDir(name + "_earlier");
  testing::RecordShortSimSession(earlier, 2);
  RunOptions o;
  o.robot = "sim:default";
  o.out_dir = TempDir(name);
  o.continue_log = earlier + "/session.log";
  o.stop_after_sweeps = sweeps;
  SessionRunner runner(o);
  Result<RunSummary> run = runner.Run();
  EXPECT_TRUE(run.ok()) << run.error().ToString();
  const nlohmann::json metrics = nlohmann::json::parse(test_support::ReadFile(o.out_dir + "/metrics.json"));
  EXPECT_EQ(metrics["message"], run.ok() ? run->message : "");
  fs::remove_all(earlier);
  fs::remove_all(o.out_dir);
  return run.ok() ? *run : RunSummary{};
}

TEST(SessionRunnerContinueTest, AStopWithinTheReplayedSweepsComesAtTheLogsEndAndSaysSo) {
  const RunSummary summary = ContinueStoppingAfter("within", 1);
  EXPECT_EQ(summary.end, RunEnd::kStopped);
  EXPECT_EQ(summary.counters.sweeps, 2);
  EXPECT_NE(summary.message.find("stopped after 2 sweeps (--stop-after-sweeps 1: the earlier session's 2 "
                                 "sweeps are replayed before a stop)"),
            std::string::npos)
      << summary.message;
  EXPECT_NE(summary.message.find("before the robot was asked anything"), std::string::npos) << summary.message;
}

TEST(SessionRunnerContinueTest, AStopBeyondTheReplayedSweepsComesWhereAsked) {
  const RunSummary summary = ContinueStoppingAfter("beyond", 3);
  EXPECT_EQ(summary.end, RunEnd::kStopped);
  EXPECT_EQ(summary.counters.sweeps, 3);
  EXPECT_NE(summary.message.find("stopped after 3 sweeps (--stop-after-sweeps); go on with --continue"),
            std::string::npos)
      << summary.message;
}

}  // namespace
}  // namespace nxtmap::app
