#pragma once
// The simulated robot as a Drive (robot-client/hardware/drive.h): rotations and travels
// take robot time at configurable speeds; Update() advances the motion to clock.Now(), so
// with a FakeClock (the caller's SleepFor advances it) a run is as fast as possible and
// with a SteadyClock it is real time. The odometry reports the commanded (wheel-count)
// motion, as a real robot's does, while the body moves by the noisy version; a contact
// stops the motion, and the odometry keeps what the wheels did until then. Every change
// is recorded in the truth log.

#include "common/clock.h"
#include "common/pose2.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/sim/truth_log.h"

namespace nxtmap::sim {

struct SimDriveOptions {
  double linear_speed_mps = 0.1;
  double angular_speed_radps = DegToRad(60.0);
  // Integration steps (the body moves in chords of at most these).
  double max_step_m = 0.005;
  double max_step_rad = DegToRad(1.0);
  // The wheels the rotation counts are turned from (the protocol's default capabilities).
  double wheel_diameter_m = 0.056;
  double track_width_m = 0.12;

  friend bool operator==(const SimDriveOptions&, const SimDriveOptions&) = default;
};

class SimDrive final : public robot::Drive {
 public:
  // The odometry starts at the body's true pose (the world's start). `robot` and `clock`
  // must outlive the drive.
  SimDrive(SimRobot& robot, Clock& clock, SimDriveOptions options = {});

  Status StartRotate(double angle_rad) override;
  Status StartTravel(double distance_m) override;
  // True while the motion is in progress; false once it is done or stopped by contact.
  Result<bool> Update() override;
  Status Stop() override;
  Result<Pose2> OdometryPose() override;
  Status SetOdometryPose(const Pose2& pose) override;
  // What the wheels turned for the commanded motion, up to a contact, as the odometry: a
  // travel of d turns both by d / (pi x wheel diameter) turns, a rotation of a turns them
  // by a x track width / 2 that way, the left one backwards for a counter-clockwise turn.
  // Rounded to whole degrees from the exact angles, so no rounding adds up.
  Result<robot::WheelCounts> WheelRotationCounts() override;

  bool moving() const { return motion_ != Motion::kNone; }
  // True when the last motion ended at a contact (the body hit something).
  bool last_motion_blocked() const { return last_blocked_; }
  const Pose2& odometry_pose() const { return odometry_; }
  // Seconds of robot time since the drive was made.
  double robot_time_s() const;
  const TruthLog& truth_log() const { return log_; }
  const SimDriveOptions& options() const { return options_; }
  SimRobot& robot() { return robot_; }

 private:
  enum class Motion { kNone, kRotate, kTravel };
  Status Start(Motion motion, double amount);
  void AdvanceTo(TimePoint now);
  void Record();
  void Record(TimePoint at);

  SimRobot& robot_;
  Clock& clock_;
  SimDriveOptions options_;
  TimePoint epoch_;
  TimePoint last_update_;
  Pose2 odometry_;
  Motion motion_ = Motion::kNone;
  double target_ = 0.0;  // |commanded amount| (m or rad)
  double sign_ = 1.0;
  double done_ = 0.0;    // commanded amount already driven, <= target_
  bool last_blocked_ = false;
  // The wheels' angles since the drive was made, degrees (exact).
  double left_wheel_deg_ = 0.0;
  double right_wheel_deg_ = 0.0;
  TruthLog log_;
};

}  // namespace nxtmap::sim
