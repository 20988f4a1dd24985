#include "robot-client/virtual_nxt/virtual_ultrasonic.h"

#include <algorithm>
#include <string_view>
#include <utility>

#include "robot-client/nxt/nxt_ultrasonic.h"

namespace nxtmap::nxt {
namespace {

constexpr std::uint8_t kRegVersion = 0x00;
constexpr std::uint8_t kRegProductId = 0x08;
constexpr std::uint8_t kRegSensorType = 0x10;
constexpr std::uint8_t kRegFactoryZero = 0x11;
constexpr std::uint8_t kRegFactoryScaleFactor = 0x12;
constexpr std::uint8_t kRegFactoryScaleDivisor = 0x13;
constexpr std::uint8_t kRegUnits = 0x14;
constexpr std::uint8_t kRegInterval = 0x40;
constexpr std::uint8_t kRegActualZero = 0x50;
constexpr std::size_t kMeasurementCount = 8;
constexpr std::size_t kTextItemBytes = 8;
constexpr std::uint8_t kUnansweredByte = 0xFF;
constexpr std::uint8_t kCommandEventCapture = 0x03;
constexpr std::uint8_t kCommandWarmReset = 0x04;

std::vector<std::uint8_t> Text(std::string_view s, std::size_t item_bytes) {
  std::vector<std::uint8_t> v(s.begin(), s.end());
  v.resize(item_bytes, 0x00);
  return v;
}

}  // namespace

VirtualUltrasonic::VirtualUltrasonic(MeasureCm measure_cm, VirtualUltrasonicOptions options)
    : measure_cm_(std::move(measure_cm)), options_(options) {
  Reset();
}

void VirtualUltrasonic::Reset() {
  command_ = kUltrasonicCommandContinuous;
  interval_ = 0x01;
  actual_ = {0x00, 0x01, 0x0E};
  measurements_.fill(kUltrasonicNoEcho);
  last_measurement_.reset();
}

void VirtualUltrasonic::Measure(TimePoint now) {
  measurements_.fill(kUltrasonicNoEcho);
  const std::vector<std::uint8_t> echoes = measure_cm_();
  // Continuous mode keeps the first echo only; single shot (and event capture) up to 8.
  const std::size_t kept = command_ == kUltrasonicCommandContinuous ? 1 : kMeasurementCount;
  std::copy_n(echoes.begin(), std::min({echoes.size(), kept, kMeasurementCount}),
              measurements_.begin());
  last_measurement_ = now;
}

std::optional<std::vector<std::uint8_t>> VirtualUltrasonic::Transact(
    std::span<const std::uint8_t> tx, std::size_t rx_length, TimePoint now) {
  if (tx.empty() || tx[0] != kUltrasonicAddress) return std::nullopt;
  if (tx.size() < 2) return std::vector<std::uint8_t>(rx_length, kUnansweredByte);
  const std::uint8_t reg = tx[1];
  if (tx.size() > 2) Write(reg, tx.subspan(2), now);
  return Read(reg, rx_length, now);
}

void VirtualUltrasonic::Write(std::uint8_t reg, std::span<const std::uint8_t> data,
                              TimePoint now) {
  for (std::size_t i = 0; i < data.size(); ++i) {
    const auto r = static_cast<std::uint8_t>(reg + i);
    const std::uint8_t v = data[i];
    if (r == kRegInterval) {
      interval_ = v;
    } else if (r == kUltrasonicCommandRegister) {
      if (v == kCommandWarmReset) {
        Reset();
      } else {
        command_ = v;
        // Single shot (and event capture): one ping now, its echo in 0x42.
        if (v == kUltrasonicCommandSingleShot || v == kCommandEventCapture) Measure(now);
      }
    } else if (r >= kRegActualZero && r < kRegActualZero + actual_.size()) {
      actual_[r - kRegActualZero] = v;
    }
    // Other registers are read-only: the sensor acknowledges and ignores the write.
  }
}

std::vector<std::uint8_t> VirtualUltrasonic::Read(std::uint8_t reg, std::size_t n,
                                                  TimePoint now) {
  std::vector<std::uint8_t> item;
  if (reg == kRegVersion) {
    item = Text("V1.0", kTextItemBytes);
  } else if (reg == kRegProductId) {
    item = Text("LEGO", kTextItemBytes);
  } else if (reg == kRegSensorType) {
    item = Text("Sonar", kTextItemBytes);
  } else if (reg == kRegFactoryZero) {
    item = {0x00};
  } else if (reg == kRegFactoryScaleFactor) {
    item = {0x01};
  } else if (reg == kRegFactoryScaleDivisor) {
    item = {0x0E};
  } else if (reg == kRegUnits) {
    item = Text("10E-2m", 7);
  } else if (reg == kRegInterval) {
    item = {interval_};
  } else if (reg == kUltrasonicCommandRegister) {
    item = {command_};
  } else if (reg >= kUltrasonicMeasurementRegister &&
             reg < kUltrasonicMeasurementRegister + kMeasurementCount) {
    // Continuous mode refreshes the echo on its period; a read sees the latest one.
    if (command_ == kUltrasonicCommandContinuous &&
        (!last_measurement_ || now - *last_measurement_ >= options_.continuous_period)) {
      Measure(now);
    }
    item.assign(measurements_.begin() + (reg - kUltrasonicMeasurementRegister),
                measurements_.end());
  } else if (reg >= kRegActualZero && reg < kRegActualZero + actual_.size()) {
    item.assign(actual_.begin() + (reg - kRegActualZero), actual_.end());
  }
  // The sensor answers from the start of an item only (pybricks/support#8): past the item,
  // or from any other address, the bus reads 0xFF.
  item.resize(std::max(item.size(), n), kUnansweredByte);
  item.resize(n);
  return item;
}

}  // namespace nxtmap::nxt
