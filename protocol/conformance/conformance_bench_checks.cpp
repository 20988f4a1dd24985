// The conformance checks of the bench commands a robot answers without moving
// (protocol/README.md sections 8 and 9): GET_POSE, SET_POSE, READING, STOP, a refused
// SWEEP_REQUEST and a refused MOVE_TO; and the table of every bench check in the order they
// run, the link checks (conformance_link_checks.cpp) and the check of a command sent again
// under its number (conformance_stop_checks.cpp) among them.

#include <cmath>
#include <string>

#include "common/angle.h"
#include "protocol/conformance/conformance_bench_pose.h"
#include "protocol/conformance/conformance_checks.h"
#include "protocol/conformance/conformance_link_checks.h"
#include "protocol/conformance/conformance_stop_checks.h"

namespace nxtmap::conformance::checks {
namespace {

using protocol::Message;
using protocol::MessageType;

Outcome GetPose(Suite& s) {
  Result<Pose2> pose = AskPose(s);
  if (!pose) return Fail(pose.error().message);
  if (!std::isfinite(pose->x) || !std::isfinite(pose->y) || !(pose->theta > -kPi) ||
      !(pose->theta <= kPi)) {
    return Fail("POSE_REPORT " + Describe(*pose) + " is not a valid pose");
  }
  return Pass("POSE_REPORT " + Describe(*pose));
}

Outcome SetPose(Suite& s) {
  Result<Message> reply =
      s.probe.Ask(protocol::SetPose{kBenchPose}, MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  const Pose2 reported = std::get<protocol::PoseReport>(*reply).odom_pose;
  if (!PosesMatch(reported, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("SET_POSE " + Describe(kBenchPose) + " answered with " + Describe(reported));
  }
  Result<Pose2> kept = AskPose(s);
  if (!kept) return Fail(kept.error().message);
  if (!PosesMatch(*kept, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("after SET_POSE " + Describe(kBenchPose) + ", GET_POSE gave " + Describe(*kept));
  }
  return Pass("POSE_REPORT " + Describe(reported) + ", kept by GET_POSE");
}

Outcome Reading(Suite& s) {
  Result<Message> reply =
      s.probe.Ask(protocol::ReadingRequest{}, MessageType::kReading, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  const SonarReading& r = std::get<protocol::Reading>(*reply).reading;
  if (!PosesMatch(r.odom_pose, kBenchPose, kPoseToleranceM, kPoseToleranceRad)) {
    return Fail("READING taken at " + Describe(r.odom_pose) + ", but the robot is at " +
                Describe(kBenchPose));
  }
  if (r.range_m && (*r.range_m < 0 || *r.range_m > 2.55)) {
    return Fail("READING range " + std::to_string(*r.range_m) + " m out of 0..2.54");
  }
  return Pass("READING bearing " + std::to_string(RadToDeg(r.bearing_rad)).substr(0, 5) + " deg, " +
              (r.range_m ? std::to_string(*r.range_m).substr(0, 5) + " m" : "no echo") + " at " +
              Describe(r.odom_pose));
}

Outcome Stop(Suite& s) {
  Result<Message> reply =
      s.probe.Ask(protocol::Stop{}, MessageType::kPoseReport, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  return Pass("POSE_REPORT " + Describe(std::get<protocol::PoseReport>(*reply).odom_pose));
}

Outcome BadArgument(Suite& s) {
  const int max = s.hello_ack->capabilities.max_sweep_count;
  if (max >= 255) return Skip("the robot accepts every count a SWEEP_REQUEST can carry");
  const protocol::SweepRequest too_many{max + 1, DegToRad(15.0)};
  Result<Message> reply = s.probe.Ask(too_many, MessageType::kError, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  const auto& e = std::get<protocol::ErrorMessage>(*reply);
  const bool can_move = s.hello_ack->capabilities.can_move;
  if (e.kind != protocol::ErrorKind::kBadArgument &&
      !(e.kind == protocol::ErrorKind::kNotSupported && !can_move)) {
    return Fail("SWEEP_REQUEST of " + std::to_string(max + 1) + " answered by " + Describe(*reply));
  }
  return Pass("SWEEP_REQUEST of " + std::to_string(max + 1) + " (max " + std::to_string(max) +
              "): " + Describe(*reply));
}

Outcome MoveRefused(Suite& s) {
  const protocol::MoveTo move{MakePose(0.3, 0.125, 0.0)};
  Result<Message> reply = s.probe.Ask(move, MessageType::kError, s.options.reply_timeout);
  if (!reply) return Fail(reply.error().message);
  if (std::get<protocol::ErrorMessage>(*reply).kind != protocol::ErrorKind::kNotSupported) {
    return Fail("MOVE_TO on a robot that cannot move answered by " + Describe(*reply));
  }
  return Pass("MOVE_TO refused: " + Describe(*reply));
}

constexpr CheckDef kBenchChecks[] = {
    {"ack", "a reliable command is acknowledged at once by an ACK (HAS_ACK, ack = its seq)", false,
     Acknowledgement},
    {"get-pose", "GET_POSE is answered by POSE_REPORT", false, GetPose},
    {"set-pose", "SET_POSE is answered by POSE_REPORT of the new pose, which GET_POSE keeps", false,
     SetPose},
    {"reading", "READING_REQUEST is answered by READING, stamped with the odometry pose", false,
     Reading},
    {"stop", "STOP is answered by POSE_REPORT", false, Stop},
    {"retransmission",
     "a reply left unacknowledged is sent again, same seq, IS_RETRANSMIT, until acknowledged",
     false, RobotRetransmits},
    {"duplicates", "a command sent twice with the same seq is acknowledged twice and executed once",
     false, Duplicates},
    {"same-number",
     "a command sent again as a new frame under the same command number is executed once and "
     "its reply sent again",
     false, SameNumber},
    {"bad-frames",
     "garbage, bad CRCs, truncated, overlong, reserved-flag and other-version frames are "
     "ignored without losing the next good frame",
     false, BadFrames},
    {"unknown-type", "a reliable frame of an unknown type is acknowledged, and the link goes on",
     false, UnknownType},
    {"bad-payload",
     "a command whose payload does not decode is acknowledged, not executed, not answered",
     false, BadPayload},
    {"bad-argument",
     "a SWEEP_REQUEST over the robot's max sweep count is refused with ERROR bad argument",
     false, BadArgument},
    {"move-refused", "a robot that cannot move refuses MOVE_TO with ERROR not supported", false,
     MoveRefused, /*bench_rig_only=*/true},
    {"heartbeat", "an idle robot sends best-effort HEARTBEATs every 250 ms", false, Heartbeats},
};

}  // namespace

std::span<const CheckDef> BenchChecks() { return kBenchChecks; }

}  // namespace nxtmap::conformance::checks
