// nxtmap-robot as a program: --help documents every flag; bad flags, bad URIs and
// unreachable endpoints are clear errors with a non-zero exit.

#include <gtest/gtest.h>

#include "common/clock.h"
#include "protocol/connection.h"
#include "protocol/transport/tcp_listener.h"
#include "protocol/transport/tcp_stream.h"
#include "tests/robot/child_process.h"

namespace nxtmap::testing {
namespace {

using namespace std::chrono_literals;

TEST(RobotProgramTest, HelpDocumentsEveryFlag) {
  ChildProcess robot({NXTMAP_ROBOT_BIN, "--help"});
  EXPECT_EQ(robot.WaitForExit(10s), 0);
  for (const char* flag : {"--listen", "--connect", "--driver", "--world", "--seed", "--realtime",
                           "--speed", "--truth-log", "--nxt", "--left-motor", "--right-motor",
                           "--sonar-port", "--wheel-diameter-m", "--track-width-m", "--name",
                           "--stop-distance-m", "--watchdog-ms", "--pings", "--agreeing-pings",
                           "--predict-stop", "--handshake-timeout-ms", "--bench"}) {
    EXPECT_NE(robot.output().find(flag), std::string::npos) << flag << "\n" << robot.output();
  }
}

TEST(RobotProgramTest, BadInvocationsAreClearErrors) {
  struct Case {
    std::vector<std::string> args;
    std::string says;
    int exit_code = 2;  // docs/exit_codes.md: 2 bad command line, 3 unreachable
  };
  const std::vector<Case> cases = {
      {{"--bogus"}, "--bogus"},
      {{}, "--listen"},
      {{"--listen", "udp://127.0.0.1:9"}, "--listen"},
      {{"--connect", "tcp://127.0.0.1:1"}, "connection refused", 3},
      {{"--listen", "tcp://127.0.0.1:0", "--world", "no-such-arena"}, "no-such-arena"},
      {{"--listen", "tcp://127.0.0.1:0", "--driver", "nxt"}, "--nxt"},
      {{"--listen", "tcp://127.0.0.1:0", "--watchdog-ms", "0"}, "--watchdog-ms"},
      {{"--listen", "tcp://127.0.0.1:0", "--agreeing-pings", "many"}, "--agreeing-pings"},
      {{"--listen", "tcp://127.0.0.1:0", "--pings", "3", "--agreeing-pings", "4"},
       "--agreeing-pings must be 0 or from 2 to --pings (3), got 4"},
      {{"--listen", "tcp://127.0.0.1:0", "--predict-stop", "maybe"}, "--predict-stop"},
      {{"--listen", "tcp://127.0.0.1:0", "--pings", "0"}, "--pings"},
      {{"--listen", "tcp://127.0.0.1:0", "--handshake-timeout-ms", "-1"}, "--handshake-timeout-ms"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> argv = {NXTMAP_ROBOT_BIN};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    ChildProcess robot(argv);
    EXPECT_EQ(robot.WaitForExit(10s), c.exit_code) << c.says;
    EXPECT_NE(robot.output().find(c.says), std::string::npos) << robot.output();
  }
}

// --connect: the robot opens the link itself (as over serial:// or rfcomm://), and opens
// it again when the server goes.
TEST(RobotProgramTest, ConnectsToAListeningServerAndAgainAfterItLeaves) {
  Result<std::unique_ptr<transport::TcpListener>> listener =
      transport::TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok());
  ChildProcess robot({NXTMAP_ROBOT_BIN, "--connect",
                      "tcp://127.0.0.1:" + std::to_string((*listener)->LocalPort()), "--name",
                      "outbound"});
  SteadyClock clock;
  for (int round = 0; round < 2; ++round) {
    Result<std::unique_ptr<ByteStream>> stream = (*listener)->Accept(10s);
    ASSERT_TRUE(stream.ok()) << stream.error().ToString() << "\n" << robot.output();
    protocol::Connection server(**stream, clock);
    Result<protocol::HelloAck> ack = protocol::Handshake(server, {2, 0, "test"}, 5s);
    ASSERT_TRUE(ack.ok()) << ack.error().ToString();
    EXPECT_EQ(ack->name, "outbound");
    EXPECT_TRUE(
        protocol::Request(server, protocol::GetPose{}, protocol::MessageType::kPoseReport, 5s)
            .ok());
    (*stream)->Close();
  }
}

// A client that connects and never sends HELLO (a port scanner, a stuck program) is
// dropped after the handshake deadline, and the real server then gets the robot.
TEST(RobotProgramTest, AClientThatNeverSaysHelloIsDroppedAndTheServerThenConnects) {
  ChildProcess robot({NXTMAP_ROBOT_BIN, "--listen", "tcp://127.0.0.1:0",
                      "--handshake-timeout-ms", "500"});
  const std::optional<std::string> port = robot.WaitForLine(R"(listening on .* port (\d+))", 10s);
  ASSERT_TRUE(port.has_value()) << robot.output();
  const auto port_number = static_cast<std::uint16_t>(std::stoi(*port));
  Result<std::unique_ptr<ByteStream>> idle = transport::ConnectTcp("127.0.0.1", port_number, 5s);
  ASSERT_TRUE(idle.ok()) << idle.error().ToString();
  const std::optional<std::string> dropped =
      robot.WaitForLine("(link over: .*no HELLO within 500 ms.*)", 5s);
  ASSERT_TRUE(dropped.has_value()) << robot.output();

  Result<std::unique_ptr<ByteStream>> stream = transport::ConnectTcp("127.0.0.1", port_number, 5s);
  ASSERT_TRUE(stream.ok()) << stream.error().ToString();
  SteadyClock clock;
  protocol::Connection server(**stream, clock);
  Result<protocol::HelloAck> ack = protocol::Handshake(server, {2, 0, "test"}, 5s);
  ASSERT_TRUE(ack.ok()) << ack.error().ToString() << "\n" << robot.output();
  EXPECT_TRUE(
      protocol::Request(server, protocol::GetPose{}, protocol::MessageType::kPoseReport, 5s).ok());
}

}  // namespace
}  // namespace nxtmap::testing
