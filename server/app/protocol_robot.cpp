#include "server/app/protocol_robot.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <variant>

#include "common/angle.h"

namespace nxtmap::app {
namespace {

// How long one wait lasts before the stop flag is looked at again.
constexpr Duration kWaitSlice = std::chrono::milliseconds(50);

std::string FormatPose(const Pose2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.1f deg)", p.x, p.y, RadToDeg(p.theta));
  return buf;
}

std::string Millis(Duration d) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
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

Result<protocol::Message> ProtocolRobot::NextReply(TimePoint deadline, const std::string& awaited,
                                                   bool honour_stop) {
  for (;;) {
    if (honour_stop && stop_ != nullptr && stop_->load()) {
      return MakeError(ErrorCode::kCancelled, "stopped on request while waiting for " + awaited);
    }
    const Duration remaining = std::max(Duration::zero(), deadline - connection_.now());
    Result<std::optional<protocol::Message>> got =
        connection_.Receive(std::min(remaining, kWaitSlice));
    if (!got.ok()) return got.error();
    if (!got->has_value()) {
      if (remaining <= kWaitSlice) return MakeError(ErrorCode::kTimeout, "no " + awaited);
      continue;
    }
    if (std::holds_alternative<protocol::Heartbeat>(**got)) continue;
    return std::move(**got);
  }
}

Result<protocol::Message> ProtocolRobot::Call(const protocol::Message& command,
                                              protocol::MessageType reply, Duration timeout) {
  const TimePoint deadline = connection_.now() + timeout;
  if (Status s = connection_.SendReliable(command); !s.ok()) return Named(command, s.error());
  Result<protocol::Message> got = NextReply(
      deadline, std::string(protocol::ToString(reply)) + " within " + Millis(timeout), true);
  if (!got.ok()) return Named(command, got.error());
  if (const auto* e = std::get_if<protocol::ErrorMessage>(&*got))
    return Named(command, Refused(*e));
  if (protocol::TypeOf(*got) != reply) {
    return Named(command, MakeError(ErrorCode::kProtocol,
                                    std::string("expected ") + protocol::ToString(reply) +
                                        ", got " + protocol::ToString(protocol::TypeOf(*got))));
  }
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
  const TimePoint deadline = connection_.now() + options_.sweep_timeout;
  if (Status s = connection_.SendReliable(request); !s.ok()) return Named(request, s.error());
  std::vector<std::optional<SonarReading>> slots(static_cast<std::size_t>(std::max(0, spec.count)));
  std::size_t filled = 0;
  while (filled < slots.size()) {
    Result<protocol::Message> got =
        NextReply(deadline,
                  "complete SWEEP_READINGS (" + std::to_string(filled) + " of " +
                      std::to_string(spec.count) + " in) within " + Millis(options_.sweep_timeout),
                  true);
    if (!got.ok()) return Named(request, got.error());
    if (const auto* e = std::get_if<protocol::ErrorMessage>(&*got))
      return Named(request, Refused(*e));
    const auto* part = std::get_if<protocol::SweepReadings>(&*got);
    const auto bad = [&](const std::string& why) {
      return Named(request, MakeError(ErrorCode::kProtocol, why));
    };
    if (part == nullptr) {
      return bad(std::string("expected SWEEP_READINGS, got ") +
                 protocol::ToString(protocol::TypeOf(*got)));
    }
    if (part->total != spec.count) {
      return bad("answered with a total of " + std::to_string(part->total));
    }
    if (part->first_index < 0 ||
        static_cast<std::size_t>(part->first_index) + part->readings.size() > slots.size()) {
      return bad("readings " + std::to_string(part->first_index) + "+" +
                 std::to_string(part->readings.size()) + " out of range");
    }
    for (std::size_t i = 0; i < part->readings.size(); ++i) {
      std::optional<SonarReading>& slot = slots[static_cast<std::size_t>(part->first_index) + i];
      if (slot)
        return bad("reading " + std::to_string(part->first_index + static_cast<int>(i)) +
                   " sent twice");
      slot = part->readings[i];
      ++filled;
    }
  }
  std::vector<SonarReading> readings;
  readings.reserve(slots.size());
  for (const auto& slot : slots) readings.push_back(*slot);
  return readings;
}

Result<Pose2> ProtocolRobot::Stop() {
  const protocol::Stop command;
  const TimePoint deadline = connection_.now() + options_.reply_timeout;
  if (Status s = connection_.SendReliable(command); !s.ok()) return Named(command, s.error());
  for (;;) {
    Result<protocol::Message> got = NextReply(deadline, "POSE_REPORT", false);
    if (!got.ok()) return Named(command, got.error());
    if (const auto* p = std::get_if<protocol::PoseReport>(&*got)) return p->odom_pose;
    if (const auto* e = std::get_if<protocol::ErrorMessage>(&*got))
      return Named(command, Refused(*e));
    // A late MOVE_RESULT or SWEEP_READINGS of the interrupted command: skipped.
  }
}

}  // namespace nxtmap::app
