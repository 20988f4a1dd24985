#pragma once
// A blocking direct-command client for one NXT over a ByteStream with Bluetooth framing
// (docs/nxt.md §1.1). Each call sends one telegram and, when a reply is due, reads until the
// whole reply frame is in (it may arrive in pieces), within `reply_timeout`. A non-zero
// status becomes StatusError (kDevice, naming the command and the status); a brick that
// does not answer in time is kTimeout. Not thread-safe: one caller at a time.

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/byte_stream.h"
#include "common/result.h"
#include "robot-client/nxt/bluetooth_frame.h"
#include "robot-client/nxt/replies.h"
#include "robot-client/nxt/requests.h"

namespace nxtmap::nxt {

struct NxtBrickOptions {
  // How long to wait for a whole reply frame. docs/nxt.md §1.8 budgets about 60 ms or more per
  // request/reply pair on Bluetooth; a second leaves room for a slow link.
  Duration reply_timeout = std::chrono::milliseconds(1000);
  Duration write_timeout = std::chrono::milliseconds(1000);
};

class NxtBrick {
 public:
  // `stream` must outlive the brick.
  explicit NxtBrick(ByteStream& stream, NxtBrickOptions options = {});

  // Sends a telegram that wants no reply (type 0x80/0x81).
  Status Send(std::span<const std::uint8_t> telegram);
  // Sends a telegram that wants a reply and returns the reply telegram (without the
  // length), checked to be a reply to the same opcode; the status is not interpreted.
  Result<std::vector<std::uint8_t>> Transact(std::span<const std::uint8_t> telegram);

  // Motors. SETOUTPUTSTATE and RESETMOTORPOSITION go without a reply unless asked, since
  // a reply costs ~30 ms of Bluetooth direction switching (docs/nxt.md §1.8).
  Status SetOutputState(const SetOutputStateRequest& request,
                        ReplyMode reply = ReplyMode::kNotWanted);
  Result<OutputState> GetOutputState(std::uint8_t port);
  Status ResetMotorPosition(std::uint8_t port, bool relative,
                            ReplyMode reply = ReplyMode::kNotWanted);

  // Sensors.
  Status SetInputMode(const SetInputModeRequest& request, ReplyMode reply = ReplyMode::kWanted);
  Result<InputValues> GetInputValues(std::uint8_t port);
  // Starts an I2C transaction; the status only says whether it started (docs/nxt.md §1.4).
  // false: not started, the channel is busy or its data not valid yet (status 0xE0, e.g.
  // right after SETINPUTMODE, or "too fast for the I2C bus"): try again later.
  Result<bool> LsWrite(const LsWriteRequest& request);
  // LSWRITE as a no-reply telegram (0x80), as leJOS sends it (docs/nxt.md §1.8): it skips
  // the ~30 ms turnaround but says nothing of whether the transaction started; the LSREAD
  // (or LSGETSTATUS) that follows tells (0xE0, or fewer bytes than asked for).
  Status LsWriteNoReply(const LsWriteRequest& request);
  // Bytes ready to read, or nullopt while the transaction is pending (status 0x20).
  Result<std::optional<std::uint8_t>> LsGetStatus(std::uint8_t port);
  // The bytes read (consuming the brick's buffer), or nullopt while pending.
  Result<std::optional<std::vector<std::uint8_t>>> LsRead(std::uint8_t port);

  // The brick.
  Result<std::uint16_t> BatteryMillivolts();
  // Resets the brick's sleep timer; returns its sleep time limit.
  Result<std::chrono::milliseconds> KeepAlive();
  Status KeepAliveNoReply();
  Result<FirmwareVersion> GetFirmwareVersion();
  Result<DeviceInfo> GetDeviceInfo();

  std::string Describe() const { return stream_.Describe(); }

  // A no-reply telegram went out since the last reply came: the brick may still be busy
  // with it (it handles telegrams one after another), so the next request's round trip
  // includes that telegram's time and is no measure of the link.
  bool sent_since_reply() const { return sent_since_reply_; }

 private:
  Status WriteFrame(std::span<const std::uint8_t> telegram);
  void DrainStaleInput();

  ByteStream& stream_;
  NxtBrickOptions options_;
  BluetoothFrameParser parser_;
  bool sent_since_reply_ = false;
};

}  // namespace nxtmap::nxt
