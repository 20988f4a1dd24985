// The conformance checks that need a robot that can move (protocol/README.md section 9:
// MOVE_TO, SWEEP_REQUEST, STOP during a move; section 6: the watchdog). Each starts from
// the pose the robot reports and the moves are short (a sweep turns back, a stopped move
// that got far returns), so a robot at the centre of a 1.6 m arena stays clear of the
// walls until the last check drives into one on purpose.

#include <chrono>
#include <cmath>
#include <vector>

#include "common/angle.h"
#include "common/duration_text.h"
#include "protocol/conformance/conformance_checks.h"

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
  const protocol::SweepRequest request{kSweepReadings,
                                       kSweepStepRad};
  const TimePoint asked_at = s.probe.link().clock().Now();
  Result<std::uint8_t> seq = s.probe.Command(request);
  if (!seq) return Fail(seq.error().message);
  std::vector<SonarReading> readings;
  int frames = 0;
  while (static_cast<int>(readings.size()) < request.count) {
    Result<Message> got = s.probe.Expect(MessageType::kSweepReadings, s.options.motion_timeout);
    if (!got) {
      return Fail("after " + std::to_string(readings.size()) + " readings: " + got.error().message);
    }
    const auto& part = std::get<protocol::SweepReadings>(*got);
    ++frames;
    if (part.total != request.count || part.first_index != static_cast<int>(readings.size())) {
      return Fail("SWEEP_READINGS frame " + std::to_string(frames) + ": first " +
                  std::to_string(part.first_index) + ", total " + std::to_string(part.total) +
                  " (expected first " + std::to_string(readings.size()) + ", total " +
                  std::to_string(request.count) + ")");
    }
    if (part.readings.empty()) return Fail("an empty SWEEP_READINGS frame inside a sweep");
    readings.insert(readings.end(), part.readings.begin(), part.readings.end());
  }
  // The robot's time for the sweep, as a server sees it: request sent to last frame read.
  const Duration took = s.probe.link().clock().Now() - asked_at;
  const int expected_frames = (request.count + 2) / 3;
  if (frames != expected_frames) {
    return Fail(std::to_string(frames) + " SWEEP_READINGS frames, expected " +
                std::to_string(expected_frames));
  }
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
  }
  // A sweep of 0 is one frame with no readings (README section 9).
  Result<Message> empty = s.probe.Ask(protocol::SweepRequest{0, request.step_rad},
                                      MessageType::kSweepReadings, s.options.reply_timeout);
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
  return Pass("23 readings in 8 frames in " + Seconds(took) + ", 15 deg apart in place (" +
              std::to_string(echoes) + " echoes, " + std::to_string(failed) +
              " failed); a sweep of 0 is one empty frame");
}

Outcome StopDuringMove(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const Pose2 target = Compose(*start, MakePose(0.3, 0.0, 0.0));
  Result<std::uint8_t> move = s.probe.Command(protocol::MoveTo{target});
  if (!move) return Fail(move.error().message);
  Result<std::uint8_t> stop = s.probe.Command(protocol::Stop{});
  if (!stop) return Fail(stop.error().message);
  std::optional<protocol::MoveResult> result;
  std::optional<Pose2> stopped_at;
  while (!result || !stopped_at) {
    Result<Message> got =
        s.probe.NextReply(s.options.motion_timeout, "MOVE_RESULT and POSE_REPORT");
    if (!got) return Fail(got.error().message);
    if (const auto* r = std::get_if<protocol::MoveResult>(&*got); r && !result) {
      result = *r;
    } else if (const auto* p = std::get_if<protocol::PoseReport>(&*got); p && !stopped_at) {
      stopped_at = p->odom_pose;
    } else {
      return Fail("unexpected " + Describe(*got) + " after MOVE_TO and STOP");
    }
  }
  Result<Pose2> a = AskPose(s);
  if (!a) return Fail(a.error().message);
  if (Result<std::vector<RawFrame>> wait = s.probe.Listen(300ms); !wait) {
    return Fail(wait.error().message);
  }
  Result<Pose2> b = AskPose(s);
  if (!b) return Fail(b.error().message);
  if (!PosesMatch(*a, *b, kStillToleranceM, kStillToleranceRad)) {
    return Fail("still moving after STOP: " + Describe(*a) + " then " + Describe(*b));
  }
  const double driven = Distance(*start, result->odom_pose);
  if (driven > 0.05) {
    Result<protocol::MoveResult> back = MoveTo(s, *start);
    if (!back) return Fail("moving back: " + back.error().message);
  }
  if (result->outcome == protocol::MoveOutcome::kArrived) {
    return Pass("the move had ended before the STOP came; POSE_REPORT, and still after");
  }
  return Pass("MOVE_RESULT blocked after " + Metres(driven) +
              " of 0.3 m, POSE_REPORT, and still 300 ms later");
}

Outcome Watchdog(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const Pose2 target = Compose(*start, MakePose(1.0, 0.0, 0.0));
  Result<std::uint8_t> move = s.probe.Command(protocol::MoveTo{target});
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
  Result<std::uint8_t> ask = s.probe.Command(protocol::GetPose{});
  if (!ask) return Fail("after the silence: " + ask.error().message);
  std::optional<protocol::MoveResult> result;
  std::optional<Pose2> a;
  while (!result || !a) {
    Result<Message> got =
        s.probe.NextReply(s.options.motion_timeout, "MOVE_RESULT and POSE_REPORT");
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
  return Pass("motors stopped after " + Metres(driven) + " of 1 m: MOVE_RESULT blocked " +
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
     "SWEEP_REQUEST 23 x 15 deg is answered by 8 SWEEP_READINGS frames, turning in place by "
     "the step",
     true, Sweep},
    {"stop-move", "STOP during a move ends it: MOVE_RESULT and POSE_REPORT, then standing still",
     true, StopDuringMove},
    {"watchdog", "a robot whose server falls silent stops its motors after about 1.5 s", true,
     Watchdog},
    {"blocked-move",
     "a MOVE_TO into an obstacle stops short of it, answered by MOVE_RESULT blocked (needs an "
     "obstacle within 2 m ahead)",
     true, BlockedMove},
};

}  // namespace

std::span<const CheckDef> MotionChecks() { return kMotionChecks; }

}  // namespace nxtmap::conformance::checks
