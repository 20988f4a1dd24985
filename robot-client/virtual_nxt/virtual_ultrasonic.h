#pragma once
// The LEGO ultrasonic sensor's I2C side as the virtual brick models it (docs/nxt.md §1.7,
// LEGO Appendix 7): address 0x02; a read answers by start address (the text items, the
// constants, the command register and the eight measurement bytes), an unknown start
// address reads 0xFF; writing 0x41 sets the mode (0x01 single shot pings once, storing up
// to 8 echoes in 0x42-0x49, nearest first, 255 after the last; 0x02 continuous, the
// power-up default, pings every continuous_period and stores its first echo in 0x42, 255
// in 0x43-0x49). Distances come from `measure_cm`: a ping's echoes in cm (0-254), nearest
// first; none for no echo.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "common/clock.h"

namespace nxtmap::nxt {

struct VirtualUltrasonicOptions {
  // How often continuous mode measures (leJOS reads it every 30 ms).
  Duration continuous_period = std::chrono::milliseconds(30);
};

class VirtualUltrasonic {
 public:
  using MeasureCm = std::function<std::vector<std::uint8_t>()>;
  explicit VirtualUltrasonic(MeasureCm measure_cm, VirtualUltrasonicOptions options = {});

  // One I2C transaction at `now`: tx = address, register, data to write; then `rx_length`
  // bytes read from that register. nullopt is a NACK (empty tx or another address), which
  // the brick reports as a bus error.
  std::optional<std::vector<std::uint8_t>> Transact(std::span<const std::uint8_t> tx,
                                                    std::size_t rx_length, TimePoint now);
  // Power-up state (the port switched to LOWSPEED_9V): continuous mode, nothing measured.
  void Reset();
  std::uint8_t command() const { return command_; }

 private:
  std::vector<std::uint8_t> Read(std::uint8_t reg, std::size_t n, TimePoint now);
  void Write(std::uint8_t reg, std::span<const std::uint8_t> data, TimePoint now);
  void Measure(TimePoint now);

  MeasureCm measure_cm_;
  VirtualUltrasonicOptions options_;
  std::uint8_t command_ = 0x02;
  std::uint8_t interval_ = 0x01;
  std::array<std::uint8_t, 3> actual_{0x00, 0x01, 0x0E};  // zero, scale factor, divisor
  std::array<std::uint8_t, 8> measurements_{};
  std::optional<TimePoint> last_measurement_;
};

}  // namespace nxtmap::nxt
