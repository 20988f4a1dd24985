#include "robot-client/app/move_executor.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/angle.h"
#include "common/check.h"

namespace nxtmap::robot {

double TurnToFace(const Pose2& from, const Pose2& to, double min_travel_m) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (std::hypot(dx, dy) < min_travel_m) return 0.0;
  return AngleDiff(std::atan2(dy, dx), from.theta);
}

double StopMargin(double closing_per_check_m, const MoveOptions& options) {
  if (!options.predict_stop) return 0.0;
  const double rolled = closing_per_check_m * (options.blocked_pings + options.brake_lag_checks);
  return std::max(0.0, rolled - options.stop_tolerance_m);
}

MoveExecutor::MoveExecutor(Drive& drive, RangeSensor& sensor, MoveOptions options)
    : drive_(drive), sensor_(sensor), options_(std::move(options)) {
  NXTMAP_CHECK(options_.brake_lag_checks >= 0.0 && std::isfinite(options_.brake_lag_checks),
               "MoveOptions::brake_lag_checks must be finite and >= 0");
  NXTMAP_CHECK(options_.stop_tolerance_m >= 0.0 && std::isfinite(options_.stop_tolerance_m),
               "MoveOptions::stop_tolerance_m must be finite and >= 0");
}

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
  checks_ = 0;
  last_range_m_.reset();
  // Until the echoes tell, the travel closes as fast as the last ones drove.
  rate_count_ = travel_rate_m_per_check_ ? 1 : 0;
  rates_[0] = travel_rate_m_per_check_.value_or(0.0);
  closing_per_check_m_ = rates_[0];
  // An obstacle already too close: blocked without moving (standing, nothing to predict).
  Result<bool> ahead = ObstacleAhead(/*travelling=*/false);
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

Result<bool> MoveExecutor::ObstacleAhead(bool travelling) {
  Result<std::optional<double>> range = sensor_.Ping();
  if (!range) return range.error();
  ++checks_;
  bool close = false;
  if (range->has_value()) {
    ObserveRange(**range);
    const double margin_m = travelling ? StopMargin(closing_per_check_m_, options_) : 0.0;
    close = **range - margin_m < options_.stop_distance_m;
  }
  close_pings_ = close ? close_pings_ + 1 : 0;
  return close_pings_ >= options_.blocked_pings;
}

void MoveExecutor::ObserveRange(double range_m) {
  if (last_range_m_) {
    std::copy_backward(rates_.begin(), rates_.end() - 1, rates_.end());
    rates_[0] = (*last_range_m_ - range_m) / (checks_ - last_range_check_);
    rate_count_ = std::min(rate_count_ + 1, static_cast<int>(rates_.size()));
    const double a = rates_[0], b = rates_[1], c = rates_[2];
    double rate = a;
    if (rate_count_ == 2) rate = 0.5 * (a + b);
    if (rate_count_ == 3) rate = std::max(std::min(a, b), std::min(std::max(a, b), c));
    closing_per_check_m_ = std::max(0.0, rate);
  }
  // Without an earlier echo in this travel the last rate stands.
  last_range_m_ = range_m;
  last_range_check_ = checks_;
}

void MoveExecutor::LearnTravelRate(const Pose2& end) {
  const int travel_checks = checks_ - 1;  // the first was taken standing
  if (travel_checks < kMinChecksToLearn) return;
  const double driven_m = std::hypot(end.x - travel_start_.x, end.y - travel_start_.y);
  travel_rate_m_per_check_ = driven_m / travel_checks;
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
    Result<bool> ahead = ObstacleAhead(/*travelling=*/true);
    if (!ahead) return fail(ahead.error());
    if (*ahead) {
      if (Status s = drive_.Stop(); !s) return fail(s.error());
      if (Status s = Finish(protocol::MoveOutcome::kBlocked); !s) return fail(s.error());
      LearnTravelRate(result_->odom_pose);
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
      LearnTravelRate(*pose);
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
