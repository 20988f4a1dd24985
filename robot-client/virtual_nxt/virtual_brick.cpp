#include "robot-client/virtual_nxt/virtual_brick.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "common/units.h"
#include "robot-client/nxt/nxt_ultrasonic.h"
#include "robot-client/nxt/requests.h"

namespace nxtmap::nxt {
namespace {

// The world advances in steps of at most this, and the body in chords of at most 5 mm
// and 1 degree (sim_robot.h asks for small steps).
constexpr Duration kWorldStep = std::chrono::milliseconds(5);
constexpr double kMaxChordM = 0.005;
constexpr double kMaxChordRad = DegToRad(1.0);
constexpr double kDegreesPerTurn = 360.0;
constexpr std::size_t kPlayToneParams = 4;
constexpr int kMaxEchoCm = 254;

// The reply for `opcode` carrying `status`, padded with zeros to the opcode's full reply
// length as the firmware pads it (docs/nxt.md §1.2).
std::vector<std::uint8_t> StatusOnlyReply(std::uint8_t opcode, std::uint8_t status) {
  switch (opcode) {
    case kGetOutputState: return EncodeGetOutputStateReply(status, {});
    case kGetInputValues: return EncodeGetInputValuesReply(status, {});
    case kGetBatteryLevel: return EncodeGetBatteryLevelReply(status, 0);
    case kKeepAlive: return EncodeKeepAliveReply(status, 0);
    case kLsGetStatus: return EncodeLsGetStatusReply(status, 0);
    case kLsRead: return EncodeLsReadReply(status, {});
    case kGetCurrentProgramName: return EncodeGetCurrentProgramNameReply(status, "");
    case kGetFirmwareVersion: return EncodeGetFirmwareVersionReply(status, {});
    case kGetDeviceInfo: return EncodeGetDeviceInfoReply(status, {});
    default: return EncodeStatusReply(opcode, status);
  }
}

bool IsProbability(double p) { return p >= 0.0 && p <= 1.0; }  // NaN is not

}  // namespace

Status ValidateVirtualBrickOptions(const VirtualBrickOptions& o) {
  if (o.left_port >= kOutputPortCount || o.right_port >= kOutputPortCount) {
    return InvalidArgument("left_port and right_port must be 0 (A), 1 (B) or 2 (C)");
  }
  if (o.left_port == o.right_port) return InvalidArgument("left_port and right_port must differ");
  if (!(o.wheel_diameter_m > 0.0)) return InvalidArgument("wheel_diameter_m must be > 0");
  if (!(o.track_width_m > 0.0)) return InvalidArgument("track_width_m must be > 0");
  if (!(o.motor.max_speed_deg_per_s > 0.0)) return InvalidArgument("motor.max_speed_deg_per_s must be > 0");
  if (o.sonar_port >= kInputPortCount) return InvalidArgument("sonar_port must be 0-3 (sensor ports 1-4)");
  if (o.telegram_duration < Duration::zero()) return InvalidArgument("telegram_duration must be >= 0");
  if (o.reply_penalty < Duration::zero()) return InvalidArgument("reply_penalty must be >= 0");
  if (!IsProbability(o.i2c_error_rate)) return InvalidArgument("i2c_error_rate must be in [0, 1]");
  if (!IsProbability(o.i2c_pending_rate)) return InvalidArgument("i2c_pending_rate must be in [0, 1]");
  if (o.name.size() >= kBrickNameBytes) return InvalidArgument("name must be at most 14 characters");
  return Status::Ok();
}

VirtualBrick::VirtualBrick(sim::SimRobot& robot, Clock& clock, Rng& rng,
                           VirtualBrickOptions options)
    : robot_(robot), clock_(clock), rng_(rng), options_(std::move(options)) {
  const Status valid = ValidateVirtualBrickOptions(options_);
  NXTMAP_CHECK(valid.ok(), valid.ok() ? "" : valid.error().message.c_str());
  motors_.fill(VirtualMotor(options_.motor));
  ultrasonic_ = std::make_unique<VirtualUltrasonic>([this] { return MeasureCm(); },
                                                    options_.ultrasonic);
  for (std::uint8_t p = 0; p < kInputPortCount; ++p) {
    inputs_.emplace_back(p, p == options_.sonar_port ? ultrasonic_.get() : nullptr);
  }
  world_time_ = clock_.Now();
}

std::optional<std::vector<std::uint8_t>> VirtualBrick::Handle(
    std::span<const std::uint8_t> telegram) {
  std::lock_guard lock(mutex_);
  if (telegram.size() < 2) return std::nullopt;
  const std::uint8_t type = telegram[0];
  const std::uint8_t opcode = telegram[1];
  const std::uint8_t kind = type & static_cast<std::uint8_t>(~kNoReplyBit);
  // A reply telegram is only acted on for MESSAGEREAD (docs/nxt.md §1.2): never here.
  if (kind != kDirectCommand && kind != kSystemCommand) return std::nullopt;
  ++request_counts_[opcode];
  if (silent_) return std::nullopt;
  clock_.SleepFor(options_.telegram_duration);
  AdvanceTo(clock_.Now());

  std::vector<std::uint8_t> reply;
  auto injected = injected_.find(opcode);
  if (injected != injected_.end() && injected->second.remaining > 0) {
    --injected->second.remaining;
    reply = StatusOnlyReply(opcode, injected->second.status);
  } else {
    reply = Dispatch(opcode, telegram.subspan(2), kind == kSystemCommand);
  }
  if (!WantsReply(type)) return std::nullopt;
  // docs/nxt.md §1.8: the Bluecore takes about 30 ms to switch from receiving to sending.
  clock_.SleepFor(options_.reply_penalty);
  return reply;
}

std::vector<std::uint8_t> VirtualBrick::Dispatch(std::uint8_t opcode,
                                                 std::span<const std::uint8_t> params,
                                                 bool system) {
  const TimePoint now = clock_.Now();
  const auto insane = [&] { return StatusOnlyReply(opcode, kStatusInsanePacket); };
  const auto illegal = [&] { return StatusOnlyReply(opcode, kStatusOutOfRange); };
  if (system) {
    switch (opcode) {
      case kGetFirmwareVersion:
        return EncodeGetFirmwareVersionReply(kStatusSuccess, options_.firmware);
      case kGetDeviceInfo:
        return EncodeGetDeviceInfoReply(
            kStatusSuccess, DeviceInfo{options_.name, options_.bluetooth_address, 0,
                                       options_.free_flash_bytes});
      default: return EncodeStatusReply(opcode, kStatusUnknownCommand);
    }
  }
  switch (opcode) {
    case kSetOutputState: {
      auto r = DecodeSetOutputState(params);
      if (!r) return insane();
      if (r->port != kOutputPortAll && r->port >= kOutputPortCount) return illegal();
      for (std::uint8_t p = 0; p < kOutputPortCount; ++p) {
        if (r->port != kOutputPortAll && r->port != p) continue;
        motors_[p].Apply(*r);
        // sim_robot.h: a motion is what the motors do between two motor commands.
        if (p == options_.left_port || p == options_.right_port) new_motion_ = true;
      }
      return EncodeStatusReply(opcode, kStatusSuccess);
    }
    case kGetOutputState: {
      auto port = DecodePortRequest(params);
      if (!port) return insane();
      if (*port >= kOutputPortCount) return illegal();
      return EncodeGetOutputStateReply(kStatusSuccess, motors_[*port].State(*port));
    }
    case kResetMotorPosition: {
      auto r = DecodeResetMotorPosition(params);
      if (!r) return insane();
      if (r->port >= kOutputPortCount) return illegal();
      motors_[r->port].ResetPosition(r->relative);
      return EncodeStatusReply(opcode, kStatusSuccess);
    }
    case kSetInputMode: {
      auto r = DecodeSetInputMode(params);
      if (!r) return insane();
      if (r->port >= kInputPortCount) return illegal();
      inputs_[r->port].SetMode(r->type, r->mode, now);
      return EncodeStatusReply(opcode, kStatusSuccess);
    }
    case kGetInputValues: {
      auto port = DecodePortRequest(params);
      if (!port) return insane();
      if (*port >= kInputPortCount) return illegal();
      return EncodeGetInputValuesReply(kStatusSuccess, inputs_[*port].Values(now));
    }
    case kLsWrite: {
      auto r = DecodeLsWrite(params);
      if (!r) return insane();
      if (r->port >= kInputPortCount) return illegal();
      const std::uint8_t status = inputs_[r->port].LsWrite(*r, now, DrawI2cFault(opcode));
      return EncodeStatusReply(opcode, status);
    }
    case kLsGetStatus: {
      auto port = DecodePortRequest(params);
      if (!port) return insane();
      if (*port >= kInputPortCount) return illegal();
      const auto answer = inputs_[*port].LsGetStatus(now, DrawI2cFault(opcode));
      return EncodeLsGetStatusReply(answer.status, answer.bytes_ready);
    }
    case kLsRead: {
      auto port = DecodePortRequest(params);
      if (!port) return insane();
      if (*port >= kInputPortCount) return illegal();
      const auto answer = inputs_[*port].LsRead(now, DrawI2cFault(opcode));
      return EncodeLsReadReply(answer.status, answer.data);
    }
    case kGetBatteryLevel:
      if (!params.empty()) return insane();
      return EncodeGetBatteryLevelReply(kStatusSuccess, options_.battery_millivolts);
    case kKeepAlive:
      if (!params.empty()) return insane();
      return EncodeKeepAliveReply(kStatusSuccess, options_.sleep_timeout_ms);
    case kPlayTone:
      if (params.size() != kPlayToneParams) return insane();
      return EncodeStatusReply(opcode, kStatusSuccess);
    case kStopSoundPlayback:
      return EncodeStatusReply(opcode, kStatusSuccess);
    case kGetCurrentProgramName:
      return EncodeGetCurrentProgramNameReply(kStatusNoActiveProgram, "");
    default:
      // docs/nxt.md §1.2: an unknown direct opcode is answered 0xBE with no payload.
      return EncodeStatusReply(opcode, kStatusUnknownCommand);
  }
}

void VirtualBrick::AdvanceTo(TimePoint now) {
  while (world_time_ < now) {
    const bool any_turning = std::any_of(motors_.begin(), motors_.end(),
                                         [](const VirtualMotor& m) { return m.turning(); });
    if (!any_turning) {
      world_time_ = now;
      break;
    }
    const Duration dt = std::min(kWorldStep, now - world_time_);
    StepWorld(ToSeconds(dt));
    world_time_ += dt;
  }
}

void VirtualBrick::StepWorld(double dt_s) {
  std::array<double, kOutputPortCount> degrees{};
  for (std::size_t p = 0; p < motors_.size(); ++p) degrees[p] = motors_[p].PlannedDegrees(dt_s);
  const double metres_per_degree = kPi * options_.wheel_diameter_m / kDegreesPerTurn;
  const double left_m = degrees[options_.left_port] * metres_per_degree;
  const double right_m = degrees[options_.right_port] * metres_per_degree;
  if (left_m != 0.0 || right_m != 0.0) {
    if (new_motion_) {
      robot_.BeginMotion();
      new_motion_ = false;
    }
    // The wheels' motion as a body motion (differential drive), in short chords; at a
    // contact the wheels stall where the body stopped.
    const sim::BodyMotion step{0.5 * (left_m + right_m),
                               (right_m - left_m) / options_.track_width_m};
    const int chords = std::max(
        1, static_cast<int>(std::ceil(std::max(std::abs(step.forward_m) / kMaxChordM,
                                               std::abs(step.turn_rad) / kMaxChordRad))));
    const sim::BodyMotion chord{step.forward_m / chords, step.turn_rad / chords};
    double fraction = 1.0;
    for (int k = 0; k < chords; ++k) {
      const double done = robot_.Move(chord);
      if (done < 1.0) {
        fraction = (k + done) / chords;
        break;
      }
    }
    degrees[options_.left_port] *= fraction;
    degrees[options_.right_port] *= fraction;
  }
  for (std::size_t p = 0; p < motors_.size(); ++p) motors_[p].Advance(degrees[p]);
}

std::vector<std::uint8_t> VirtualBrick::MeasureCm() {
  const Pose2 sensor = Compose(robot_.true_pose(), options_.sonar_mount);
  std::vector<std::uint8_t> echoes;
  for (double range_m : sim::SimulateEchoes(robot_.surfaces(), sensor, options_.sonar, rng_)) {
    const long cm = std::lround(range_m * units::kCentimetresPerMetre);
    const auto byte = static_cast<std::uint8_t>(std::clamp<long>(cm, 0, kMaxEchoCm));
    if (!echoes.empty() && byte <= echoes.back()) continue;  // whole cm: one echo
    echoes.push_back(byte);
  }
  return echoes;
}

// Nothing is drawn at a rate of 0, so the sonar's draws are those of a brick without faults.
I2cFault VirtualBrick::DrawI2cFault(std::uint8_t opcode) {
  const auto draw = [this](double p) { return p > 0.0 && rng_.Bernoulli(p); };
  if (draw(options_.i2c_error_rate)) return I2cFault::kError;
  if (opcode != kLsWrite && draw(options_.i2c_pending_rate)) return I2cFault::kPending;
  return I2cFault::kNone;
}

void VirtualBrick::InjectStatus(std::uint8_t opcode, std::uint8_t status, int count) {
  std::lock_guard lock(mutex_);
  injected_[opcode] = {status, count};
}

void VirtualBrick::SetSilent(bool silent) {
  std::lock_guard lock(mutex_);
  silent_ = silent;
}

int VirtualBrick::RequestCount(std::uint8_t opcode) const {
  std::lock_guard lock(mutex_);
  auto it = request_counts_.find(opcode);
  return it == request_counts_.end() ? 0 : it->second;
}

Pose2 VirtualBrick::TruePose() const {
  std::lock_guard lock(mutex_);
  return robot_.true_pose();
}

OutputState VirtualBrick::MotorState(std::uint8_t port) const {
  std::lock_guard lock(mutex_);
  NXTMAP_CHECK(port < kOutputPortCount, "MotorState: port must be 0-2");
  return motors_[port].State(port);
}

bool VirtualBrick::in_contact() const {
  std::lock_guard lock(mutex_);
  return robot_.in_contact();
}

}  // namespace nxtmap::nxt
