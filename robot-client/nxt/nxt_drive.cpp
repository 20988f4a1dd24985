#include "robot-client/nxt/nxt_drive.h"

#include <cmath>
#include <cstdlib>

namespace nxtmap::nxt {
namespace {

constexpr double kDegreesPerTurn = 360.0;
constexpr std::uint8_t kDriveMode = kModeMotorOn | kModeBrake | kModeRegulated;

// Counts turned from `from` to `to`, across an int32 wrap.
double CountDelta(std::int32_t from, std::int32_t to) {
  return static_cast<double>(static_cast<std::int32_t>(static_cast<std::uint32_t>(to) -
                                                       static_cast<std::uint32_t>(from)));
}

}  // namespace

Status ValidateNxtDriveConfig(const NxtDriveConfig& c) {
  if (c.left_port >= kOutputPortCount) return InvalidArgument("left_port must be 0 (A), 1 (B) or 2 (C)");
  if (c.right_port >= kOutputPortCount) return InvalidArgument("right_port must be 0 (A), 1 (B) or 2 (C)");
  if (c.left_port == c.right_port) return InvalidArgument("left_port and right_port must differ");
  if (!(c.wheel_diameter_m > 0.0)) return InvalidArgument("wheel_diameter_m must be > 0");
  if (!(c.track_width_m > 0.0)) return InvalidArgument("track_width_m must be > 0");
  if (c.travel_power < 1 || c.travel_power > 100) return InvalidArgument("travel_power must be in [1, 100]");
  if (c.rotate_power < 1 || c.rotate_power > 100) return InvalidArgument("rotate_power must be in [1, 100]");
  if (c.stall_timeout <= Duration::zero()) return InvalidArgument("stall_timeout must be > 0");
  return Status::Ok();
}

double WheelDegreesForDistance(double distance_m, double wheel_diameter_m) {
  return distance_m / (kPi * wheel_diameter_m) * kDegreesPerTurn;
}

Result<std::unique_ptr<NxtDrive>> NxtDrive::Create(NxtBrick& brick, Clock& clock,
                                                   NxtDriveConfig config) {
  if (Status valid = ValidateNxtDriveConfig(config); !valid.ok()) {
    return InvalidArgument("NXT drive config: " + valid.error().message);
  }
  std::unique_ptr<NxtDrive> drive(new NxtDrive(brick, clock, config));
  auto left = brick.GetOutputState(config.left_port);
  if (!left) return left.error();
  auto right = brick.GetOutputState(config.right_port);
  if (!right) return right.error();
  drive->left_ = *left;
  drive->right_ = *right;
  return drive;
}

NxtDrive::NxtDrive(NxtBrick& brick, Clock& clock, NxtDriveConfig config)
    : brick_(brick), clock_(clock), config_(config) {}

Status NxtDrive::Poll() {
  auto left = brick_.GetOutputState(config_.left_port);
  if (!left) return left.error();
  auto right = brick_.GetOutputState(config_.right_port);
  if (!right) return right.error();
  const double sign = config_.reversed ? -1.0 : 1.0;
  const double metres_per_degree = kPi * config_.wheel_diameter_m / kDegreesPerTurn;
  const double dl = sign * CountDelta(left_.tacho_count, left->tacho_count) * metres_per_degree;
  const double dr = sign * CountDelta(right_.tacho_count, right->tacho_count) * metres_per_degree;
  left_ = *left;
  right_ = *right;
  // Differential-drive dead reckoning, the chord taken at the mid-step heading.
  const double ds = 0.5 * (dl + dr);
  const double dtheta = (dr - dl) / config_.track_width_m;
  const double heading = pose_.theta + 0.5 * dtheta;
  pose_ = MakePose(pose_.x + ds * std::cos(heading), pose_.y + ds * std::sin(heading),
                   pose_.theta + dtheta);
  return Status::Ok();
}

Status NxtDrive::StartMotion(double left_degrees, double right_degrees, int power) {
  if (moving_) {
    if (auto braked = Brake(); !braked) return braked;
  }
  if (auto polled = Poll(); !polled) return polled;
  last_stalled_ = false;
  const auto left_limit = static_cast<std::uint32_t>(std::lround(std::abs(left_degrees)));
  const auto right_limit = static_cast<std::uint32_t>(std::lround(std::abs(right_degrees)));
  // A tacho limit of 0 would run forever: a motion under half a degree is no motion.
  if (left_limit == 0 && right_limit == 0) return Status::Ok();
  const int sign = config_.reversed ? -1 : 1;
  auto command = [&](std::uint8_t port, double degrees, std::uint32_t limit) {
    SetOutputStateRequest r;
    r.port = port;
    r.power = static_cast<std::int8_t>(limit == 0 ? 0 : (degrees < 0 ? -power : power) * sign);
    r.mode = kDriveMode;
    r.regulation_mode = kRegulationMotorSpeed;
    r.run_state = limit == 0 ? kRunStateIdle : kRunStateRunning;
    r.tacho_limit = limit;
    return brick_.SetOutputState(r, ReplyMode::kNotWanted);
  };
  if (auto s = command(config_.left_port, left_degrees, left_limit); !s) return s;
  if (auto s = command(config_.right_port, right_degrees, right_limit); !s) return s;
  left_start_ = left_.tacho_count;
  right_start_ = right_.tacho_count;
  left_limit_ = left_limit;
  right_limit_ = right_limit;
  moving_ = true;
  last_progress_ = clock_.Now();
  return Status::Ok();
}

Status NxtDrive::StartRotate(double angle_rad) {
  // Turning in place: each wheel rolls an arc of angle * track / 2, in opposite senses
  // (counter-clockwise: the right wheel forwards).
  const double wheel_m = angle_rad * 0.5 * config_.track_width_m;
  const double degrees = WheelDegreesForDistance(wheel_m, config_.wheel_diameter_m);
  return StartMotion(-degrees, degrees, config_.rotate_power);
}

Status NxtDrive::StartTravel(double distance_m) {
  const double degrees = WheelDegreesForDistance(distance_m, config_.wheel_diameter_m);
  return StartMotion(degrees, degrees, config_.travel_power);
}

Result<bool> NxtDrive::Update() {
  if (!moving_) return false;
  const std::int32_t left_before = left_.tacho_count;
  const std::int32_t right_before = right_.tacho_count;
  if (auto polled = Poll(); !polled) return polled.error();
  auto done = [](const OutputState& s, std::int32_t start, std::uint32_t limit) {
    return limit == 0 || s.run_state == kRunStateIdle ||
           std::abs(CountDelta(start, s.tacho_count)) >= static_cast<double>(limit);
  };
  if (done(left_, left_start_, left_limit_) && done(right_, right_start_, right_limit_)) {
    moving_ = false;
    return false;
  }
  const TimePoint now = clock_.Now();
  if (left_.tacho_count != left_before || right_.tacho_count != right_before) {
    last_progress_ = now;
  } else if (now - last_progress_ >= config_.stall_timeout) {
    if (auto braked = Brake(); !braked) return braked.error();
    last_stalled_ = true;
    return false;
  }
  return true;
}

Status NxtDrive::Brake() {
  // nxt-python's brake: power 0, motor on with brake and speed regulation, running, no
  // limit: the firmware holds the wheel where it is.
  for (std::uint8_t port : {config_.left_port, config_.right_port}) {
    SetOutputStateRequest r;
    r.port = port;
    r.power = 0;
    r.mode = kDriveMode;
    r.regulation_mode = kRegulationMotorSpeed;
    r.run_state = kRunStateRunning;
    r.tacho_limit = 0;
    if (auto s = brick_.SetOutputState(r, ReplyMode::kNotWanted); !s) return s;
  }
  moving_ = false;
  return Status::Ok();
}

Status NxtDrive::Stop() {
  if (auto braked = Brake(); !braked) return braked;
  return Poll();
}

Result<Pose2> NxtDrive::OdometryPose() {
  if (auto polled = Poll(); !polled) return polled.error();
  return pose_;
}

Status NxtDrive::SetOdometryPose(const Pose2& pose) {
  // The counts read now are the new pose's zero: poll first so that wheel motion before
  // this call is not added to the new pose.
  if (auto polled = Poll(); !polled) return polled;
  pose_ = pose;
  return Status::Ok();
}

}  // namespace nxtmap::nxt
