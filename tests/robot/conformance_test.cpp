// The conformance suite (protocol/conformance): it passes in full against nxtmap-robot with the
// simulated robot and with the NXT driver on the virtual brick, and fails, naming the
// requirement, against deliberately broken clients written here.

#include "protocol/conformance/conformance.h"

#include <gtest/gtest.h>

#include <atomic>
#include <sstream>
#include <thread>

#include "common/clock.h"
#include "protocol/codec.h"
#include "protocol/transport/socket_pair.h"
#include "protocol/transport/tcp_listener.h"
#include "protocol/transport/tcp_stream.h"
#include "protocol/conformance/raw_link.h"
#include "tests/robot/child_process.h"
#include "tests/robot/robot_conformance_run.h"

namespace nxtmap::conformance {
namespace {

using namespace std::chrono_literals;
using nxtmap::testing::ChildProcess;
using testing::ExpectFullPass;
using testing::Find;
using testing::RunAgainstRobot;
using protocol::Message;

TEST(ConformanceTest, PassesInFullAgainstTheSimulatedRobot) {
  std::string log;
  // Robot time at 3x real time: fast, yet a 1 m move outlasts the watchdog's 1 s, so
  // the watchdog requirement is really exercised.
  const ConformanceReport report = RunAgainstRobot({"--driver", "sim", "--speed", "3"}, log);
  ExpectFullPass(report, log);
}

TEST(ConformanceTest, PassesInFullAgainstTheNxtDriverOnTheVirtualBrick) {
  ChildProcess brick({NXTMAP_VIRTUAL_NXT_BIN, "--world", "default"});
  ASSERT_TRUE(brick.started());
  const std::optional<std::string> device = brick.WaitForLine(R"(serving on (/dev/\S+))", 10s);
  ASSERT_TRUE(device.has_value()) << brick.output();
  std::string log;
  const ConformanceReport report =
      RunAgainstRobot({"--driver", "nxt", "--nxt", "serial://" + *device}, log);
  ExpectFullPass(report, log);
}

// A robot client with a fault: it executes a retransmitted command again, or it reuses
// one sequence number for every reply. Otherwise it answers like a bench robot. It never
// retransmits, so it fails that requirement too; the tests look at the fault's line.
struct BrokenRobot {
  bool executes_duplicates = false;
  bool reuses_seq = false;

  void Run(ByteStream& stream, const std::atomic<bool>& stop) const {
    SteadyClock clock;
    RawLink link(stream, clock);
    Pose2 pose;
    while (!stop.load()) {
      Result<std::optional<RawFrame>> got = link.Read(50ms);
      if (!got.ok()) return;
      if (!got->has_value()) continue;
      const RawFrame& frame = **got;
      if (!frame.message || !frame.header.ack_requested()) continue;
      if (frame.repeat && !executes_duplicates) continue;
      std::optional<Message> reply = Answer(*frame.message, pose);
      if (!reply) continue;
      reply = protocol::WithCommand(*reply, protocol::CommandOf(*frame.message));
      if (reuses_seq) {
        const protocol::MessageType type = protocol::TypeOf(*reply);
        const protocol::FrameHeader h{protocol::kProtocolMajor, static_cast<std::uint8_t>(type), 7,
                                      0, protocol::kFlagAckRequested};
        (void)link.SendFrame(h, protocol::Encode(*reply));
      } else {
        (void)link.Send(*reply);
      }
    }
  }

