// Whole mapping sessions over a bad link (protocol/README.md "Reliability", "Damage",
// "Sessions and reconnects"): nxtmap-server --headless against nxtmap-robot --driver sim on
// the small arena, through the fault-injecting proxy. A link that corrupts, loses and cuts
// may cost time, but it must change nothing: the map, the trajectory (less its time
// column) and the robot's true path equal the clean run's byte for byte, the session log
// replays to the same map, and the run takes less than three times the clean one.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/e2e/e2e_support.h"
#include "tests/fault_proxy/fault_proxy.h"
#include "tests/robot/child_process.h"

namespace nxtmap {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// 1,000 maps, so that mapping, not the link, is most of a clean run (as on a real robot,
// whose sweeps take seconds) and the ratio measures what the faults cost.
constexpr int kMaps = 1000;
constexpr std::uint64_t kSeed = 5;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// trajectory.csv without its first column (the wall-clock time of each sweep).
std::string WithoutTimeColumn(const std::string& csv) {
  std::istringstream in(csv);
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(line.find(',') + 1) + "\n";
  return out;
}

struct SessionRun {
  int exit_code = -1;
  double wall_s = 0.0;
  fs::path dir;
  std::string output;
};

// One session: the robot on a free port, the proxy in front of it with `faults` (none: no
// proxy), the server through it; the robot is stopped afterwards so that it writes its
// truth log.
// With `handshake_only` the server is stopped once it says it is connected.
SessionRun Session(const std::string& name, std::optional<fault_proxy::FaultProxyOptions> faults,
            const std::vector<std::string>& extra_server_args = {}, bool handshake_only = false) {
  SessionRun run;
  run.dir = e2e::FreshDir(name);
  {
    testing::ChildProcess robot({NXTMAP_ROBOT_BIN, "--driver", "sim", "--world",
                                 e2e::kData + "/small.yaml", "--seed", std::to_string(kSeed),
                                 "--listen", "0", "--truth-log", (run.dir / "truth.csv").string()});
    const std::optional<std::string> port = robot.WaitForLine(R"(listening on .* port (\d+))", 20s);
    if (!port) {
      ADD_FAILURE() << "nxtmap-robot did not start: " << robot.output();
      return run;
    }
    auto robot_port = static_cast<std::uint16_t>(std::stoi(*port));
    std::unique_ptr<fault_proxy::FaultProxy> proxy;
    if (faults) {
      faults->upstream_port = robot_port;
      Result<std::unique_ptr<fault_proxy::FaultProxy>> started = fault_proxy::FaultProxy::Start(*faults);
      if (!started.ok()) {
        ADD_FAILURE() << started.error().ToString();
        return run;
      }
      proxy = std::move(started).value();
      robot_port = proxy->port();
    }
    std::vector<std::string> args = {e2e::kServer, "--headless", "--robot",
                                     "tcp://127.0.0.1:" + std::to_string(robot_port), "--config",
                                     e2e::kData + "/small_config.yaml", "--seed",
                                     std::to_string(kSeed), "--particles", std::to_string(kMaps),
                                     "--out", (run.dir / "session").string()};
    args.insert(args.end(), extra_server_args.begin(), extra_server_args.end());
    const auto start = std::chrono::steady_clock::now();
    testing::ChildProcess server(args);
    if (handshake_only) {
      const bool connected = server.WaitForLine("connected to nxtmap-robot", 90s).has_value();
      run.exit_code = connected ? 0 : 1;
      run.output = server.output();
    } else {
      run.exit_code = server.WaitForExit(240s);
      run.output = server.output();
    }
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (proxy) run.output += "\nproxy: " + fault_proxy::StatsText(proxy->stats());
  }  // the robot is stopped (SIGTERM) and writes its truth log
  return run;
}

fault_proxy::FaultProxyOptions Faults(std::uint64_t seed, double corrupt, double drop,
                                      std::vector<std::uint64_t> cuts) {
  fault_proxy::FaultProxyOptions o;
  o.seed = seed;
  o.faults.corrupt_byte_probability = corrupt;
  o.faults.drop_frame_probability = drop;
  o.cuts = std::move(cuts);
  return o;
}

class LinkFaultsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    clean_ = new SessionRun(Session("clean", std::nullopt));
    ASSERT_EQ(clean_->exit_code, 0) << clean_->output;
  }
  static void TearDownTestSuite() {
    delete clean_;
    clean_ = nullptr;
  }

  // The faulty run did what the clean one did, and its log replays to the same map.
  static void ExpectSameAsClean(const SessionRun& faulty) {
    ASSERT_EQ(faulty.exit_code, 0) << faulty.output;
    const fs::path a = clean_->dir, b = faulty.dir;
    EXPECT_EQ(ReadFile(b / "session" / "map.pgm"), ReadFile(a / "session" / "map.pgm"))
        << faulty.output;
    EXPECT_EQ(WithoutTimeColumn(ReadFile(b / "session" / "trajectory.csv")),
              WithoutTimeColumn(ReadFile(a / "session" / "trajectory.csv")));
    const std::string truth = ReadFile(b / "truth.csv");
    EXPECT_FALSE(truth.empty());
    EXPECT_EQ(truth, ReadFile(a / "truth.csv"));
    const e2e::ProcessRun replay = e2e::Shell(e2e::kReplay + " " +
                                              (b / "session" / "session.log").string() +
                                              " --out " + (b / "replay").string());
    EXPECT_EQ(replay.exit_code, 0) << replay.output;
    EXPECT_EQ(ReadFile(b / "replay" / "map.pgm"), ReadFile(b / "session" / "map.pgm"))
        << replay.output;
  }

  // The faulty session, run again once if it took 3x the clean one or longer (as a timing
  // is taken, best of two: another program on the machine may have slowed one run); every
  // run must do what the clean one did. Returns the faster.
  static SessionRun FaultyRuns(const std::string& name, const fault_proxy::FaultProxyOptions& faults) {
    SessionRun best = Session(name, faults);
    ExpectSameAsClean(best);
    if (best.wall_s >= 3.0 * clean_->wall_s) {
      SessionRun again = Session(name + "-again", faults);
      ExpectSameAsClean(again);
      if (again.wall_s < best.wall_s) best = again;
    }
    EXPECT_LT(best.wall_s, 3.0 * clean_->wall_s)
        << "clean " << clean_->wall_s << " s, faulty " << best.wall_s << " s\n"
        << best.output;
    return best;
  }

  static SessionRun* clean_;
};

