#include "protocol/conformance/conformance_stop_checks.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "common/angle.h"
#include "common/duration_text.h"

namespace nxtmap::conformance::checks {
namespace {

using namespace std::chrono_literals;
using protocol::Message;
using protocol::MessageType;

constexpr double kStillToleranceM = 0.0011;
constexpr double kStillToleranceRad = DegToRad(0.11);
constexpr double kHeadingToleranceRad = DegToRad(3.0);
// How long a sweep runs before the STOP: a few readings on a robot in real time.
constexpr Duration kSweepBeforeStop = 600ms;

double Distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string Metres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", m);
  return text;
}

// Two poses 300 ms apart the same: the motors are stopped.
Outcome StandsStill(Suite& s, const std::string& after) {
  Result<Pose2> a = AskPose(s);
  if (!a) return Fail(a.error().message);
  if (Result<std::vector<RawFrame>> wait = s.probe.Listen(300ms); !wait) {
    return Fail(wait.error().message);
  }
  Result<Pose2> b = AskPose(s);
  if (!b) return Fail(b.error().message);
  if (!PosesMatch(*a, *b, kStillToleranceM, kStillToleranceRad)) {
    return Fail("still moving " + after + ": " + Describe(*a) + " then " + Describe(*b));
  }
  return Pass("");
}

Status MoveBack(Suite& s, const Pose2& to) {
  Result<Message> back =
      s.probe.Ask(protocol::MoveTo{to}, MessageType::kMoveResult, s.options.motion_timeout);
  if (!back) return MakeError(back.error().code, "moving back: " + back.error().message);
  return Status::Ok();
}

}  // namespace

Outcome StopDuringMove(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const Pose2 target = Compose(*start, MakePose(0.3, 0.0, 0.0));
  Result<SentCommand> move = s.probe.Command(protocol::MoveTo{target});
  if (!move) return Fail(move.error().message);
  Result<SentCommand> stop = s.probe.Command(protocol::Stop{});
  if (!stop) return Fail(stop.error().message);
  Result<Message> first = s.probe.NextReplyOf({move->number, stop->number},
                                              s.options.motion_timeout, "MOVE_RESULT");
  if (!first) return Fail(first.error().message);
  const auto* result = std::get_if<protocol::MoveResult>(&*first);
  if (!result) {
    return Fail(Describe(*first) + " came first: the interrupted MOVE_TO's MOVE_RESULT must "
                "come before STOP's POSE_REPORT");
  }
  const protocol::MoveResult moved = *result;
  Result<Message> second =
      s.probe.NextReplyOf({stop->number}, s.options.motion_timeout, "POSE_REPORT to STOP");
  if (!second) return Fail("after the MOVE_RESULT: " + second.error().message);
  if (protocol::TypeOf(*second) != MessageType::kPoseReport) {
    return Fail("STOP answered by " + Describe(*second));
  }
  if (Outcome still = StandsStill(s, "after STOP"); still.verdict != Verdict::kPass) return still;
  const double driven = Distance(*start, moved.odom_pose);
  if (driven > 0.05) {
    if (Status back = MoveBack(s, *start); !back) return Fail(back.error().message);
  }
  if (moved.outcome == protocol::MoveOutcome::kArrived) {
    return Pass("the move had ended before the STOP came: MOVE_RESULT arrived, POSE_REPORT, "
                "and still after");
  }
  if (moved.outcome != protocol::MoveOutcome::kStopped) {
    return Fail("the move STOP ended was answered " + Describe(*first) + ", not stopped (2)");
  }
  return Pass("MOVE_RESULT stopped after " + Metres(driven) +
              " of 0.3 m, then POSE_REPORT, and still 300 ms later");
}

