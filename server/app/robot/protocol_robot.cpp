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

}  // namespace

RobotMoveResult ToRobotMoveResult(const protocol::MoveResult& reply) {
  return {reply.outcome == protocol::MoveOutcome::kBlocked ? MoveOutcome::kBlocked
                                                           : MoveOutcome::kArrived,
          reply.odom_pose};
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
    : connection_(connection), options_(options), stop_(stop) {}

Result<protocol::Message> ProtocolRobot::Call(const protocol::Message& command,
                                              protocol::MessageType reply, Duration timeout) {
  Result<protocol::Message> got = protocol::Request(connection_, command, reply, timeout, stop_);
  if (!got.ok()) return Named(command, got.error());
  return got;
}

Result<RobotMoveResult> ProtocolRobot::MoveTo(const Pose2& target) {
  Result<protocol::Message> r =
      Call(protocol::MoveTo{target}, protocol::MessageType::kMoveResult, options_.move_timeout);
  if (!r.ok()) return r.error();
  return ToRobotMoveResult(std::get<protocol::MoveResult>(r.value()));
}

Result<Pose2> ProtocolRobot::GetPose() {
  Result<protocol::Message> r =
      Call(protocol::GetPose{}, protocol::MessageType::kPoseReport, options_.reply_timeout);
  if (!r.ok()) return r.error();
  return std::get<protocol::PoseReport>(r.value()).odom_pose;
}

Status ProtocolRobot::SetPose(const Pose2& pose) {
  Result<protocol::Message> r =
      Call(protocol::SetPose{pose}, protocol::MessageType::kPoseReport, options_.reply_timeout);
  if (!r.ok()) return r.error();
  return {};
}

Result<std::vector<SonarReading>> ProtocolRobot::Sweep(const SweepSpec& spec) {
  const protocol::SweepRequest request{spec.count, spec.step_rad};
  Result<std::vector<SonarReading>> readings =
      protocol::RequestSweep(connection_, request, options_.sweep_timeout, stop_);
  if (!readings.ok()) return Named(request, readings.error());
  return readings;
}

Result<Pose2> ProtocolRobot::Stop() {
  const protocol::Stop command;
  const TimePoint deadline = connection_.now() + options_.reply_timeout;
  if (Status s = connection_.SendReliable(command); !s.ok()) return Named(command, s.error());
  for (;;) {
    Result<protocol::Message> got = protocol::NextReply(connection_, deadline, "POSE_REPORT");
    if (!got.ok()) return Named(command, got.error());
    if (const auto* p = std::get_if<protocol::PoseReport>(&*got)) return p->odom_pose;
    if (const auto* e = std::get_if<protocol::ErrorMessage>(&*got))
      return Named(command, Refused(*e));
    // A late MOVE_RESULT or SWEEP_READINGS of the interrupted command: skipped.
  }
}

}  // namespace nxtmap::app
