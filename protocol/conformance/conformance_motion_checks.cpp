// The conformance checks that need a robot that can move (protocol/README.md sections 8
// and 9: MOVE_TO, SWEEP_REQUEST; STOP during a move or a sweep and a command sent again
// while it runs, conformance_stop_checks.cpp; section 6: the watchdog). Each starts from
// the pose the robot reports and the moves are short (a sweep turns back, a stopped move
// that got far returns), so a robot at the centre of a 1.6 m arena stays clear of the
// walls until the last check drives into one on purpose.

#include <chrono>
#include <cmath>
#include <vector>

#include "common/angle.h"
#include "common/duration_text.h"
#include "protocol/conformance/conformance_checks.h"
#include "protocol/conformance/conformance_stop_checks.h"

namespace nxtmap::conformance::checks {
namespace {

using namespace std::chrono_literals;
using protocol::Message;
using protocol::MessageType;

constexpr double kArriveToleranceM = 0.01;
constexpr double kArriveToleranceRad = DegToRad(2.0);
constexpr double kSweepHeadingToleranceRad = DegToRad(3.0);
constexpr double kSweepPositionToleranceM = 0.02;
constexpr double kStillToleranceM = 0.0011;
constexpr double kStillToleranceRad = DegToRad(0.11);

double Distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string Metres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", m);
  return text;
}

Result<protocol::MoveResult> MoveTo(Suite& s, const Pose2& target) {
  // Numbered by the probe; its reply matched by that number.
  Result<Message> reply =
      s.probe.Ask(protocol::MoveTo{target}, MessageType::kMoveResult, s.options.motion_timeout);
  if (!reply) return reply.error();
  return std::get<protocol::MoveResult>(*reply);
}

Outcome MoveToArrives(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  // 45 degrees left, 7 cm, 45 degrees left again: both rotations and the translation.
  const Pose2 target = Compose(*start, MakePose(0.05, 0.05, kPi / 2));
  Result<protocol::MoveResult> result = MoveTo(s, target);
  if (!result) return Fail(result.error().message);
  if (result->outcome != protocol::MoveOutcome::kArrived) {
    return Fail("MOVE_TO " + Describe(target) + " answered blocked at " +
                Describe(result->odom_pose) + " (is there room around the robot?)");
  }
  if (!PosesMatch(result->odom_pose, target, kArriveToleranceM, kArriveToleranceRad)) {
    return Fail("arrived at " + Describe(result->odom_pose) + ", target " + Describe(target));
  }
  Result<Pose2> now = AskPose(s);
  if (!now) return Fail(now.error().message);
  if (!PosesMatch(*now, result->odom_pose, kStillToleranceM, kStillToleranceRad)) {
    return Fail("MOVE_RESULT said " + Describe(result->odom_pose) + ", GET_POSE then " +
                Describe(*now));
  }
  return Pass("arrived at " + Describe(result->odom_pose) + " for " + Describe(target));
}

Outcome Sweep(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const protocol::SweepRequest request{kSweepReadings, kSweepStepRad};
  const TimePoint asked_at = s.probe.link().clock().Now();
  Result<SentCommand> sent = s.probe.Command(request);
  if (!sent) return Fail(sent.error().message);
  Result<SweepReply> sweep = CollectSweep(s, sent->number, s.options.motion_timeout);
  if (!sweep) return Fail(sweep.error().message);
  // The robot's time for the sweep, as a server sees it: request sent to last frame read.
  const Duration took = s.probe.link().clock().Now() - asked_at;
  if (sweep->total != request.count) {
    return Fail("SWEEP_READINGS total " + std::to_string(sweep->total) + " for a count of " +
                std::to_string(request.count));
  }
  const int expected_frames = (request.count + 1) / 2;  // README section 9.2
  if (sweep->frames != expected_frames) {
    return Fail(std::to_string(sweep->frames) + " SWEEP_READINGS frames, expected " +
                std::to_string(expected_frames) + " (two readings a frame)");
  }
  const std::vector<SonarReading>& readings = sweep->readings;
  for (int i = 0; i < request.count; ++i) {
    const SonarReading& r = readings[static_cast<std::size_t>(i)];
    const double heading = start->theta + i * request.step_rad;
    if (std::abs(AngleDiff(r.odom_pose.theta, heading)) > kSweepHeadingToleranceRad) {
      return Fail("reading " + std::to_string(i) + " taken facing " +
                  std::to_string(RadToDeg(r.odom_pose.theta)) + " deg, expected " +
                  std::to_string(RadToDeg(NormaliseAngle(heading))) + " (start + i x step)");
    }
    if (Distance(r.odom_pose, *start) > kSweepPositionToleranceM) {
      return Fail("reading " + std::to_string(i) + " taken at " + Describe(r.odom_pose) +
                  ": the robot did not turn in place at " + Describe(*start));
    }
    if (!std::isfinite(r.bearing_rad))
      return Fail("reading " + std::to_string(i) + ": bad bearing");
    // README section 8: the robot's clock in ms, wrapping; 0 when it has none.
    const double before = i > 0 ? readings[static_cast<std::size_t>(i - 1)].robot_time_s : 0;
    if (i > 0 && r.robot_time_s != 0 && before != 0) {
      const auto ms = [](double t) { return static_cast<std::uint32_t>(std::llround(t * 1000)); };
      const auto step = static_cast<std::int32_t>(ms(r.robot_time_s) - ms(before));
      if (step < 0) return Fail("reading " + std::to_string(i) + ": the robot's clock went back");
    }
  }
  // README section 8.2: after the last reading the robot stays at its heading.
  Result<Pose2> after = AskPose(s);
  if (!after) return Fail(after.error().message);
  const double last_heading = start->theta + (request.count - 1) * request.step_rad;
  if (std::abs(AngleDiff(after->theta, last_heading)) > kSweepHeadingToleranceRad) {
    return Fail("after the sweep the robot faces " + std::to_string(RadToDeg(after->theta)) +
                " deg, not the last reading's " +
                std::to_string(RadToDeg(NormaliseAngle(last_heading))) + " (no turn back)");
  }
  // A sweep of 0 is one frame with no readings (README section 8.2).
  Result<SentCommand> zero = s.probe.Command(protocol::SweepRequest{0, request.step_rad});
  if (!zero) return Fail("SWEEP_REQUEST of 0: " + zero.error().message);
  Result<Message> empty = s.probe.Expect(MessageType::kSweepReadings, s.options.reply_timeout);
  if (!empty) return Fail("SWEEP_REQUEST of 0: " + empty.error().message);
  const auto& none = std::get<protocol::SweepReadings>(*empty);
  if (none.total != 0 || !none.readings.empty()) {
    return Fail("SWEEP_REQUEST of 0 answered with total " + std::to_string(none.total));
  }
  Result<protocol::MoveResult> back = MoveTo(s, *start);
  if (!back) return Fail("turning back: " + back.error().message);
  int echoes = 0;
  int failed = 0;
  for (const SonarReading& r : readings) {
    echoes += r.range_m ? 1 : 0;
    failed += r.failed ? 1 : 0;
  }
  return Pass("23 readings in 12 frames in " + Seconds(took) + ", 15 deg apart in place (" +
              std::to_string(echoes) + " echoes, " + std::to_string(failed) +
              " failed), staying at the last heading; a sweep of 0 is one empty frame");
}

Outcome Watchdog(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const Pose2 target = Compose(*start, MakePose(1.0, 0.0, 0.0));
  Result<SentCommand> move = s.probe.Command(protocol::MoveTo{target});
  if (!move) return Fail(move.error().message);
  RawLink& link = s.probe.link();
  const TimePoint silent_from = link.clock().Now();
  // The silent server: no heartbeats, no acknowledgements, nothing.
  link.set_heartbeats(false);
  link.set_auto_ack(false);
  Result<std::vector<RawFrame>> heard = s.probe.Listen(s.options.watchdog + 800ms);
  link.set_heartbeats(true);
  link.set_auto_ack(true);
  if (!heard) return Fail(heard.error().message);
  std::optional<RawFrame> result_frame;
  for (const RawFrame& f : *heard) {
    if (f.header.type == static_cast<std::uint8_t>(MessageType::kMoveResult) && !result_frame) {
      result_frame = f;
    }
  }
  if (result_frame) {
    if (Status acked = link.SendAck(result_frame->header.seq); !acked) {
      return Fail(acked.error().message);
    }
  }
  // Speak again: the reply comes now if it was held back while we were silent.
  Result<SentCommand> ask = s.probe.Command(protocol::GetPose{});
  if (!ask) return Fail("after the silence: " + ask.error().message);
  std::optional<protocol::MoveResult> result;
  std::optional<Pose2> a;
  while (!result || !a) {
    Result<Message> got = s.probe.NextReplyOf({move->number, ask->number},
                                              s.options.motion_timeout,
                                              "MOVE_RESULT and POSE_REPORT");
    if (!got) return Fail("after the silence: " + got.error().message);
    if (const auto* r = std::get_if<protocol::MoveResult>(&*got); r && !result) {
      result = *r;
    } else if (const auto* p = std::get_if<protocol::PoseReport>(&*got); p && !a) {
      a = p->odom_pose;
    } else {
      return Fail("unexpected " + Describe(*got) + " after the silence");
    }
  }
  if (Result<std::vector<RawFrame>> wait = s.probe.Listen(300ms); !wait) {
    return Fail(wait.error().message);
  }
  Result<Pose2> b = AskPose(s);
  if (!b) return Fail(b.error().message);
  const std::string silence = MillisText(s.options.watchdog + 800ms);
  if (!PosesMatch(*a, *b, kStillToleranceM, kStillToleranceRad)) {
    return Fail("still moving after " + silence + " of silence: " + Describe(*a) + " then " +
                Describe(*b));
  }
  const double driven = Distance(*start, result->odom_pose);
  const bool ended_early =
      result_frame && result_frame->at - silent_from < s.options.watchdog - 300ms;
  if (ended_early) {
    return Skip(
        "the 1 m move ended (" +
        std::string(result->outcome == protocol::MoveOutcome::kArrived ? "arrived" : "blocked") +
        ") after " + MillisText(result_frame->at - silent_from) +
        ", before the watchdog period: nothing was left to stop (a robot faster than "
        "real time?)");
  }
  if (result->outcome == protocol::MoveOutcome::kArrived) {
    return Fail("the robot drove on to the target through " + silence + " of silence");
  }
  if (result->outcome != protocol::MoveOutcome::kWatchdog) {
    return Fail("motors stopped after " + Metres(driven) + " of 1 m, but the move was "
                "answered " + protocol::ToString(result->outcome) + ", not watchdog (3)");
  }
  return Pass("motors stopped after " + Metres(driven) + " of 1 m: MOVE_RESULT watchdog " +
              (result_frame ? "after " + MillisText(result_frame->at - silent_from) + " of silence"
                            : std::string("when the server spoke again")));
}

Outcome BlockedMove(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const Pose2 target = Compose(*start, MakePose(2.0, 0.0, 0.0));
  Result<protocol::MoveResult> result = MoveTo(s, target);
  if (!result) return Fail(result.error().message);
  const double driven = Distance(*start, result->odom_pose);
  if (result->outcome != protocol::MoveOutcome::kBlocked) {
    return Fail("MOVE_TO 2 m ahead arrived after " + Metres(driven) +
                ": no obstacle stopped it (put one within 2 m ahead)");
  }
  if (driven > 1.95) return Fail("blocked, but only at " + Metres(driven) + " of 2 m");
  Result<Message> reading =
      s.probe.Ask(protocol::ReadingRequest{}, MessageType::kReading, s.options.reply_timeout);
  if (!reading) return Fail(reading.error().message);
  const SonarReading& r = std::get<protocol::Reading>(*reading).reading;
  return Pass("MOVE_RESULT blocked after " + Metres(driven) + " at " + Describe(result->odom_pose) +
              "; the sonar then reads " +
              (r.range_m ? Metres(*r.range_m) : std::string("no echo")));
}

constexpr CheckDef kMotionChecks[] = {
    {"move-to", "MOVE_TO is driven as rotate-translate-rotate and answered by MOVE_RESULT arrived",
     true, MoveToArrives},
    {"sweep",
     "SWEEP_REQUEST 23 x 15 deg is answered by 12 SWEEP_READINGS frames, turning in place by "
     "the step and staying at the last heading",
     true, Sweep},
    {"stop-move",
     "STOP during a move: MOVE_RESULT stopped (2), then POSE_REPORT, in that order, then "
     "standing still",
     true, StopDuringMove},
    {"stop-sweep",
     "STOP during a sweep: SWEEP_READINGS of the readings taken (total < count), then "
     "POSE_REPORT, in that order",
     true, StopDuringSweep},
    {"repeat-while-running",
     "a MOVE_TO sent again under its number while it runs is not executed again: one "
     "MOVE_RESULT when it ends",
     true, RepeatWhileRunning},
    {"watchdog",
     "a robot whose server falls silent for 1 s stops its motors; the move is answered "
     "MOVE_RESULT watchdog (3)",
     true, Watchdog},
    {"blocked-move",
     "a MOVE_TO into an obstacle stops short of it, answered by MOVE_RESULT blocked (needs an "
     "obstacle within 2 m ahead)",
     true, BlockedMove},
};

}  // namespace

std::span<const CheckDef> MotionChecks() { return kMotionChecks; }

}  // namespace nxtmap::conformance::checks
