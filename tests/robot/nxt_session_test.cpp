// A whole headless session on the NXT driver over a link as slow as Bluetooth: the virtual
// brick at 60 ms a telegram in real time (docs/nxt.md §1.8), nxtmap-robot --driver nxt on its
// pty, and nxtmap-server against the robot. A filtered sonar reading then takes longer than
// the robot's 1.5 s watchdog, so the session finishes only if the robot serves the server's
// link while the brick is busy. Three nodes and six readings a sweep keep it short.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/testing/temp_files.h"
#include "tests/robot/child_process.h"

namespace nxtmap::testing {
namespace {

using namespace std::chrono_literals;

TEST(NxtSessionTest, FinishesAtSixtyMillisecondsATelegram) {
  ChildProcess brick({NXTMAP_VIRTUAL_NXT_BIN, "--world", "default", "--clock", "real",
                      "--telegram-ms", "60"});
  ASSERT_TRUE(brick.started());
  const std::optional<std::string> device = brick.WaitForLine(R"(serving on (/dev/\S+))", 10s);
  ASSERT_TRUE(device.has_value()) << brick.output();

  ChildProcess robot({NXTMAP_ROBOT_BIN, "--driver", "nxt", "--nxt", "serial://" + *device,
                      "--listen", "tcp://127.0.0.1:0"});
  ASSERT_TRUE(robot.started());
  const std::optional<std::string> port = robot.WaitForLine(R"(listening on .* port (\d+))", 20s);
  ASSERT_TRUE(port.has_value()) << robot.output();

  const std::filesystem::path out = test_support::FreshTempDir("nxtmap_nxt_session", "out");
  ChildProcess server({NXTMAP_SERVER_BIN, "--headless", "--robot", "tcp://127.0.0.1:" + *port,
                       "--config", std::string(NXTMAP_ROBOT_TEST_DATA) + "/nxt_small_session.yaml",
                       "--out", out.string()});
  ASSERT_TRUE(server.started());
  const int exit_code = server.WaitForExit(240s);
  ASSERT_EQ(exit_code, 0) << server.output() << "\n--- robot:\n" << robot.output();

  std::ifstream metrics_file(out / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(metrics_file);
  // "finished" is the session's own "every reachable node explored". Which nodes are
  // reachable depends on how early the robot brakes for an obstacle at this latency (its
  // predicted stop keeps a larger margin), so the count is bounded, not fixed.
  EXPECT_EQ(metrics["end"], "finished") << metrics.dump(2);
  EXPECT_EQ(metrics["nodes_total"], 3);
  EXPECT_GE(metrics["nodes_explored"].get<int>(), 2) << metrics.dump(2);
  EXPECT_GE(metrics["sweeps"].get<int>(), metrics["nodes_explored"].get<int>());
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace nxtmap::testing
