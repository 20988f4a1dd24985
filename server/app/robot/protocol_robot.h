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
// Whether the `attempt`-th (from 0) move or sweep of one session step is asked for again:
// the robot's watchdog ended it (we were silent), so it is not what the step wanted.
bool AskAgainAfterMove(const protocol::MoveResult& reply, int attempt);
bool AskAgainAfterSweep(std::size_t readings, int count, int attempt);

// Each command gets the next command number (protocol/README.md "Sessions and
// reconnects"); replies are matched by it, so a late reply of an earlier command is never
// taken for the answer to this one. A move or sweep the robot's watchdog ended (the server
// was silent, e.g. while its link was down) is asked for again under a new number.
class ProtocolRobot final : public Robot {
 public:
  // `stop` (may be null) is polled while waiting; it must outlive the robot.
  ProtocolRobot(protocol::Connection& connection, ProtocolRobotOptions options = {},
                const std::atomic<bool>* stop = nullptr);

  // The link was opened again (robot_link.h): commands go over `connection` from now on.
  void Rebind(protocol::Connection& connection) { connection_ = &connection; }
  // The next command goes under the last one's number again: the same command sent again
  // after a reconnect, which the robot answers from memory instead of executing it twice.
  void RepeatLastCommand() { repeat_ = true; }
  protocol::CommandId last_command() const { return last_; }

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

  protocol::CommandId NextCommand();

  protocol::Connection* connection_;
  ProtocolRobotOptions options_;
  const std::atomic<bool>* stop_;
  protocol::CommandId last_ = 0;
  bool repeat_ = false;
};

}  // namespace nxtmap::app