SessionRun* LinkFaultsTest::clean_ = nullptr;

TEST_F(LinkFaultsTest, CorruptionLossAndThreeCutsChangeNothingAndCostUnderThreeTimesTheTime) {
  const SessionRun faulty = FaultyRuns("mixed", Faults(1, 0.01, 0.05, {40, 120, 200}));
  EXPECT_NE(faulty.output.find("reconnected"), std::string::npos) << faulty.output;
}

TEST_F(LinkFaultsTest, OnePercentCorruptionChangesNothing) {
  (void)FaultyRuns("corrupt", Faults(3, 0.01, 0.0, {}));
}

// At 5% of bytes corrupted most frames are damaged (a HELLO_ACK gets through about one
// time in ten), yet the handshake succeeds: HELLO is resent for the whole connect time.
TEST_F(LinkFaultsTest, TheHandshakeSucceedsAtFivePercentCorruption) {
  const SessionRun faulty = Session("corrupt5", Faults(2, 0.05, 0.0, {}), {"--connect-timeout", "60"},
                            /*handshake_only=*/true);
  EXPECT_EQ(faulty.exit_code, 0) << faulty.output;
  EXPECT_NE(faulty.output.find("connected to nxtmap-robot"), std::string::npos) << faulty.output;
}

}  // namespace
}  // namespace nxtmap
