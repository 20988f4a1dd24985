#pragma once
// Runs the conformance suite (protocol/conformance) against an nxtmap-robot started for
// the test, and the checks of a full pass; test use only.

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/clock.h"
#include "protocol/conformance/conformance.h"
#include "protocol/transport/tcp_stream.h"
#include "tests/robot/child_process.h"

namespace nxtmap::conformance::testing {

inline const CheckResult* Find(const ConformanceReport& report, const std::string& id) {
  for (const CheckResult& r : report.results) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

// Starts nxtmap-robot with `args` listening on a free port and runs the whole suite on it;
// `log` gets the suite's lines. When `watchdog_line` is not null it gets the robot's own
// log line on the watchdog's stop ("watchdog: the server was silent for ...").
inline ConformanceReport RunAgainstRobot(std::vector<std::string> args, std::string& log,
                                         std::optional<std::string>* watchdog_line = nullptr) {
  using namespace std::chrono_literals;
  args.insert(args.begin(), {NXTMAP_ROBOT_BIN, "--listen", "tcp://127.0.0.1:0"});
  nxtmap::testing::ChildProcess robot(args);
  EXPECT_TRUE(robot.started());
  const std::optional<std::string> port = robot.WaitForLine(R"(listening on .* port (\d+))", 20s);
  if (!port) {
    ADD_FAILURE() << "nxtmap-robot did not start: " << robot.output();
    return {};
  }
  const auto port_number = static_cast<std::uint16_t>(std::stoi(*port));
  Result<std::unique_ptr<ByteStream>> stream = transport::ConnectTcp("127.0.0.1", port_number, 5s);
  if (!stream.ok()) {
    ADD_FAILURE() << stream.error().ToString();
    return {};
  }
  SteadyClock clock;
  std::ostringstream out;
  ConformanceOptions options;
  options.open_another = [port_number] { return transport::ConnectTcp("127.0.0.1", port_number, 5s); };
  ConformanceReport report = RunConformance(**stream, clock, options, &out);
  log = out.str();
  if (watchdog_line) *watchdog_line = robot.WaitForLine(R"((watchdog: .*))", 2s);
  return report;
}

inline void ExpectFullPass(const ConformanceReport& report, const std::string& log) {
  EXPECT_EQ(report.failed, 0) << log;
  EXPECT_EQ(report.skipped, 0) << log;
  EXPECT_GE(report.passed, 20) << log;
  EXPECT_TRUE(report.ok()) << log;
  for (const char* id : {"duplicates", "watchdog", "sweep", "blocked-move", "bad-frames"}) {
    const CheckResult* r = Find(report, id);
    ASSERT_NE(r, nullptr) << id;
    EXPECT_EQ(r->verdict, Verdict::kPass) << FormatLine(*r);
  }
  EXPECT_NE(log.find(FormatSummary(report)), std::string::npos);
}

}  // namespace nxtmap::conformance::testing
