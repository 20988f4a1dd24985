#include "robot-client/virtual_nxt/virtual_motor.h"

#include <algorithm>
#include <cmath>

#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

constexpr int kMaxPower = 100;

std::int32_t Count(double degrees) { return static_cast<std::int32_t>(std::lround(degrees)); }

}  // namespace

void VirtualMotor::Apply(const SetOutputStateRequest& request) {
  command_ = request;
  command_.power = static_cast<std::int8_t>(std::clamp<int>(request.power, -kMaxPower, kMaxPower));
  run_start_deg_ = position_deg_;
}

bool VirtualMotor::turning() const {
  return (command_.mode & kModeMotorOn) != 0 && command_.run_state != kRunStateIdle &&
         command_.power != 0;
}

double VirtualMotor::PlannedDegrees(double dt_s) const {
  if (!turning()) return 0.0;
  double degrees = command_.power / static_cast<double>(kMaxPower) *
                   options_.max_speed_deg_per_s * dt_s;
  if (command_.tacho_limit > 0) {
    const double left = static_cast<double>(command_.tacho_limit) -
                        std::abs(position_deg_ - run_start_deg_);
    degrees = std::copysign(std::min(std::abs(degrees), std::max(left, 0.0)), degrees);
  }
  return degrees;
}

void VirtualMotor::Advance(double degrees) {
  position_deg_ += degrees;
  if (command_.tacho_limit > 0 && turning() &&
      std::abs(position_deg_ - run_start_deg_) >= static_cast<double>(command_.tacho_limit) - 1e-9) {
    command_.run_state = kRunStateIdle;
    command_.power = 0;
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
  s.run_state = command_.run_state;
  s.tacho_limit = command_.tacho_limit;
  s.tacho_count = Count(position_deg_);
  s.block_tacho_count = Count(position_deg_ - block_zero_deg_);
  s.rotation_count = Count(position_deg_ - rotation_zero_deg_);
  return s;
}

}  // namespace nxtmap::nxt
