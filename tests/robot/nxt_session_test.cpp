// A whole headless session on the NXT driver over a link as slow as Bluetooth: the virtual
// brick at 60 ms a telegram in real time (docs/nxt.md §1.8), nxtmap-robot --driver nxt on its
// pty, and nxtmap-server against the robot. A filtered sonar reading then takes longer than
// the robot's 1.5 s watchdog, so the session finishes only if the robot serves the server's
// link while the brick is busy. Three nodes and six readings a sweep keep it short. Run
// again with injected I2C errors, the session still completes and counts what failed.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "common/testing/temp_files.h"
#include "tests/robot/child_process.h"

namespace nxtmap::testing {
namespace {

using namespace std::chrono_literals;

struct SessionRun {
  int exit_code = -1;
  nlohmann::json metrics;
  std::string server_output, robot_output;
};

// The brick in real time at 60 ms a telegram (with `brick_flags`), the robot on its pty,
// the server headless against the robot with the small session's config.
SessionRun RunNxtSession(const std::vector<std::string>& brick_flags, const std::string& name) {
  SessionRun run;
  std::vector<std::string> brick_args{NXTMAP_VIRTUAL_NXT_BIN, "--world", "default", "--clock",
                                      "real", "--telegram-ms", "60"};
  brick_args.insert(brick_args.end(), brick_flags.begin(), brick_flags.end());
  ChildProcess brick(brick_args);
  EXPECT_TRUE(brick.started());
  const std::optional<std::string> device = brick.WaitForLine(R"(serving on (/dev/\S+))", 10s);
  if (!device) {
    ADD_FAILURE() << brick.output();
    return run;
  }
  ChildProcess robot({NXTMAP_ROBOT_BIN, "--driver", "nxt", "--nxt", "serial://" + *device,
                      "--listen", "tcp://127.0.0.1:0"});
  EXPECT_TRUE(robot.started());
  const std::optional<std::string> port = robot.WaitForLine(R"(listening on .* port (\d+))", 20s);
  if (!port) {
    ADD_FAILURE() << robot.output();
    return run;
  }
  const std::filesystem::path out = test_support::FreshTempDir("nxtmap_nxt_session_" + name, "out");
  ChildProcess server({NXTMAP_SERVER_BIN, "--headless", "--robot", "tcp://127.0.0.1:" + *port,
                       "--config", std::string(NXTMAP_ROBOT_TEST_DATA) + "/nxt_small_session.yaml",
                       "--out", out.string()});
  EXPECT_TRUE(server.started());
  run.exit_code = server.WaitForExit(240s);
  run.server_output = server.output();
  // The robot logs its sonar's faults when the server's link is over.
  robot.WaitForLine("(queries retried)", 5s);
  run.robot_output = robot.output();
  std::ifstream metrics_file(out / "metrics.json");
  if (metrics_file) run.metrics = nlohmann::json::parse(metrics_file);
  std::filesystem::remove_all(out);
  return run;
}

void ExpectEveryReachableNodeExplored(const SessionRun& run) {
  ASSERT_EQ(run.exit_code, 0) << run.server_output << "\n--- robot:\n" << run.robot_output;
  const nlohmann::json& metrics = run.metrics;
  // "finished" is the session's own "every reachable node explored". Which nodes are
  // reachable depends on how early the robot brakes for an obstacle at this latency (its
  // predicted stop keeps a larger margin), so the count is bounded, not fixed.
  EXPECT_EQ(metrics["end"], "finished") << metrics.dump(2);
  EXPECT_EQ(metrics["nodes_total"], 3);
  EXPECT_GE(metrics["nodes_explored"].get<int>(), 2) << metrics.dump(2);
  EXPECT_GE(metrics["sweeps"].get<int>(), metrics["nodes_explored"].get<int>());
}

// The number in "sonar on port 4: N queries retried, M failed every try".
int Logged(const std::string& robot_output, const std::string& what) {
  const std::regex re("(\\d+) " + what);
  std::smatch m;
  return std::regex_search(robot_output, m, re) ? std::stoi(m[1].str()) : -1;
}

TEST(NxtSessionTest, FinishesAtSixtyMillisecondsATelegram) {
  const SessionRun run = RunNxtSession({}, "clean");
  ExpectEveryReachableNodeExplored(run);
  EXPECT_EQ(run.metrics["failed_readings"], 0);
  EXPECT_EQ(Logged(run.robot_output, "queries retried"), 0) << run.robot_output;
}

// One I2C transaction in twenty fails on the brick (docs/nxt.md §1.7's 0xDD/0xE0 statuses):
// the driver retries them away, the session maps as without them, and what could not be
// retried is counted, on the robot and in the session's metrics.
TEST(NxtSessionTest, FinishesWithFivePercentI2cErrors) {
  const SessionRun run = RunNxtSession({"--i2c-error-rate", "0.05"}, "i2c");
  ExpectEveryReachableNodeExplored(run);
  const int retried = Logged(run.robot_output, "queries retried");
  const int failed_queries = Logged(run.robot_output, "failed every try");
  EXPECT_GT(retried, 0) << run.robot_output;
  EXPECT_GE(failed_queries, 0) << run.robot_output;
  ASSERT_TRUE(run.metrics.contains("failed_readings")) << run.metrics.dump(2);
  // A reading fails only when every ping of it failed every try.
  EXPECT_LE(run.metrics["failed_readings"].get<int>(), failed_queries);
}

}  // namespace
}  // namespace nxtmap::testing