Outcome StopDuringSweep(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const protocol::SweepRequest request{kSweepReadings, kSweepStepRad};
  Result<SentCommand> sweep = s.probe.Command(request);
  if (!sweep) return Fail(sweep.error().message);
  if (Result<std::vector<RawFrame>> wait = s.probe.Listen(kSweepBeforeStop); !wait) {
    return Fail(wait.error().message);
  }
  Result<SentCommand> stop = s.probe.Command(protocol::Stop{});
  if (!stop) return Fail(stop.error().message);
  std::optional<int> total;
  int taken = 0, frames = 0;
  for (;;) {
    Result<Message> got = s.probe.NextReplyOf({sweep->number, stop->number},
                                              s.options.motion_timeout, "SWEEP_READINGS");
    if (!got) return Fail("after " + std::to_string(taken) + " readings: " + got.error().message);
    if (const auto* part = std::get_if<protocol::SweepReadings>(&*got)) {
      ++frames;
      if (!total) total = part->total;
      if (part->total != *total || part->first_index != taken) {
        return Fail("SWEEP_READINGS frame " + std::to_string(frames) + ": first " +
                    std::to_string(part->first_index) + ", total " +
                    std::to_string(part->total) + " after " + std::to_string(taken));
      }
      taken += static_cast<int>(part->readings.size());
      if (taken >= *total) break;
      continue;
    }
    if (protocol::TypeOf(*got) == MessageType::kPoseReport) {
      return Fail("STOP's POSE_REPORT came before the interrupted sweep's SWEEP_READINGS (" +
                  std::to_string(taken) + " readings so far)");
    }
    return Fail("unexpected " + Describe(*got) + " after SWEEP_REQUEST and STOP");
  }
  Result<Message> pose =
      s.probe.NextReplyOf({stop->number}, s.options.motion_timeout, "POSE_REPORT to STOP");
  if (!pose) return Fail("after the sweep's frames: " + pose.error().message);
  if (protocol::TypeOf(*pose) != MessageType::kPoseReport) {
    return Fail("STOP answered by " + Describe(*pose));
  }
  if (Outcome still = StandsStill(s, "after STOP"); still.verdict != Verdict::kPass) return still;
  if (Status back = MoveBack(s, *start); !back) return Fail(back.error().message);
  const int expected_frames = *total == 0 ? 1 : (*total + 1) / 2;
  if (frames != expected_frames) {
    return Fail(std::to_string(frames) + " SWEEP_READINGS frames for a total of " +
                std::to_string(*total) + ", expected " + std::to_string(expected_frames));
  }
  if (*total >= request.count) {
    return Skip("the sweep of " + std::to_string(request.count) + " had ended before the STOP "
                "came (a robot faster than real time?): nothing was left to stop");
  }
  return Pass("STOP " + MillisText(kSweepBeforeStop) + " into a sweep of " +
              std::to_string(request.count) + ": SWEEP_READINGS total " + std::to_string(*total) +
              " in " + std::to_string(frames) + " frames, then POSE_REPORT, and still");
}

Outcome RepeatWhileRunning(Suite& s) {
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const Pose2 target = Compose(*start, MakePose(0.25, 0.0, 0.0));
  Result<SentCommand> move = s.probe.Command(protocol::MoveTo{target});
  if (!move) return Fail(move.error().message);
  if (Result<std::vector<RawFrame>> wait = s.probe.Listen(150ms); !wait) {
    return Fail(wait.error().message);
  }
  // The same command, the same number, a new frame (new seq, no IS_RETRANSMIT): what a
  // server sends after a reconnect (README section 7.3).
  Result<SentCommand> again = s.probe.Command(protocol::MoveTo{target, move->number});
  if (!again) return Fail("MOVE_TO #" + std::to_string(move->number) + " sent again: " +
                          again.error().message);
  Result<Message> reply =
      s.probe.NextReplyOf({move->number}, s.options.motion_timeout, "MOVE_RESULT");
  if (!reply) return Fail(reply.error().message);
  if (protocol::TypeOf(*reply) != MessageType::kMoveResult) {
    // Let the move end before the next check.
    (void)s.probe.NextReplyOf({move->number}, s.options.motion_timeout, "MOVE_RESULT");
    (void)MoveBack(s, *start);
    return Fail("MOVE_TO #" + std::to_string(move->number) + " sent again while it ran was "
                "answered by " + Describe(*reply) + " (its one MOVE_RESULT must follow when it "
                "ends)");
  }
  const protocol::MoveResult result = std::get<protocol::MoveResult>(*reply);
  Result<std::vector<RawFrame>> after = s.probe.Listen(500ms);
  if (!after) return Fail(after.error().message);
  for (const RawFrame& f : *after) {
    if (f.message && !f.repeat && protocol::TypeOf(*f.message) == MessageType::kMoveResult) {
      return Fail("MOVE_TO #" + std::to_string(move->number) + " answered twice");
    }
  }
  if (Status back = MoveBack(s, *start); !back) return Fail(back.error().message);
  return Pass("MOVE_TO #" + std::to_string(move->number) + " sent again while it ran: one " +
              Describe(*reply) + " at " + Describe(result.odom_pose));
}

