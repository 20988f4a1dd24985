#pragma once
// One NXT sensor port as the virtual brick models it (docs/nxt.md §1.4): its type and mode set
// by SETINPUTMODE; after a type change the data stays invalid for 20 input-module cycles
// (INVALID_RELOAD_NORMAL, 1 ms each); and, for LOWSPEED / LOWSPEED_9V, the low-speed (I2C)
// channel: LSWRITE starts a transaction that takes bus time, LSGETSTATUS / LSREAD answer
// pending (0x20) until it is done, then success with the bytes read, or 0xDD after a NACK.
// A port of another type, or whose data is invalid, answers 0xE0 (c_cmd.c MapLStoVMStat).
// Injected faults (I2cFault) strike only a channel that would otherwise have worked.

#include <cstdint>
#include <vector>

#include "common/clock.h"
#include "robot-client/nxt/replies.h"
#include "robot-client/nxt/requests.h"
#include "robot-client/virtual_nxt/virtual_ultrasonic.h"

namespace nxtmap::nxt {

// A fault the brick injects into one low-speed command (VirtualBrickOptions::i2c_*_rate).
enum class I2cFault {
  kNone,
  // LSWRITE: not started, 0xE0 ("too fast for the I2C bus", docs/nxt.md §1.8). LSGETSTATUS,
  // LSREAD: the transaction fails with a bus error, 0xDD, and its bytes are lost
  // (docs/nxt.md §1.4: an error state gives 0xDD until the next LSWRITE).
  kError,
  // LSGETSTATUS, LSREAD: answered 0x20 once, as while the transfer is still in progress;
  // the transaction itself is not affected. No effect on LSWRITE.
  kPending,
};

struct LsStatusAnswer {
  std::uint8_t status = 0;
  std::uint8_t bytes_ready = 0;
};
struct LsReadAnswer {
  std::uint8_t status = 0;
  std::vector<std::uint8_t> data;
};

class VirtualInputPort {
 public:
  // `device`: the I2C device on the port (nullptr: nothing plugged in, every transaction
  // is NACKed). It must outlive the port.
  VirtualInputPort(std::uint8_t port, VirtualUltrasonic* device) : port_(port), device_(device) {}

  void SetMode(std::uint8_t type, std::uint8_t mode, TimePoint now);
  InputValues Values(TimePoint now) const;

  // The LSWRITE status: 0x00 when the transaction started.
  std::uint8_t LsWrite(const LsWriteRequest& request, TimePoint now,
                       I2cFault fault = I2cFault::kNone);
  LsStatusAnswer LsGetStatus(TimePoint now, I2cFault fault = I2cFault::kNone);
  // Success consumes the received bytes.
  LsReadAnswer LsRead(TimePoint now, I2cFault fault = I2cFault::kNone);

 private:
  bool IsLowSpeed() const;
  bool DataValid(TimePoint now) const { return now >= valid_from_; }
  // 0x00 when the channel can be used at `now`, else the status to answer.
  std::uint8_t ChannelStatus(TimePoint now) const;
  // ChannelStatus with `fault` applied (LSGETSTATUS, LSREAD).
  std::uint8_t FaultedStatus(TimePoint now, I2cFault fault);

  std::uint8_t port_;
  VirtualUltrasonic* device_;
  std::uint8_t type_ = 0;
  std::uint8_t mode_ = 0;
  TimePoint valid_from_{};
  TimePoint done_at_{};     // the running transaction ends here
  bool nacked_ = false;     // the last transaction was not acknowledged
  std::vector<std::uint8_t> received_;
};

}  // namespace nxtmap::nxt
