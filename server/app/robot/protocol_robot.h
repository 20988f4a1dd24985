#pragma once
// The Robot of the session flow (server/session/robot.h) over the nxtmap link: each call is
// one reliable command and its reply, with a timeout per kind of command: protocol::Request
// and RequestSweep (protocol/connection.h: heartbeats skipped, an ErrorMessage becomes
// kDevice, any other message kProtocol), given the stop flag, so that a stop request
// (Ctrl-C) ends the wait at once with kCancelled instead of after a whole move or sweep.
// A failure is an Error whose message names the command
// ("MOVE_TO (0.300, 0.000, 90.0 deg): timeout: ..."); its code is kept, so the caller can
// tell a lost link (kTimeout, kDisconnected) from a robot's refusal (kDevice).

#include <atomic>

#include "common/clock.h"
#include "protocol/connection.h"
#include "protocol/messages.h"
#include "server/session/robot.h"

namespace nxtmap::app {

struct ProtocolRobotOptions {
  Duration move_timeout = std::chrono::seconds(60);    // a rotate-translate-rotate move
  Duration sweep_timeout = std::chrono::seconds(120);  // a whole sweep of 23 readings
  Duration reply_timeout = std::chrono::seconds(10);   // GetPose, SetPose, Stop
};

// The conversions between the link's replies and the session's types, shared with the
// replay robot so that a replay sees exactly what the live session saw.
RobotMoveResult ToRobotMoveResult(const protocol::MoveResult& reply);
std::string DescribeCommand(const protocol::Message& command);

class ProtocolRobot final : public Robot {
 public:
  // `stop` (may be null) is polled while waiting; it must outlive the robot.
  ProtocolRobot(protocol::Connection& connection, ProtocolRobotOptions options = {},
                const std::atomic<bool>* stop = nullptr);

  Result<RobotMoveResult> MoveTo(const Pose2& target) override;
  Result<Pose2> GetPose() override;
  Status SetPose(const Pose2& pose) override;
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override;

  // Stops the motors (Ctrl-C, the end of a session) and answers the pose where the robot
  // stopped. Ignores the stop flag, and skips a late reply to an interrupted command.
  Result<Pose2> Stop();

 private:
  // protocol::Request with the stop flag; errors named after `command`.
  Result<protocol::Message> Call(const protocol::Message& command, protocol::MessageType reply,
                                 Duration timeout);

  protocol::Connection& connection_;
  ProtocolRobotOptions options_;
  const std::atomic<bool>* stop_;
};

}  // namespace nxtmap::app
