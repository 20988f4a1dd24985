#pragma once
// The NXT as a differential Drive (robot-client/hardware/drive.h): two motors on
// configurable output ports, driven with SETOUTPUTSTATE (no-reply telegrams, docs/nxt.md §1.8)
// with a tacho limit per motion, read with GETOUTPUTSTATE, and dead reckoning from the
// motors' TachoCount (degrees) for a differential drive. Speed regulation (not sync):
// setting up synchronised regulation resets TachoCount (docs/nxt.md §1.4), which would lose
// the odometry.

#include <cstdint>
#include <memory>
#include <string>

#include "common/clock.h"
#include "common/pose2.h"
#include "common/result.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/nxt/direct_command.h"
#include "robot-client/nxt/nxt_brick.h"

namespace nxtmap::nxt {

struct NxtDriveConfig {
  std::uint8_t left_port = kOutputPortB;   // 0=A, 1=B, 2=C
  std::uint8_t right_port = kOutputPortC;
  double wheel_diameter_m = 0.056;  // the NXT 2.0 kit's 56 mm tyre
  double track_width_m = 0.12;      // wheel contact points, centre to centre
  int travel_power = 50;            // percent, 1..100
  int rotate_power = 30;            // percent, 1..100
  // Motors mounted so that positive power drives the robot backwards.
  bool reversed = false;
  // A motion whose counts do not change for this long while it should run (a stalled
  // robot) ends: the motors are braked and Update() reports it done.
  Duration stall_timeout = std::chrono::milliseconds(1000);
};

// Ok when `config` is usable, else kInvalidArgument saying what is wrong ("left_port and
// right_port must differ").
Status ValidateNxtDriveConfig(const NxtDriveConfig& config);

// Degrees a wheel of `wheel_diameter_m` turns to roll `distance_m`.
double WheelDegreesForDistance(double distance_m, double wheel_diameter_m);

class NxtDrive final : public robot::Drive {
 public:
  // Reads both motors once: their TachoCount is the odometry's zero, and the odometry
  // pose starts at (0, 0, 0). `brick` and `clock` must outlive the drive. Errors: a bad
  // config (kInvalidArgument) or the brick's error.
  static Result<std::unique_ptr<NxtDrive>> Create(NxtBrick& brick, Clock& clock,
                                                  NxtDriveConfig config = {});

  Status StartRotate(double angle_rad) override;
  Status StartTravel(double distance_m) override;
  Result<bool> Update() override;
  Status Stop() override;
  Result<Pose2> OdometryPose() override;
  Status SetOdometryPose(const Pose2& pose) override;

  const NxtDriveConfig& config() const { return config_; }
  // The last TachoCount read from each motor (raw, before `reversed`).
  std::int32_t left_tacho_count() const { return left_.tacho_count; }
  std::int32_t right_tacho_count() const { return right_.tacho_count; }
  bool moving() const { return moving_; }
  // True when the last motion ended because the wheels stopped turning (stall_timeout).
  bool last_motion_stalled() const { return last_stalled_; }

 private:
  NxtDrive(NxtBrick& brick, Clock& clock, NxtDriveConfig config);
  // Reads both motors and advances the odometry by what the wheels turned since the last
  // read.
  Status Poll();
  Status StartMotion(double left_degrees, double right_degrees, int power);
  Status Brake();

  NxtBrick& brick_;
  Clock& clock_;
  NxtDriveConfig config_;
  OutputState left_;
  OutputState right_;
  Pose2 pose_;
  bool moving_ = false;
  bool last_stalled_ = false;
  std::int32_t left_start_ = 0;
  std::int32_t right_start_ = 0;
  std::uint32_t left_limit_ = 0;
  std::uint32_t right_limit_ = 0;
  TimePoint last_progress_;
};

}  // namespace nxtmap::nxt
