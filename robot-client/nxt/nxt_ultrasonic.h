#pragma once
// The NXT ultrasonic sensor as a RangeSensor (robot-client/hardware/range_sensor.h), over
// the low-speed (I2C) direct commands (docs/nxt.md §1.7): the port set to LOWSPEED_9V / RAW,
// then per ping one query: LSWRITE [0x02 0x42] rx=1 as a no-reply telegram (0x80, no 30 ms
// turnaround, docs/nxt.md §1.8; with a reply after a failed query, which may have left a
// byte in the buffer), then LSREAD polled while it answers "pending" (0x20;
// docs/nxt.md §1.4: LSREAD follows the channel's state as LSGETSTATUS does), which empties
// the brick's buffer. One send and one round trip per ping; nxt-python's LSGETSTATUS polls
// before the LSREAD are an option (poll_status).
//
// A query that meets an I2C error (0xDD, 0xE0, fewer bytes than asked for), a transfer
// still pending after max_polls or a link timeout is tried again, up to max_tries in all:
// each failed try is drained with an LSREAD (nxt-python always ends a query with one, and
// no stale byte is then taken for the next answer); a retry waits retry_delay and sends
// its LSWRITE with a reply, so a refusal names its status. The byte is the distance in cm;
// 255 (no echo) becomes no echo. In single-shot mode each ping first writes 0x01 to the
// command register 0x41, waits for the echoes, and reads all eight measurement bytes
// 0x42-0x49 in one query (nxt-python's `measurements`, 8 bytes from 0x42; docs/nxt.md
// §1.7): up to 8 echoes, nearest first. Continuous mode reads the first byte only.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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
inline constexpr std::uint8_t kUltrasonicMeasurementCount = 8;  // bytes 0-7, 0x42-0x49

// What the robot tells the server of this sensor at the handshake (HELLO_ACK's
// capabilities; the server's beam model takes them as its defaults): walls answer every
// ping to about 1.6 m, the beam is about 15 degrees either side of the axis, readings err by
// about +/- 3 cm (robot-client/sim/README.md lists the sources).
inline constexpr double kUltrasonicReliableRangeM = 1.6;
inline constexpr double kUltrasonicHalfAngleDeg = 15.0;
inline constexpr double kUltrasonicErrorM = 0.03;

// The echoes in measurement bytes `cm` (nearest first), in metres: up to the first 255,
// and up to the first byte that is not beyond the one before (the HDK does not say what
// the bytes after the last echo hold; a 0 or a repeat is not an echo farther away).
robot::Echoes EchoesFromMeasurementBytes(const std::vector<std::uint8_t>& cm);

struct NxtUltrasonicConfig {
  std::uint8_t port = 3;  // 0-3 for sensor ports 1-4
  bool single_shot = false;  // false: the default continuous mode
  // nxt-python sleeps 0.1 s after SETINPUTMODE (the port's data stays invalid for 20
  // input cycles after a type change, docs/nxt.md §1.4).
  Duration settle_after_mode = std::chrono::milliseconds(100);
  // From LSWRITE to the first read: users needed 10-15 ms (docs/nxt.md §1.8), and a read
  // sent right behind a no-reply LSWRITE has no turnaround in between.
  Duration read_delay = std::chrono::milliseconds(15);
  // Between polls of a pending transfer (leJOS: 5 ms minimum; nxt-python polls every 10 ms).
  Duration poll_delay = std::chrono::milliseconds(10);
  // Polls of a pending transfer per try (nxt-python's _i2c_query: up to 30 tries).
  int max_polls = 30;
  // Tries of one query, and the pause after a failed try's draining LSREAD before the
  // next try's LSWRITE (nxt-python waits 0.01 s between queries; "too fast for the I2C bus"
  // showed as 0xE0, docs/nxt.md §1.8).
  int max_tries = 3;
  Duration retry_delay = std::chrono::milliseconds(10);
  // true: poll LSGETSTATUS until the bytes are ready, then LSREAD (nxt-python's sequence,
  // one round trip more); false: poll LSREAD itself (docs/nxt.md §1.7).
  bool poll_status = false;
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

  // One ping: its echoes in metres (none for 255); up to 8 in single-shot mode, at most one
  // in continuous mode. Errors name the port: after max_tries failed tries the last try's
  // error (kDevice naming the command and its status, e.g. "0xDD"; kTimeout when the brick
  // did not answer); the link's other errors at once.
  Result<robot::Echoes> PingEchoes() override;

  // One raw ping's measurement bytes in cm (255: no echo): 8 in single-shot mode, 1 in
  // continuous mode.
  Result<std::vector<std::uint8_t>> ReadMeasurementBytes();
  // The first of them.
  Result<std::uint8_t> ReadCentimetres();

  const NxtUltrasonicConfig& config() const { return config_; }
  // Since creation: retries of a query (a try after a failed one), and queries that
  // failed every try.
  int retries() const { return retries_; }
  int failed_queries() const { return failed_queries_; }

 private:
  NxtUltrasonic(NxtBrick& brick, Clock& clock, NxtUltrasonicConfig config);
  // Writes `tx` to the sensor and reads back `rx_length` bytes, with retries.
  Result<std::vector<std::uint8_t>> Query(std::vector<std::uint8_t> tx, std::uint8_t rx_length);
  // One try; `confirm`: the LSWRITE wants a reply.
  Result<std::vector<std::uint8_t>> Try(const LsWriteRequest& request, bool confirm);
  // After a failed try: one LSREAD; Ok unless the link failed.
  Status Drain();
  std::string Where() const;

  NxtBrick& brick_;
  Clock& clock_;
  NxtUltrasonicConfig config_;
  int retries_ = 0;
  int failed_queries_ = 0;
  // The brick's receive buffer for the port is known to be empty: SETINPUTMODE has just
  // reset the port, or the last query ended with a successful LSREAD.
  bool buffer_empty_ = true;
};

}  // namespace nxtmap::nxt