  static std::optional<Message> Answer(const Message& m, Pose2& pose) {
    using protocol::ErrorKind;
    if (const auto* hello = std::get_if<protocol::Hello>(&m)) {
      if (hello->major != protocol::kProtocolMajor) {
        return protocol::ErrorMessage{ErrorKind::kVersionMismatch, "robot speaks 2.0"};
      }
      protocol::HelloAck ack;
      ack.session_id = hello->session_id;
      ack.name = "broken";
      ack.capabilities.can_move = false;
      return ack;
    }
    if (const auto* set = std::get_if<protocol::SetPose>(&m)) {
      pose = set->pose;
      return protocol::PoseReport{pose};
    }
    if (std::holds_alternative<protocol::GetPose>(m) || std::holds_alternative<protocol::Stop>(m)) {
      return protocol::PoseReport{pose};
    }
    if (std::holds_alternative<protocol::ReadingRequest>(m)) {
      return protocol::Reading{{0.0, 0.3, pose}};
    }
    if (const auto* sweep = std::get_if<protocol::SweepRequest>(&m)) {
      if (sweep->count > 48) return protocol::ErrorMessage{ErrorKind::kBadArgument, "too many"};
      return protocol::ErrorMessage{ErrorKind::kNotSupported, "bench"};
    }
    if (std::holds_alternative<protocol::MoveTo>(m)) {
      return protocol::ErrorMessage{ErrorKind::kNotSupported, "bench"};
    }
    return std::nullopt;
  }
};

ConformanceReport RunAgainstBroken(const BrokenRobot& broken, std::string& log) {
  Result<transport::StreamPair> pair = transport::MakeSocketStreamPair("broken");
  EXPECT_TRUE(pair.ok());
  if (!pair.ok()) return {};
  std::atomic<bool> stop{false};
  std::thread robot([&] { broken.Run(*pair->second, stop); });
  SteadyClock clock;
  ConformanceOptions options;
  options.bench = true;
  options.reply_timeout = 300ms;
  std::ostringstream out;
  ConformanceReport report = RunConformance(*pair->first, clock, options, &out);
  stop.store(true);
  robot.join();
  log = out.str();
  return report;
}

TEST(ConformanceTest, FailsNamingDuplicatesAgainstARobotThatExecutesThemTwice) {
  std::string log;
  const ConformanceReport report = RunAgainstBroken({.executes_duplicates = true}, log);
  EXPECT_FALSE(report.ok());
  const CheckResult* r = Find(report, "duplicates");
  ASSERT_NE(r, nullptr) << log;
  EXPECT_EQ(r->verdict, Verdict::kFail) << log;
  EXPECT_NE(r->why.find("executed again"), std::string::npos) << r->why;
  EXPECT_NE(log.find("FAIL  duplicates: a command sent twice with the same seq"), std::string::npos)
      << log;
  // What it does right still passes.
  EXPECT_EQ(Find(report, "get-pose")->verdict, Verdict::kPass) << log;
  EXPECT_EQ(Find(report, "sequence-numbers")->verdict, Verdict::kPass) << log;
  EXPECT_EQ(Find(report, "watchdog")->verdict, Verdict::kSkip) << log;  // --bench
  EXPECT_NE(log.find(std::to_string(report.failed) + " failed"), std::string::npos);
}

TEST(ConformanceTest, FailsNamingSequenceNumbersAgainstARobotThatReusesThem) {
  std::string log;
  const ConformanceReport report = RunAgainstBroken({.reuses_seq = true}, log);
  EXPECT_FALSE(report.ok());
  const CheckResult* r = Find(report, "sequence-numbers");
  ASSERT_NE(r, nullptr) << log;
  EXPECT_EQ(r->verdict, Verdict::kFail) << log;
  EXPECT_NE(r->why.find("seq 7"), std::string::npos) << r->why;
  EXPECT_EQ(Find(report, "duplicates")->verdict, Verdict::kPass) << log;
}

// The program: one line per requirement, the closing count, non-zero exit on failure.
TEST(ConformanceProgramTest, ExitsNonZeroAndNamesTheFailedRequirement) {
  Result<std::unique_ptr<transport::TcpListener>> listener =
      transport::TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok());
  std::atomic<bool> stop{false};
  std::thread robot([&] {
    Result<std::unique_ptr<ByteStream>> client = (*listener)->Accept(10s);
    if (client.ok()) BrokenRobot{.executes_duplicates = true}.Run(**client, stop);
  });
  ChildProcess conformance({NXTMAP_CONFORMANCE_BIN, "--robot",
                            "tcp://127.0.0.1:" + std::to_string((*listener)->LocalPort()),
                            "--bench", "--timeout-ms", "300"});
  const int status = conformance.WaitForExit(60s);
  stop.store(true);
  robot.join();
  EXPECT_EQ(status, 5) << conformance.output();  // a requirement failed (docs/exit_codes.md)
  EXPECT_NE(conformance.output().find("FAIL  duplicates"), std::string::npos)
      << conformance.output();
  EXPECT_NE(conformance.output().find("PASS  handshake"), std::string::npos);
  EXPECT_NE(conformance.output().find("SKIP  sweep [needs motion]"), std::string::npos);
  EXPECT_NE(conformance.output().find(" passed, "), std::string::npos);
}

TEST(ConformanceProgramTest, AnUnreachableRobotIsAClearError) {
  ChildProcess conformance({NXTMAP_CONFORMANCE_BIN, "--robot", "tcp://127.0.0.1:1"});
  EXPECT_EQ(conformance.WaitForExit(10s), 3);  // the robot could not be reached
  EXPECT_NE(conformance.output().find("connection refused"), std::string::npos)
      << conformance.output();
}

}  // namespace
}  // namespace nxtmap::conformance
