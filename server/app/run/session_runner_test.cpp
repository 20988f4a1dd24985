#include "server/app/run/session_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/testing/temp_files.h"

namespace nxtmap::app {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_session_runner", name).string();
}

RunOptions ShortSimRun(const std::string& out_dir) {
  RunOptions o;
  o.robot = "sim:default";
  o.particles = 4;
  o.seed = 11;
  o.out_dir = out_dir;
  return o;
}

// Reads metrics.json at every progress report: it must be there and parse every time, from
// the first report on (the file is written before the first step and after every sweep).
class MetricsReader final : public RunObserver {
 public:
  explicit MetricsReader(std::string path) : path_(std::move(path)) {}
  void OnProgress(const RunProgress& progress) override {
    const std::string text = test_support::ReadFile(path_);
    const nlohmann::json m = nlohmann::json::parse(text, nullptr, false);
    if (m.is_discarded()) {
      bad_reads.push_back("unparseable at sweep " + std::to_string(progress.counters.sweeps) +
                          ": '" + text + "'");
      return;
    }
    ends.push_back(m.value("end", ""));
    // Written after every sweep: at most the sweep just reported is missing.
    const int sweeps = m.value("sweeps", -1);
    if (sweeps < progress.counters.sweeps - 1 || sweeps > progress.counters.sweeps) {
      bad_reads.push_back("sweeps " + std::to_string(sweeps) + " at sweep " +
                          std::to_string(progress.counters.sweeps));
    }
    if (!m.contains("link")) bad_reads.push_back("no link statistics");
  }
  std::vector<std::string> ends;
  std::vector<std::string> bad_reads;

 private:
  std::string path_;
};

TEST(SessionRunnerTest, MetricsJsonIsCompleteFromTheStartAndAfterEverySweep) {
  const std::string out = TempDir("metrics");
  MetricsReader reader(out + "/metrics.json");
  SessionRunner runner(ShortSimRun(out));
  runner.SetObserver(&reader);
  const Result<RunSummary> summary = runner.Run();
  ASSERT_TRUE(summary.ok()) << summary.error().ToString();
  EXPECT_GT(summary->counters.sweeps, 2);
  EXPECT_TRUE(reader.bad_reads.empty()) << reader.bad_reads.front();
  ASSERT_GT(reader.ends.size(), 3u);
  for (const std::string& end : reader.ends) EXPECT_EQ(end, "running");
  const nlohmann::json last = nlohmann::json::parse(test_support::ReadFile(out + "/metrics.json"));
  EXPECT_EQ(last["end"], "finished");
  EXPECT_EQ(last["sweeps"], summary->counters.sweeps);
  EXPECT_FALSE(last["scores"].is_null());
  fs::remove_all(out);
}

TEST(SessionRunnerTest, AnEarlierSessionIsRefusedBeforeTheRobotIsContacted) {
  const std::string out = TempDir("earlier");
  fs::create_directories(out);
  std::ofstream(out + "/session.log") << "earlier\n";
  RunOptions o = ShortSimRun(out);
  o.robot = "tcp://127.0.0.1:1";  // never reached: the folder is refused first
  SessionRunner runner(o);
  const Result<RunSummary> r = runner.Run();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("holds an earlier session (session.log)"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(r.error().message.find("cannot reach"), std::string::npos) << r.error().message;
  EXPECT_EQ(test_support::ReadFile(out + "/session.log"), "earlier\n");
  fs::remove_all(out);
}

TEST(SessionRunnerTest, AFolderItCreatedForARobotItNeverReachedIsRemoved) {
  const std::string root = TempDir("unreached");
  RunOptions o = ShortSimRun(root + "/session");
  o.robot = "tcp://127.0.0.1:1";
  o.connect_timeout_override = std::chrono::seconds(1);
  SessionRunner runner(o);
  const Result<RunSummary> r = runner.Run();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("cannot reach the robot at tcp://127.0.0.1:1"),
            std::string::npos)
      << r.error().message;
  EXPECT_FALSE(fs::exists(root));
}

TEST(SessionRunnerTest, ExitCodesFollowTheKindOfFailure) {
  EXPECT_EQ(ExitCodeFor(StartFailure::kBadInput), 2);
  EXPECT_EQ(ExitCodeFor(StartFailure::kUnreachable), 3);
  EXPECT_EQ(ExitCodeFor(StartFailure::kFailed), 5);
  EXPECT_EQ(ExitCodeFor(RunEnd::kFinished, 0), 0);
  EXPECT_EQ(ExitCodeFor(RunEnd::kStopped, 2), 130);
  EXPECT_EQ(ExitCodeFor(RunEnd::kStopped, 0), 0);  // the GUI's Stop
  EXPECT_EQ(ExitCodeFor(RunEnd::kLinkLost, 0), 4);
  EXPECT_EQ(ExitCodeFor(RunEnd::kFailed, 0), 5);
}

TEST(SessionRunnerTest, TheStepThatFailedDecidesTheKind) {
  const std::string root = TempDir("kinds");
  // A device that is not there (kNotFound) is still an unreachable robot.
  RunOptions serial = ShortSimRun(root + "/serial");
  serial.robot = "serial:///dev/nxtmap-no-such-tty";
  serial.connect_timeout_override = std::chrono::seconds(1);
  SessionRunner unreachable(serial);
  ASSERT_FALSE(unreachable.Run().ok());
  EXPECT_EQ(unreachable.start_failure(), StartFailure::kUnreachable);
  // A world that is not there is bad input.
  RunOptions world = ShortSimRun(root + "/world");
  world.robot = "sim:/nonexistent/world.yaml";
  SessionRunner bad(world);
  ASSERT_FALSE(bad.Run().ok());
  EXPECT_EQ(bad.start_failure(), StartFailure::kBadInput);
  EXPECT_FALSE(fs::exists(root));
}

}  // namespace
}  // namespace nxtmap::app
