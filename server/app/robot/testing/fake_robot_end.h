#pragma once
// A robot end for the server's robot adapter tests: the far side of an in-memory link that
// handshakes and answers each command on its own thread, as a robot client would.

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include "common/angle.h"
#include "common/clock.h"
#include "common/memory_stream.h"
#include "protocol/connection.h"
#include "protocol/messages.h"

namespace nxtmap::app::testing {

using namespace std::chrono_literals;

// A robot end that answers each delivered command with `answer` (nothing when it returns
// false), on its own thread, until the test ends.
class FakeRobotEnd {
 public:
  using Answer = std::function<bool(protocol::Connection&, const protocol::Message&)>;
  FakeRobotEnd(ByteStream& stream, Answer answer)
      : connection_(stream, clock_), answer_(std::move(answer)), thread_([this] { Run(); }) {}
  ~FakeRobotEnd() {
    stop_ = true;
    thread_.join();
  }

 private:
  void Run() {
    while (!stop_) {
      Result<std::optional<protocol::Message>> got = connection_.Receive(20ms);
      if (!got.ok()) return;
      if (!got->has_value() || std::holds_alternative<protocol::Heartbeat>(**got)) continue;
      if (const auto* hello = std::get_if<protocol::Hello>(&**got)) {
        protocol::HelloAck ack;
        ack.session_id = hello->session_id;
        (void)connection_.SendReliable(ack);
        continue;
      }
      answer_(connection_, **got);
    }
  }
  SteadyClock clock_;
  protocol::Connection connection_;
  Answer answer_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Link {
  std::unique_ptr<ByteStream> server, robot;
  Link() {
    auto pair = MakeMemoryStreamPair("test");
    server = std::move(pair.first);
    robot = std::move(pair.second);
  }
};

// Answers every command as a well-behaved robot: a MOVE_TO beyond x = 1 m is blocked at
// x = 0.5 m, a sweep reports no echo on every third reading.
// Replies carry their command's number (protocol/README.md "Sessions and reconnects").
inline Status Answer(protocol::Connection& c, const protocol::Message& command,
                     protocol::Message reply) {
  return c.SendReliable(protocol::WithCommand(std::move(reply), protocol::CommandOf(command)));
}

inline bool AnswerEverything(protocol::Connection& c, const protocol::Message& m) {
  if (const auto* move = std::get_if<protocol::MoveTo>(&m)) {
    const bool blocked = move->target.x > 1.0;
    (void)Answer(c, m, protocol::MoveResult{
        blocked ? protocol::MoveOutcome::kBlocked : protocol::MoveOutcome::kArrived,
        blocked ? Pose2{0.5, 0.0, 0.0} : move->target});
  } else if (std::holds_alternative<protocol::GetPose>(m)) {
    (void)Answer(c, m, protocol::PoseReport{{0.1, 0.2, 0.3}});
  } else if (const auto* set = std::get_if<protocol::SetPose>(&m)) {
    (void)Answer(c, m, protocol::PoseReport{set->pose});
  } else if (const auto* sweep = std::get_if<protocol::SweepRequest>(&m)) {
    std::vector<SonarReading> readings;
    for (int i = 0; i < sweep->count; ++i) {
      readings.push_back({0.0,
                          i % 3 == 0 ? std::nullopt : std::optional<double>(0.1 + 0.01 * i),
                          {0.0, 0.0, NormaliseAngle(i * sweep->step_rad)}});
    }
    (void)protocol::SendSweep(c, readings, sweep->command);
  } else if (std::holds_alternative<protocol::Stop>(m)) {
    (void)Answer(c, m, protocol::PoseReport{{0.0, 0.0, 0.0}});
  }
  return true;
}

}  // namespace nxtmap::app::testing
