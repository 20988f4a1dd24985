#include "robot-client/nxt/nxt_ultrasonic.h"

#include "common/units.h"
#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {


// An I2C failure (an error status, kDevice), a garbled reply or a link timeout may pass;
// a link that went away or failed does not come back for a retry.
bool Retryable(const Error& e) {
  return e.code == ErrorCode::kDevice || e.code == ErrorCode::kTimeout ||
         e.code == ErrorCode::kProtocol;
}

Error StillPending(std::uint8_t opcode, int polls) {
  return MakeError(ErrorCode::kDevice, "NXT " + OpcodeName(opcode) + " still pending (status " +
                                           HexByte(kStatusPending) + ") after " +
                                           std::to_string(polls) + " polls");
}

// The channel is idle but holds fewer bytes than asked for: a no-reply LSWRITE that was
// refused (0xE0 unseen) or lost.
Error ShortRead(std::uint8_t opcode, std::size_t got, std::uint8_t wanted) {
  return MakeError(ErrorCode::kDevice, "NXT " + OpcodeName(opcode) + " has " +
                                           std::to_string(got) + " of " +
                                           std::to_string(wanted) +
                                           " bytes (the LSWRITE did not start)");
}

}  // namespace

Status ValidateNxtUltrasonicConfig(const NxtUltrasonicConfig& c) {
  if (c.port >= kInputPortCount) return InvalidArgument("port must be 0-3 (sensor ports 1-4)");
  if (c.max_polls < 1) return InvalidArgument("max_polls must be >= 1");
  if (c.max_tries < 1) return InvalidArgument("max_tries must be >= 1");
  if (c.poll_delay < Duration::zero()) return InvalidArgument("poll_delay must be >= 0");
  if (c.read_delay < Duration::zero()) return InvalidArgument("read_delay must be >= 0");
  if (c.retry_delay < Duration::zero()) return InvalidArgument("retry_delay must be >= 0");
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
  const LsWriteRequest request{config_.port, std::move(tx), rx_length};
  Error last;
  for (int attempt = 1; attempt <= config_.max_tries; ++attempt) {
    if (attempt > 1) {
      ++retries_;
      clock_.SleepFor(config_.retry_delay);
    }
    // The first LSWRITE of a read goes without a reply: the read shows whether it
    // started, as long as no byte of an earlier transaction can be left in the buffer. A
    // retry, a query after a failed one, or a write with nothing to read back asks for
    // the LSWRITE's status.
    auto data = Try(request, attempt > 1 || rx_length == 0 || !buffer_empty_);
    buffer_empty_ = data.ok();
    if (data) return data;
    last = data.error();
    if (!Retryable(last)) return MakeError(last.code, Where() + ": " + last.message);
    // A failed try ends with an LSREAD too, so no byte it left is read as the next one's.
    if (Status drained = Drain(); !drained) {
      return MakeError(drained.error().code, Where() + ": " + drained.error().message);
    }
  }
  ++failed_queries_;
  return MakeError(last.code, Where() + ": " + std::to_string(config_.max_tries) +
                                  " tries failed, the last: " + last.message);
}

Result<std::vector<std::uint8_t>> NxtUltrasonic::Try(const LsWriteRequest& request,
                                                     bool confirm) {
  if (confirm) {
    auto started = brick_.LsWrite(request);
    if (!started) return started.error();
    if (!*started) return StatusError(kLsWrite, kStatusChannelBusy);
  } else if (Status sent = brick_.LsWriteNoReply(request); !sent) {
    return sent.error();
  }
  clock_.SleepFor(config_.read_delay);
  int polls = 0;
  // nxt-python _i2c_query: LSGETSTATUS until bytesReady >= rx_length, 0x20 meaning retry.
  while (config_.poll_status) {
    auto ready = brick_.LsGetStatus(config_.port);
    if (!ready) return ready.error();
    if (ready->has_value()) {
      if (**ready < request.rx_length) return ShortRead(kLsGetStatus, **ready, request.rx_length);
      break;
    }
    if (++polls >= config_.max_polls) return StillPending(kLsGetStatus, polls);
    clock_.SleepFor(config_.poll_delay);
  }
  // LSREAD answers 0x20 while the transfer runs (docs/nxt.md §1.4) and empties the buffer.
  for (;;) {
    auto data = brick_.LsRead(config_.port);
    if (!data) return data.error();
    if (data->has_value()) {
      if ((*data)->size() < request.rx_length) {
        return ShortRead(kLsRead, (*data)->size(), request.rx_length);
      }
      return std::move(**data);
    }
    if (++polls >= config_.max_polls) return StillPending(kLsRead, polls);
    clock_.SleepFor(config_.poll_delay);
  }
}

// Empties what a failed try left in the brick's buffer (nxt-python ends every query with
// an LSREAD). Its status is that of the failure already seen; only the link's errors count.
Status NxtUltrasonic::Drain() {
  auto data = brick_.LsRead(config_.port);
  if (data) return Status::Ok();
  const ErrorCode code = data.error().code;
  if (code == ErrorCode::kDevice || code == ErrorCode::kProtocol) return Status::Ok();
  return data.error();
}

robot::Echoes EchoesFromMeasurementBytes(const std::vector<std::uint8_t>& cm) {
  robot::Echoes echoes;
  for (std::size_t i = 0; i < cm.size(); ++i) {
    if (cm[i] == kUltrasonicNoEcho || (i > 0 && cm[i] <= cm[i - 1])) break;
    echoes.push_back(cm[i] * units::kMetresPerCentimetre);
  }
  return echoes;
}

Result<std::vector<std::uint8_t>> NxtUltrasonic::ReadMeasurementBytes() {
  std::uint8_t bytes = 1;
  if (config_.single_shot) {
    auto shot = Query(
        {kUltrasonicAddress, kUltrasonicCommandRegister, kUltrasonicCommandSingleShot}, 0);
    if (!shot) return shot.error();
    clock_.SleepFor(config_.ping_delay);
    bytes = kUltrasonicMeasurementCount;  // one read of 0x42-0x49, one round trip as for 1
  }
  auto data = Query({kUltrasonicAddress, kUltrasonicMeasurementRegister}, bytes);
  if (!data) return data.error();
  // nxt-python returns the last `size` bytes of what was read (Try: at least `bytes`).
  return std::vector<std::uint8_t>(data->end() - bytes, data->end());
}

Result<std::uint8_t> NxtUltrasonic::ReadCentimetres() {
  auto bytes = ReadMeasurementBytes();
  if (!bytes) return bytes.error();
  return bytes->front();
}

Result<robot::Echoes> NxtUltrasonic::PingEchoes() {
  auto bytes = ReadMeasurementBytes();
  if (!bytes) return bytes.error();
  return EchoesFromMeasurementBytes(*bytes);
}

}  // namespace nxtmap::nxt
