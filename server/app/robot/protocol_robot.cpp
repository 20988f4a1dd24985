#include "server/app/robot/protocol_robot.h"

#include <cstdio>
#include <optional>
#include <variant>

#include "common/angle.h"

namespace nxtmap::app {
namespace {

std::string FormatPose(const Pose2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.1f deg)", p.x, p.y, RadToDeg(p.theta));
  return buf;
}

Error Named(const protocol::Message& command, const Error& error) {
  return MakeError(error.code, DescribeCommand(command) + ": " + error.ToString());
}

Error Refused(const protocol::ErrorMessage& e) {
  return MakeError(ErrorCode::kDevice,
                   std::string("robot refused it (") + protocol::ToString(e.kind) + "): " + e.text);
}

// How often a move or sweep the robot's watchdog ended is asked for again.
constexpr int kWatchdogRetries = 3;

}  // namespace

RobotMoveResult ToRobotMoveResult(const protocol::MoveResult& reply) {
  // Stopped short for any reason (an obstacle, a STOP, the watchdog): not at the target.
  return {reply.outcome == protocol::MoveOutcome::kArrived ? MoveOutcome::kArrived
                                                           : MoveOutcome::kBlocked,
          reply.odom_pose};
}

bool AskAgainAfterMove(const protocol::MoveResult& reply, int attempt) {
  return reply.outcome == protocol::MoveOutcome::kWatchdog && attempt < kWatchdogRetries;
}

bool AskAgainAfterSweep(std::size_t readings, int count, int attempt) {
  return static_cast<int>(readings) < count && attempt < kWatchdogRetries;
}

std::string DescribeCommand(const protocol::Message& command) {
  std::string name = protocol::ToString(protocol::TypeOf(command));
  if (const auto* m = std::get_if<protocol::MoveTo>(&command)) {
    name += ' ';  // (two appends: g++ 12 -O3 warns falsely on " " + string&&)
    name += FormatPose(m->target);
  } else if (const auto* s = std::get_if<protocol::SetPose>(&command)) {
    name += ' ';
    name += FormatPose(s->pose);
  } else if (const auto* w = std::get_if<protocol::SweepRequest>(&command)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (%d readings, %.1f deg apart)", w->count,
                  RadToDeg(w->step_rad));
    name += buf;
  }
  return name;
}

ProtocolRobot::ProtocolRobot(protocol::Connection& connection, ProtocolRobotOptions options,
                             const std::atomic<bool>* stop)
    : connection_(&connection), options_(options), stop_(stop) {}

protocol::CommandId ProtocolRobot::NextCommand() {
  if (repeat_ && last_ != 0) {
    repeat_ = false;
    return last_;
  }
  repeat_ = false;
  last_ = last_ == 0xFFFF ? 1 : static_cast<protocol::CommandId>(last_ + 1);
  return last_;
}

Result<protocol::Message> ProtocolRobot::Call(const protocol::Message& command,
                                              protocol::MessageType reply, Duration timeout) {
  Result<protocol::Message> got = protocol::Request(*connection_, command, reply, timeout, stop_);
  if (!got.ok()) return Named(command, got.error());
  return got;
}

Result<RobotMoveResult> ProtocolRobot::MoveTo(const Pose2& target) {
  for (int attempt = 0;; ++attempt) {
    const protocol::MoveTo command{target, NextCommand()};
    Result<protocol::Message> r =
        Call(command, protocol::MessageType::kMoveResult, options_.move_timeout);
    if (!r.ok()) return r.error();
    const auto& result = std::get<protocol::MoveResult>(r.value());
    // The robot stopped because it heard nothing from us: the target is still the goal.
    if (AskAgainAfterMove(result, attempt)) continue;
    return ToRobotMoveResult(result);
  }
}

Result<Pose2> ProtocolRobot::GetPose() {
  Result<protocol::Message> r = Call(protocol::GetPose{NextCommand()},
                                     protocol::MessageType::kPoseReport, options_.reply_timeout);
  if (!r.ok()) return r.error();
  return std::get<protocol::PoseReport>(r.value()).odom_pose;
}

Status ProtocolRobot::SetPose(const Pose2& pose) {
  Result<protocol::Message> r = Call(protocol::SetPose{pose, NextCommand()},
                                     protocol::MessageType::kPoseReport, options_.reply_timeout);
  if (!r.ok()) return r.error();
  return {};
}

Result<std::vector<SonarReading>> ProtocolRobot::Sweep(const SweepSpec& spec) {
  for (int attempt = 0;; ++attempt) {
    const protocol::SweepRequest request{spec.count, spec.step_rad, NextCommand()};
    Result<std::vector<SonarReading>> readings =
        protocol::RequestSweep(*connection_, request, options_.sweep_timeout, stop_);
    if (!readings.ok()) return Named(request, readings.error());
    if (static_cast<int>(readings->size()) == spec.count) return readings;
    // Interrupted (the robot's watchdog: we were silent): a whole sweep again from here.
    if (!AskAgainAfterSweep(readings->size(), spec.count, attempt)) {
      return Named(request, MakeError(ErrorCode::kDevice,
                                      "the robot ended the sweep after " +
                                          std::to_string(readings->size()) + " of " +
                                          std::to_string(spec.count) + " readings, " +
                                          std::to_string(attempt + 1) + " times"));
    }
  }
}

Result<Pose2> ProtocolRobot::Stop() {
  const protocol::Stop command{NextCommand()};
  const TimePoint deadline = connection_->now() + options_.reply_timeout;
  const auto ours = [id = command.command](const protocol::Message& m) {
    return protocol::Answers(m, protocol::MessageType::kStop, id);
  };
  protocol::SendOptions send;
  send.deadline = deadline;
  send.answered = ours;
  if (Status s = connection_->SendReliable(command, send); !s.ok()) {
    return Named(command, s.error());
  }
  // A late MOVE_RESULT or SWEEP_READINGS of the interrupted command comes first: skipped.
  Result<protocol::Message> got =
      protocol::NextReply(*connection_, deadline, "POSE_REPORT", nullptr, ours);
  if (!got.ok()) return Named(command, got.error());
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*got)) return Named(command, Refused(*e));
  return std::get<protocol::PoseReport>(*got).odom_pose;
}

}  // namespace nxtmap::app
