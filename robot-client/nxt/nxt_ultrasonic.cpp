#include "robot-client/nxt/nxt_ultrasonic.h"

#include "common/units.h"
#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {

Status ValidateNxtUltrasonicConfig(const NxtUltrasonicConfig& c) {
  if (c.port >= kInputPortCount) return InvalidArgument("port must be 0-3 (sensor ports 1-4)");
  if (c.max_polls < 1) return InvalidArgument("max_polls must be >= 1");
  if (c.poll_delay < Duration::zero()) return InvalidArgument("poll_delay must be >= 0");
  if (c.settle_after_mode < Duration::zero()) return InvalidArgument("settle_after_mode must be >= 0");
  if (c.ping_delay < Duration::zero()) return InvalidArgument("ping_delay must be >= 0");
  return Status::Ok();
}

Result<std::unique_ptr<NxtUltrasonic>> NxtUltrasonic::Create(NxtBrick& brick, Clock& clock,
                                                             NxtUltrasonicConfig config) {
  if (Status valid = ValidateNxtUltrasonicConfig(config); !valid.ok()) {
    return InvalidArgument("NXT ultrasonic config: " + valid.error().message);
  }
  std::unique_ptr<NxtUltrasonic> sensor(new NxtUltrasonic(brick, clock, config));
  auto mode = brick.SetInputMode({config.port, kSensorLowSpeed9V, kSensorModeRaw},
                                 ReplyMode::kWanted);
  if (!mode) return mode.error();
  clock.SleepFor(config.settle_after_mode);
  if (config.single_shot) {
    auto shot_mode = sensor->Query(
        {kUltrasonicAddress, kUltrasonicCommandRegister, kUltrasonicCommandSingleShot}, 0);
    if (!shot_mode) return shot_mode.error();
  }
  return sensor;
}

NxtUltrasonic::NxtUltrasonic(NxtBrick& brick, Clock& clock, NxtUltrasonicConfig config)
    : brick_(brick), clock_(clock), config_(config) {}

std::string NxtUltrasonic::Where() const {
  return "ultrasonic sensor on port " + std::to_string(config_.port + 1);
}

Result<std::vector<std::uint8_t>> NxtUltrasonic::Query(std::vector<std::uint8_t> tx,
                                                       std::uint8_t rx_length) {
  // A channel that is busy or not ready yet (0xE0) is tried again after poll_delay.
  const LsWriteRequest request{config_.port, std::move(tx), rx_length};
  for (int tries = 1;; ++tries) {
    auto started = brick_.LsWrite(request);
    if (!started) return MakeError(started.error().code, Where() + ": " + started.error().message);
    if (*started) break;
    if (tries >= config_.max_polls) {
      return MakeError(ErrorCode::kDevice, Where() + ": " +
                                               StatusError(kLsWrite, kStatusChannelBusy).message +
                                               " after " + std::to_string(tries) + " tries");
    }
    clock_.SleepFor(config_.poll_delay);
  }
  // nxt-python _i2c_query: LSGETSTATUS until bytesReady >= rx_length, 0x20 meaning
  // "retry"; then LSREAD (always, to clear the buffer), which may itself still be pending.
  // A write with nothing to read back waits only for the transaction to finish.
  int polls = 0;
  for (;;) {
    if (polls++ >= config_.max_polls) {
      return MakeError(ErrorCode::kTimeout, Where() + ": no data after " +
                                                std::to_string(config_.max_polls) +
                                                " LSGETSTATUS polls");
    }
    clock_.SleepFor(config_.poll_delay);
    auto status = brick_.LsGetStatus(config_.port);
    if (!status) return MakeError(status.error().code, Where() + ": " + status.error().message);
    if (!status->has_value()) continue;  // pending
    if (rx_length == 0) return std::vector<std::uint8_t>{};
    if (**status >= rx_length) break;
  }
  for (;;) {
    auto data = brick_.LsRead(config_.port);
    if (!data) return MakeError(data.error().code, Where() + ": " + data.error().message);
    if (data->has_value()) return std::move(**data);
    if (polls++ >= config_.max_polls) {
      return MakeError(ErrorCode::kTimeout, Where() + ": LSREAD still pending after " +
                                                std::to_string(config_.max_polls) + " polls");
    }
    clock_.SleepFor(config_.poll_delay);
  }
}

Result<std::uint8_t> NxtUltrasonic::ReadCentimetres() {
  if (config_.single_shot) {
    auto shot = Query(
        {kUltrasonicAddress, kUltrasonicCommandRegister, kUltrasonicCommandSingleShot}, 0);
    if (!shot) return shot.error();
    clock_.SleepFor(config_.ping_delay);
  }
  auto data = Query({kUltrasonicAddress, kUltrasonicMeasurementRegister}, 1);
  if (!data) return data.error();
  if (data->empty()) {
    return MakeError(ErrorCode::kProtocol, Where() + ": LSREAD returned no measurement byte");
  }
  // nxt-python returns the last `size` bytes of what was read.
  return data->back();
}

Result<std::optional<double>> NxtUltrasonic::Ping() {
  auto cm = ReadCentimetres();
  if (!cm) return cm.error();
  if (*cm == kUltrasonicNoEcho) return std::optional<double>{};
  return std::optional<double>{*cm * units::kMetresPerCentimetre};
}

}  // namespace nxtmap::nxt
