#include "robot-client/virtual_nxt/virtual_input_port.h"

#include <algorithm>

#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

// INVALID_RELOAD_NORMAL input-module cycles of 1 ms (c_input.c).
constexpr Duration kInvalidAfterTypeChange = std::chrono::milliseconds(20);
// The firmware bit-bangs I2C at about 9.6 kbit/s: some 1 ms per byte with its start, stop
// and acknowledge bits, plus the emulated restart before a read.
constexpr Duration kI2cByteTime = std::chrono::milliseconds(1);
constexpr Duration kI2cRestartTime = std::chrono::milliseconds(1);

}  // namespace

bool VirtualInputPort::IsLowSpeed() const {
  return type_ == kSensorLowSpeed || type_ == kSensorLowSpeed9V;
}

void VirtualInputPort::SetMode(std::uint8_t type, std::uint8_t mode, TimePoint now) {
  if (type != type_) {
    valid_from_ = now + kInvalidAfterTypeChange;
    received_.clear();
    nacked_ = false;
    done_at_ = now;
    // The ultrasonic sensor is powered by LOWSPEED_9V: it starts afresh.
    if (device_ != nullptr && type == kSensorLowSpeed9V) device_->Reset();
  }
  type_ = type;
  mode_ = mode;
}

InputValues VirtualInputPort::Values(TimePoint now) const {
  InputValues v;
  v.port = port_;
  v.valid = DataValid(now);
  v.calibrated = false;
  v.type = type_;
  v.mode = mode_;
  // A digital sensor has no analogue reading: raw, normalised and scaled stay 0.
  return v;
}

std::uint8_t VirtualInputPort::ChannelStatus(TimePoint now) const {
  if (!IsLowSpeed() || !DataValid(now)) return kStatusChannelBusy;
  if (now < done_at_) return kStatusPending;
  if (nacked_) return kStatusBusError;
  return kStatusSuccess;
}

std::uint8_t VirtualInputPort::FaultedStatus(TimePoint now, I2cFault fault) {
  const std::uint8_t status = ChannelStatus(now);
  if (status != kStatusSuccess && status != kStatusPending) return status;
  if (fault == I2cFault::kError) {
    nacked_ = true;
    done_at_ = std::min(done_at_, now);
    received_.clear();
    return kStatusBusError;
  }
  if (fault == I2cFault::kPending) return kStatusPending;
  return status;
}

std::uint8_t VirtualInputPort::LsWrite(const LsWriteRequest& request, TimePoint now,
                                       I2cFault fault) {
  if (request.tx.size() > kMaxLowSpeedBytes || request.rx_length > kMaxLowSpeedBytes) {
    return kStatusIllegalSize;
  }
  if (!IsLowSpeed() || !DataValid(now)) return kStatusChannelBusy;
  // LSWRITE on a busy channel answers 0xE0 (the firmware comments that 0x20 would be
  // "more consistent").
  if (now < done_at_) return kStatusChannelBusy;
  if (fault == I2cFault::kError) return kStatusChannelBusy;
  received_.clear();
  const bool reads = request.rx_length > 0;
  done_at_ = now + kI2cByteTime * static_cast<int>(request.tx.size() + request.rx_length) +
             (reads ? kI2cRestartTime : Duration::zero());
  std::optional<std::vector<std::uint8_t>> answer;
  if (device_ != nullptr) answer = device_->Transact(request.tx, request.rx_length, now);
  nacked_ = !answer.has_value();
  if (answer) received_ = std::move(*answer);
  return kStatusSuccess;
}

LsStatusAnswer VirtualInputPort::LsGetStatus(TimePoint now, I2cFault fault) {
  const std::uint8_t status = FaultedStatus(now, fault);
  const auto ready =
      status == kStatusSuccess ? static_cast<std::uint8_t>(received_.size()) : std::uint8_t{0};
  return {status, ready};
}

LsReadAnswer VirtualInputPort::LsRead(TimePoint now, I2cFault fault) {
  const std::uint8_t status = FaultedStatus(now, fault);
  if (status != kStatusSuccess) return {status, {}};
  LsReadAnswer answer{status, std::move(received_)};
  received_.clear();
  return answer;
}

}  // namespace nxtmap::nxt