Outcome SameNumber(Suite& s) {
  const bool moves = !s.options.bench && s.hello_ack->capabilities.can_move;
  if (!moves) {
    Result<SentCommand> first = s.probe.Command(protocol::ReadingRequest{});
    if (!first) return Fail(first.error().message);
    Result<Message> a = s.probe.Expect(MessageType::kReading, s.options.reply_timeout);
    if (!a) return Fail(a.error().message);
    if (Result<std::vector<RawFrame>> wait = s.probe.Listen(100ms); !wait) {
      return Fail(wait.error().message);
    }
    Result<SentCommand> again = s.probe.Command(protocol::ReadingRequest{first->number});
    if (!again) return Fail(again.error().message);
    Result<Message> b = s.probe.Expect(MessageType::kReading, s.options.reply_timeout);
    if (!b) return Fail("READING_REQUEST #" + std::to_string(first->number) +
                        " sent again: " + b.error().message);
    const SonarReading& ra = std::get<protocol::Reading>(*a).reading;
    const SonarReading& rb = std::get<protocol::Reading>(*b).reading;
    if (!(ra == rb)) {
      return Fail("READING_REQUEST #" + std::to_string(first->number) + " sent again was "
                  "executed again: another reading (robot time " +
                  std::to_string(ra.robot_time_s) + " s, then " +
                  std::to_string(rb.robot_time_s) + " s)");
    }
    return Pass("READING_REQUEST #" + std::to_string(first->number) +
                " sent again: the same READING sent again" +
                (ra.robot_time_s == 0 ? " (robot time 0: a new reading could look the same)"
                                      : ""));
  }
  Result<Pose2> start = AskPose(s);
  if (!start) return Fail(start.error().message);
  const protocol::SweepRequest request{2, kSweepStepRad};
  Result<SentCommand> first = s.probe.Command(request);
  if (!first) return Fail(first.error().message);
  Result<SweepReply> a = CollectSweep(s, first->number, s.options.motion_timeout);
  if (!a) return Fail(a.error().message);
  Result<SentCommand> again =
      s.probe.Command(protocol::SweepRequest{request.count, request.step_rad, first->number});
  if (!again) return Fail(again.error().message);
  Result<SweepReply> b = CollectSweep(s, first->number, s.options.motion_timeout);
  if (!b) return Fail("SWEEP_REQUEST #" + std::to_string(first->number) + " sent again: " +
                      b.error().message);
  Result<Pose2> now = AskPose(s);
  if (!now) return Fail(now.error().message);
  if (Status back = MoveBack(s, *start); !back) return Fail(back.error().message);
  if (!(a->readings == b->readings)) {
    return Fail("SWEEP_REQUEST #" + std::to_string(first->number) + " sent again was executed "
                "again: other readings");
  }
  const double turned = AngleDiff(now->theta, start->theta);
  if (std::abs(AngleDiff(turned, request.step_rad)) > kHeadingToleranceRad) {
    return Fail("after SWEEP_REQUEST #" + std::to_string(first->number) + " twice the robot "
                "turned " + std::to_string(RadToDeg(turned)).substr(0, 5) + " deg, not one "
                "step of 15");
  }
  return Pass("SWEEP_REQUEST #" + std::to_string(first->number) + " (2 x 15 deg) sent again: "
              "the same " + std::to_string(b->frames) + " frame(s) sent again, turned once");
}

}  // namespace nxtmap::conformance::checks
