#pragma once
// One NXT motor as the virtual brick models it: SETOUTPUTSTATE sets power, mode,
// regulation, run state and tacho limit; the wheel then turns at a speed proportional to
// the power (the firmware's speed regulation holds it under load) until the tacho limit,
// counted from the command, is reached, when the run state goes IDLE and the reported
// power 0 (as in docs/nxt.md §1.6's GETOUTPUTSTATE example). The three counters follow the
// wheel (docs/nxt.md §1.4): TachoCount is never reset by a direct command, BlockTachoCount and
// RotationCount by RESETMOTORPOSITION. No inertia: the motor starts and stops at once,
// and brake and coast both stop it (the body is small and slow).

#include <cstdint>

#include "robot-client/nxt/replies.h"
#include "robot-client/nxt/requests.h"

namespace nxtmap::nxt {

struct VirtualMotorOptions {
  // Wheel speed at power 100. The NXT motor turns about 170 rpm unloaded on 9 V and
  // about 120 rpm carrying a small robot: 720 deg/s.
  double max_speed_deg_per_s = 720.0;
};

class VirtualMotor {
 public:
  explicit VirtualMotor(VirtualMotorOptions options = {}) : options_(options) {}

  // A SETOUTPUTSTATE for this motor (its port already resolved); power is clamped to
  // [-100, 100] as the firmware does.
  void Apply(const SetOutputStateRequest& request);
  // The signed degrees the wheel would turn in `dt_s` seconds, stopping at the limit.
  double PlannedDegrees(double dt_s) const;
  // The wheel turned `degrees` (at most the planned amount; less when the robot is
  // blocked). Reaching the tacho limit ends the run.
  void Advance(double degrees);
  void ResetPosition(bool relative);
  bool turning() const;
  OutputState State(std::uint8_t port) const;

 private:
  VirtualMotorOptions options_;
  SetOutputStateRequest command_;
  double position_deg_ = 0.0;       // the wheel's angle since power-on
  double block_zero_deg_ = 0.0;     // BlockTachoCount = position - this
  double rotation_zero_deg_ = 0.0;  // RotationCount = position - this
  double run_start_deg_ = 0.0;      // where the current command started (for its limit)
};

}  // namespace nxtmap::nxt
