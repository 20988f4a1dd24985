#pragma once
// One NXT motor as strict as the stock firmware (docs/nxt.md §1.4, after d_output.c and
// c_output.c), so that a driver which is exact here is exact on a real brick:
// - The tacho-limit goal is cumulative (dOutputSetTachoLimit): each SETOUTPUTSTATE with a
//   non-zero limit adds the limit to the previous goal in the direction of its power;
//   only a run-forever command (limit 0) at non-zero power drags the goal along with the
//   wheel. So the unreached rest of a move cut short (braked, pre-empted) or the overshoot
//   of one that coasted past its goal is carried into the next limited command.
//   RESETMOTORPOSITION does not touch the goal.
// - At the limit the run state goes IDLE and the motor coasts whatever BRAKE said: the
//   wheel rolls on, slowing down (kCoastTimeConstantS).
// - A braking command (MOTORON with BRAKE or REGULATED, power 0, run state RUNNING) stops
//   the wheel within a degree or two (kBrakeStopTimeS). A powered command turns the wheel
//   at power/100 x max_speed_deg_per_s at once: the firmware's speed regulation holds it.
// - GETOUTPUTSTATE echoes the IOMap: the commanded power, mode, regulation, turn ratio and
//   limit, the run state (IDLE once the limit is reached) and the three counters.
// The body steps the motor with PlannedDegrees(dt) then Advance(what the body allowed).

#include <cstdint>

#include "robot-client/nxt/replies.h"
#include "robot-client/nxt/requests.h"

namespace nxtmap::nxt {

// A coasting NXT wheel loses its speed exponentially with this time constant (friction of
// the gears and the robot's rolling resistance): from 360 deg/s it rolls on about
// 360 x 0.1 = 36 degrees, the several degrees at speed docs/nxt.md §1.4 warns of.
inline constexpr double kCoastTimeConstantS = 0.1;
// A braked wheel decelerates uniformly from max_speed_deg_per_s to rest in this time (the
// shorted windings plus the regulator holding speed 0): 1.8 degrees from 720 deg/s, under
// half a degree from 360 deg/s, 5 ms at most.
inline constexpr double kBrakeStopTimeS = 0.005;
// A coasting wheel slower than this has stopped (it would roll on under 0.1 degree).
inline constexpr double kRestSpeedDegPerS = 1.0;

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
  // The signed degrees the wheel would turn in the next `dt_s` seconds (running, coasting
  // past the limit, braking). Remembered for the Advance() that follows.
  double PlannedDegrees(double dt_s) const;
  // The wheel turned `degrees`: the planned amount, or less when the body was blocked,
  // which stalls the wheel (a coasting or braking wheel stops there). Without a plan
  // before it, the wheel is simply moved by `degrees`.
  void Advance(double degrees);
  void ResetPosition(bool relative);
  // True while the wheel is driven or still rolling.
  bool turning() const;
  OutputState State(std::uint8_t port) const;

  // For tests: the wheel's speed and the firmware's goal (MotorTachoCountToRun), degrees.
  double speed_deg_per_s() const { return speed_deg_per_s_; }
  double goal_deg() const { return goal_deg_; }

 private:
  struct Plan {
    bool valid = false;
    double degrees = 0.0;
    double end_speed_deg_per_s = 0.0;
  };
  bool Powered() const;
  double PoweredSpeed() const;  // the regulated speed of the commanded power
  bool Braking() const;
  bool Limited() const { return !run_forever_ && Powered(); }
  // Degrees to the goal in the direction of power (<= 0: reached).
  double DegreesToGoal() const;
  // The firmware's per-millisecond bookkeeping after the wheel moved: the limit check and
  // the run-forever drag.
  void FollowWheel();

  VirtualMotorOptions options_;
  SetOutputStateRequest command_;
  std::uint8_t run_state_ = 0;      // the IOMap's RunState
  double position_deg_ = 0.0;       // the wheel's angle since power-on (TachoCount)
  double block_zero_deg_ = 0.0;     // BlockTachoCount = position - this
  double rotation_zero_deg_ = 0.0;  // RotationCount = position - this
  double goal_deg_ = 0.0;           // MotorTachoCountToRun, in TachoCount degrees
  bool run_forever_ = true;
  double speed_deg_per_s_ = 0.0;
  mutable Plan plan_;
};

}  // namespace nxtmap::nxt
