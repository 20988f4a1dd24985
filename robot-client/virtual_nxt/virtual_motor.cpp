#include "robot-client/virtual_nxt/virtual_motor.h"

#include <algorithm>
#include <cmath>

#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

constexpr int kMaxPower = 100;
constexpr double kEpsilonDeg = 1e-9;

std::int32_t Count(double degrees) { return static_cast<std::int32_t>(std::lround(degrees)); }

struct Motion {
  double degrees = 0.0;
  double end_speed_deg_per_s = 0.0;
};

// A coasting wheel over `dt_s`: v(t) = v0 exp(-t / tau).
Motion Coast(double speed_deg_per_s, double dt_s) {
  const double decay = std::exp(-dt_s / kCoastTimeConstantS);
  Motion m{speed_deg_per_s * kCoastTimeConstantS * (1.0 - decay), speed_deg_per_s * decay};
  if (std::abs(m.end_speed_deg_per_s) < kRestSpeedDegPerS) m.end_speed_deg_per_s = 0.0;
  return m;
}

// A braked wheel over `dt_s`: uniform deceleration `decel` until it rests.
Motion Brake(double speed_deg_per_s, double decel_deg_per_s2, double dt_s) {
  const double stop_s = std::abs(speed_deg_per_s) / decel_deg_per_s2;
  if (dt_s >= stop_s) return {0.5 * speed_deg_per_s * stop_s, 0.0};
  const double slowed = std::copysign(decel_deg_per_s2 * dt_s, speed_deg_per_s);
  Motion m{(speed_deg_per_s - 0.5 * slowed) * dt_s, speed_deg_per_s - slowed};
  if (std::abs(m.end_speed_deg_per_s) < kRestSpeedDegPerS) m.end_speed_deg_per_s = 0.0;
  return m;
}

// A powered wheel at `speed_deg_per_s` over `dt_s` that reaches its goal after
// `to_goal_deg` (unbounded when negative) and coasts from there (docs/nxt.md §1.4).
Motion Run(double speed_deg_per_s, double to_goal_deg, double dt_s) {
  const double free_deg = std::abs(speed_deg_per_s) * dt_s;
  if (to_goal_deg < 0.0 || free_deg < to_goal_deg) return {speed_deg_per_s * dt_s, speed_deg_per_s};
  const double hit_s = to_goal_deg / std::abs(speed_deg_per_s);
  const Motion after = Coast(speed_deg_per_s, dt_s - hit_s);
  return {std::copysign(to_goal_deg, speed_deg_per_s) + after.degrees, after.end_speed_deg_per_s};
}

}  // namespace

void VirtualMotor::Apply(const SetOutputStateRequest& request) {
  command_ = request;
  command_.power = static_cast<std::int8_t>(std::clamp<int>(request.power, -kMaxPower, kMaxPower));
  // c_output.c: without MOTORON the firmware sets the motor IDLE; otherwise the IOMap
  // takes the commanded run state.
  run_state_ = (command_.mode & kModeMotorOn) != 0 ? command_.run_state : kRunStateIdle;
  // dOutputSetTachoLimit: 0 runs forever; any other limit is added to the old goal in the
  // direction of the power. At power 0 the firmware looks at its target speed, which a
  // braking command or the idle control has brought to 0, so it subtracts.
  if (command_.tacho_limit == 0) {
    run_forever_ = true;
  } else {
    run_forever_ = false;
    const double limit = static_cast<double>(command_.tacho_limit);
    goal_deg_ += command_.power > 0 ? limit : -limit;
  }
  plan_ = {};
  FollowWheel();
}

bool VirtualMotor::Powered() const {
  return (command_.mode & kModeMotorOn) != 0 && run_state_ != kRunStateIdle && command_.power != 0;
}

bool VirtualMotor::Braking() const {
  return (command_.mode & kModeMotorOn) != 0 && run_state_ != kRunStateIdle &&
         command_.power == 0 && (command_.mode & (kModeBrake | kModeRegulated)) != 0;
}

double VirtualMotor::PoweredSpeed() const {
  return command_.power / static_cast<double>(kMaxPower) * options_.max_speed_deg_per_s;
}

bool VirtualMotor::turning() const { return Powered() || speed_deg_per_s_ != 0.0; }

double VirtualMotor::DegreesToGoal() const {
  return command_.power > 0 ? goal_deg_ - position_deg_ : position_deg_ - goal_deg_;
}

double VirtualMotor::PlannedDegrees(double dt_s) const {
  Motion m;
  if (Powered()) {
    m = Run(PoweredSpeed(), Limited() ? std::max(DegreesToGoal(), 0.0) : -1.0, dt_s);
  } else if (Braking()) {
    m = Brake(speed_deg_per_s_, options_.max_speed_deg_per_s / kBrakeStopTimeS, dt_s);
  } else {
    m = Coast(speed_deg_per_s_, dt_s);
  }
  plan_ = {true, m.degrees, m.end_speed_deg_per_s};
  return m.degrees;
}

void VirtualMotor::Advance(double degrees) {
  position_deg_ += degrees;
  if (plan_.valid) {
    const bool blocked = std::abs(degrees) < std::abs(plan_.degrees) - kEpsilonDeg;
    speed_deg_per_s_ = blocked ? 0.0 : plan_.end_speed_deg_per_s;
    plan_ = {};
  }
  FollowWheel();
}

void VirtualMotor::FollowWheel() {
  // dOutputTachoLimitControl: a limited run that reached its goal goes IDLE (and the idle
  // control coasts it); a run-forever command at non-zero speed drags the goal along.
  if (Limited() && DegreesToGoal() <= kEpsilonDeg) {
    run_state_ = kRunStateIdle;
  } else if (run_forever_ && Powered()) {
    goal_deg_ = position_deg_;
  }
  if (Powered()) {
    speed_deg_per_s_ = PoweredSpeed();
  }
}

void VirtualMotor::ResetPosition(bool relative) {
  if (relative) {
    block_zero_deg_ = position_deg_;
  } else {
    rotation_zero_deg_ = position_deg_;
  }
}

OutputState VirtualMotor::State(std::uint8_t port) const {
  OutputState s;
  s.port = port;
  s.power = command_.power;
  s.mode = command_.mode;
  s.regulation_mode = command_.regulation_mode;
  s.turn_ratio = command_.turn_ratio;
  s.run_state = run_state_;
  s.tacho_limit = command_.tacho_limit;
  s.tacho_count = Count(position_deg_);
  s.block_tacho_count = Count(position_deg_ - block_zero_deg_);
  s.rotation_count = Count(position_deg_ - rotation_zero_deg_);
  return s;
}

}  // namespace nxtmap::nxt
