#include "robot-client/sim/sim_drive.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "robot-client/hardware/wheel_degrees.h"

namespace nxtmap::sim {
namespace {

// A motion this close to done is done (rounding of speed * time).
constexpr double kDoneTolerance = 1e-12;

}  // namespace

SimDrive::SimDrive(SimRobot& robot, Clock& clock, SimDriveOptions options)
    : robot_(robot),
      clock_(clock),
      options_(options),
      epoch_(clock.Now()),
      last_update_(epoch_),
      odometry_(robot.true_pose()) {
  NXTMAP_CHECK(options_.linear_speed_mps > 0.0 && options_.angular_speed_radps > 0.0,
               "SimDrive speeds must be > 0");
  NXTMAP_CHECK(options_.max_step_m > 0.0 && options_.max_step_rad > 0.0,
               "SimDrive steps must be > 0");
  NXTMAP_CHECK(options_.wheel_diameter_m > 0.0 && options_.track_width_m > 0.0,
               "SimDrive wheel diameter and track width must be > 0");
  Record();
}

double SimDrive::robot_time_s() const { return ToSeconds(last_update_ - epoch_); }

void SimDrive::Record() { Record(last_update_); }

void SimDrive::Record(TimePoint at) {
  log_.Append({ToSeconds(at - epoch_), robot_.true_pose(), odometry_});
}

Status SimDrive::StartRotate(double angle_rad) { return Start(Motion::kRotate, angle_rad); }
Status SimDrive::StartTravel(double distance_m) { return Start(Motion::kTravel, distance_m); }

Status SimDrive::Start(Motion motion, double amount) {
  if (!std::isfinite(amount)) {
    return MakeError(ErrorCode::kInvalidArgument, "simulated drive: motion amount is not finite");
  }
  // A new motion replaces the one in progress, as a new motor command does on the NXT.
  AdvanceTo(clock_.Now());
  motion_ = amount == 0.0 ? Motion::kNone : motion;
  target_ = std::abs(amount);
  sign_ = amount < 0.0 ? -1.0 : 1.0;
  done_ = 0.0;
  last_blocked_ = false;
  robot_.BeginMotion();
  Record();
  return Status::Ok();
}

void SimDrive::AdvanceTo(TimePoint now) {
  if (now <= last_update_) return;
  const TimePoint from = last_update_;
  const double dt = ToSeconds(now - from);
  last_update_ = now;
  if (motion_ == Motion::kNone) return;
  const bool rotating = motion_ == Motion::kRotate;
  const double speed = rotating ? options_.angular_speed_radps : options_.linear_speed_mps;
  const double max_step = rotating ? options_.max_step_rad : options_.max_step_m;
  double remaining = std::min(target_ - done_, speed * dt);
  const double done_before = done_;
  while (remaining > 0.0) {
    const double step = std::min(remaining, max_step);
    const double amount = sign_ * step;
    const BodyMotion commanded = rotating ? BodyMotion{0.0, amount} : BodyMotion{amount, 0.0};
    const double fraction = robot_.Move(commanded);
    // The odometry counts what the wheels turned: the commanded motion, up to a contact.
    if (rotating) {
      odometry_ = MakePose(odometry_.x, odometry_.y, odometry_.theta + fraction * amount);
      const double turn_deg = robot::WheelDegreesForTurn(
          fraction * amount, options_.track_width_m, options_.wheel_diameter_m);
      left_wheel_deg_ -= turn_deg;
      right_wheel_deg_ += turn_deg;
    } else {
      const double travel_deg =
          robot::WheelDegreesForDistance(fraction * amount, options_.wheel_diameter_m);
      left_wheel_deg_ += travel_deg;
      right_wheel_deg_ += travel_deg;
      odometry_ = MakePose(odometry_.x + fraction * amount * std::cos(odometry_.theta),
                           odometry_.y + fraction * amount * std::sin(odometry_.theta),
                           odometry_.theta);
    }
    done_ += fraction * step;
    remaining -= step;
    if (fraction < 1.0) {
      motion_ = Motion::kNone;
      last_blocked_ = true;
      break;
    }
  }
  if (motion_ != Motion::kNone && target_ - done_ <= kDoneTolerance) motion_ = Motion::kNone;
  // A motion that ended (done or at a contact) before `now` is logged when it ended.
  const TimePoint at =
      motion_ == Motion::kNone ? from + FromSeconds((done_ - done_before) / speed) : now;
  Record(std::min(at, now));
}

Result<bool> SimDrive::Update() {
  AdvanceTo(clock_.Now());
  return moving();
}

Status SimDrive::Stop() {
  AdvanceTo(clock_.Now());
  if (motion_ != Motion::kNone) {
    motion_ = Motion::kNone;
    Record();
  }
  return Status::Ok();
}

Result<Pose2> SimDrive::OdometryPose() {
  AdvanceTo(clock_.Now());
  return odometry_;
}

Result<robot::WheelCounts> SimDrive::WheelRotationCounts() {
  // Only a motion in progress is brought up to date: at rest a read changes nothing, not
  // even robot_time_s() (the time of the last update), so reporting the counts leaves a
  // run's recorded times as they were.
  if (motion_ != Motion::kNone) AdvanceTo(clock_.Now());
  return robot::WheelCounts{static_cast<std::int32_t>(std::lround(left_wheel_deg_)),
                            static_cast<std::int32_t>(std::lround(right_wheel_deg_))};
}

Status SimDrive::SetOdometryPose(const Pose2& pose) {
  AdvanceTo(clock_.Now());
  odometry_ = MakePose(pose.x, pose.y, pose.theta);
  Record();
  return Status::Ok();
}

}  // namespace nxtmap::sim
