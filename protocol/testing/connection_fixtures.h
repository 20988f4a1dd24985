#pragma once
// Test support (header-only) for the Connection tests (connection_test, request_test,
// handshake_test): link options fast enough for a test, and the robot's side of a session
// served over a Connection.

#include <chrono>
#include <optional>
#include <variant>
#include <vector>

#include "common/result.h"
#include "protocol/connection.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol::testing {

// Retransmission and heartbeats in tens of milliseconds instead of hundreds.
inline ConnectionOptions FastOptions() {
  ConnectionOptions o;
  o.initial_rto = std::chrono::milliseconds(20);
  o.min_rto = std::chrono::milliseconds(10);
  o.max_rto = std::chrono::milliseconds(60);
  o.max_tries = 12;
  o.heartbeat_interval = std::chrono::milliseconds(200);
  return o;
}

// The robot's side in these tests: answers commands until Stop.
inline void ServeRobot(Connection& robot, std::vector<MoveTo>* moves, Status* result) {
  for (;;) {
    Result<std::optional<Message>> got = robot.Receive(std::chrono::seconds(10));
    if (!got.ok()) {
      *result = got.error();
      return;
    }
    if (!got->has_value()) {
      *result = MakeError(ErrorCode::kTimeout, "robot: nothing received");
      return;
    }
    const Message& m = **got;
    Status s;
    if (const auto* move = std::get_if<MoveTo>(&m)) {
      moves->push_back(*move);
      s = robot.SendReliable(MoveResult{MoveOutcome::kArrived, move->target});
    } else if (std::holds_alternative<GetPose>(m)) {
      s = robot.SendReliable(PoseReport{WirePose(1, 2, 3)});
    } else if (const auto* sweep = std::get_if<SweepRequest>(&m)) {
      std::vector<SonarReading> readings;
      for (int i = 0; i < sweep->count; ++i) {
        readings.push_back(WireReading(150 * i, i % 3 == 0 ? std::nullopt : std::optional(i),
                                       WirePose(i, -i, 0)));
      }
      s = SendSweep(robot, readings);
    } else if (std::holds_alternative<Stop>(m)) {
      s = robot.SendReliable(PoseReport{WirePose(0, 0, 0)});
      // Stay a little so the last ack can arrive before the stream goes.
      (void)robot.Receive(std::chrono::milliseconds(100));
      *result = s;
      return;
    }
    if (!s.ok()) {
      *result = s;
      return;
    }
  }
}

}  // namespace nxtmap::protocol::testing
