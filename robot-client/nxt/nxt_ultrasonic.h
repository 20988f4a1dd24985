#pragma once
// The NXT ultrasonic sensor as a RangeSensor (robot-client/hardware/range_sensor.h), over
// the low-speed (I2C) direct commands (docs/nxt.md §1.7): the port set to LOWSPEED_9V / RAW,
// then per ping LSWRITE [0x02 0x42] rx=1 (retried while the channel answers 0xE0, busy or
// not ready), LSGETSTATUS until a byte is ready (retrying "pending", status 0x20), and LSREAD (always, which empties the brick's buffer). The
// byte is the distance in cm; 255 (no echo) becomes nullopt. In single-shot mode each
// ping first writes 0x01 to the command register 0x41 and waits for the echoes.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "common/clock.h"
#include "common/result.h"
#include "robot-client/hardware/range_sensor.h"
#include "robot-client/nxt/nxt_brick.h"

namespace nxtmap::nxt {

// The sensor's I2C address and registers (docs/nxt.md §1.7, LEGO Appendix 7).
inline constexpr std::uint8_t kUltrasonicAddress = 0x02;
inline constexpr std::uint8_t kUltrasonicCommandRegister = 0x41;
inline constexpr std::uint8_t kUltrasonicMeasurementRegister = 0x42;  // 0x42-0x49
inline constexpr std::uint8_t kUltrasonicCommandOff = 0x00;
inline constexpr std::uint8_t kUltrasonicCommandSingleShot = 0x01;
inline constexpr std::uint8_t kUltrasonicCommandContinuous = 0x02;
inline constexpr std::uint8_t kUltrasonicNoEcho = 255;

struct NxtUltrasonicConfig {
  std::uint8_t port = 3;  // 0-3 for sensor ports 1-4
  bool single_shot = false;  // false: the default continuous mode
  // nxt-python sleeps 0.1 s after SETINPUTMODE (the port's data stays invalid for 20
  // input cycles after a type change, docs/nxt.md §1.4).
  Duration settle_after_mode = std::chrono::milliseconds(100);
  // Between I2C commands (leJOS: 5 ms minimum; nxt-python polls every 10 ms).
  Duration poll_delay = std::chrono::milliseconds(10);
  // nxt-python's _i2c_query: up to 30 LSGETSTATUS tries. Also the tries of an LSWRITE
  // answered 0xE0 (channel busy or data not valid yet).
  int max_polls = 30;
  // Single shot: leJOS waits 50 ms after a ping before reading.
  Duration ping_delay = std::chrono::milliseconds(50);
};

// Ok when `config` is usable, else kInvalidArgument saying what is wrong.
Status ValidateNxtUltrasonicConfig(const NxtUltrasonicConfig& config);

class NxtUltrasonic final : public robot::RangeSensor {
 public:
  // Sets the port to LOWSPEED_9V / RAW (with a reply, so a bad port is an error now), waits
  // settle_after_mode on `clock`, and in single-shot mode switches the sensor to it.
  // `brick` and `clock` must outlive the sensor.
  static Result<std::unique_ptr<NxtUltrasonic>> Create(NxtBrick& brick, Clock& clock,
                                                       NxtUltrasonicConfig config = {});

  // One reading: metres, nullopt for 255. Errors: an error status from the brick
  // (kDevice, naming the command), no data after max_polls (kTimeout), the link's errors.
  Result<std::optional<double>> Ping() override;

  // One raw reading in cm (255: no echo).
  Result<std::uint8_t> ReadCentimetres();

  const NxtUltrasonicConfig& config() const { return config_; }

 private:
  NxtUltrasonic(NxtBrick& brick, Clock& clock, NxtUltrasonicConfig config);
  // Writes `tx` to the sensor and reads back `rx_length` bytes, retrying "pending".
  Result<std::vector<std::uint8_t>> Query(std::vector<std::uint8_t> tx, std::uint8_t rx_length);
  std::string Where() const;

  NxtBrick& brick_;
  Clock& clock_;
  NxtUltrasonicConfig config_;
};

}  // namespace nxtmap::nxt
