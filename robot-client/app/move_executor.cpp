#include "robot-client/app/move_executor.h"

#include <cmath>
#include <utility>

#include "common/angle.h"

namespace nxtmap::robot {

double TurnToFace(const Pose2& from, const Pose2& to, double min_travel_m) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (std::hypot(dx, dy) < min_travel_m) return 0.0;
  return AngleDiff(std::atan2(dy, dx), from.theta);
}

MoveExecutor::MoveExecutor(Drive& drive, RangeSensor& sensor, MoveOptions options)
    : drive_(drive), sensor_(sensor), options_(std::move(options)) {}

Status MoveExecutor::Start(const Pose2& target) {
  NXTMAP_CHECK(!active(), "MoveExecutor::Start while a move is in progress");
  target_ = target;
  result_.reset();
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  const double turn = TurnToFace(*pose, target_, options_.min_travel_m);
  if (std::abs(turn) < options_.min_turn_rad) return BeginTravel();
  if (Status s = drive_.StartRotate(turn); !s) return s;
  phase_ = Phase::kRotateToFace;
  return Status::Ok();
}

Status MoveExecutor::BeginTravel() {
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  travel_start_ = *pose;
  // Distance along the heading actually reached, so a small turn error does not
  // overshoot the target.
  const double dx = target_.x - pose->x, dy = target_.y - pose->y;
  travel_goal_m_ = dx * std::cos(pose->theta) + dy * std::sin(pose->theta);
  if (travel_goal_m_ < options_.min_travel_m) return BeginFinalTurn();
  close_pings_ = 0;
  // An obstacle already too close: blocked without moving.
  Result<bool> ahead = ObstacleAhead();
  if (!ahead) return ahead.error();
  if (*ahead) return Finish(protocol::MoveOutcome::kBlocked);
  if (Status s = drive_.StartTravel(travel_goal_m_); !s) return s;
  phase_ = Phase::kTravel;
  return Status::Ok();
}

Status MoveExecutor::BeginFinalTurn() {
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  const double turn = AngleDiff(target_.theta, pose->theta);
  if (std::abs(turn) < options_.min_turn_rad) return Finish(protocol::MoveOutcome::kArrived);
  if (Status s = drive_.StartRotate(turn); !s) return s;
  phase_ = Phase::kRotateToHeading;
  return Status::Ok();
}

Status MoveExecutor::Finish(protocol::MoveOutcome outcome) {
  phase_ = Phase::kIdle;
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  result_ = protocol::MoveResult{outcome, *pose};
  return Status::Ok();
}

Result<bool> MoveExecutor::ObstacleAhead() {
  Result<std::optional<double>> range = sensor_.Ping();
  if (!range) return range.error();
  if (range->has_value() && **range < options_.stop_distance_m) {
    ++close_pings_;
  } else {
    close_pings_ = 0;
  }
  return close_pings_ >= options_.blocked_pings;
}

Result<bool> MoveExecutor::Step() {
  if (phase_ == Phase::kIdle) return false;
  // Any failure below stops the motors before it is reported.
  auto fail = [this](const Error& error) -> Result<bool> {
    (void)drive_.Stop();
    phase_ = Phase::kIdle;
    return error;
  };
  Result<bool> moving = drive_.Update();
  if (!moving) return fail(moving.error());
  if (phase_ == Phase::kTravel && *moving) {
    Result<bool> ahead = ObstacleAhead();
    if (!ahead) return fail(ahead.error());
    if (*ahead) {
      if (Status s = drive_.Stop(); !s) return fail(s.error());
      if (Status s = Finish(protocol::MoveOutcome::kBlocked); !s) return fail(s.error());
      return false;
    }
    return true;
  }
  if (*moving) return true;
  Status next;
  switch (phase_) {
    case Phase::kRotateToFace:
      next = BeginTravel();
      break;
    case Phase::kTravel: {
      // The drive ended the travel by itself: short of the goal means something (contact)
      // stopped it.
      Result<Pose2> pose = drive_.OdometryPose();
      if (!pose) return fail(pose.error());
      const double driven = std::hypot(pose->x - travel_start_.x, pose->y - travel_start_.y);
      if (driven < travel_goal_m_ - options_.short_travel_tolerance_m) {
        next = Finish(protocol::MoveOutcome::kBlocked);
      } else {
        next = BeginFinalTurn();
      }
      break;
    }
    case Phase::kRotateToHeading:
      next = Finish(protocol::MoveOutcome::kArrived);
      break;
    case Phase::kIdle:
      break;
  }
  if (!next) return fail(next.error());
  return active();
}

Status MoveExecutor::Abort() {
  if (!active()) return Status::Ok();
  phase_ = Phase::kIdle;
  if (Status s = drive_.Stop(); !s) return s;
  return Finish(protocol::MoveOutcome::kBlocked);
}

}  // namespace nxtmap::robot
