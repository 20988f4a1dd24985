#pragma once
// Direct-command request telegrams (docs/nxt.md §1.4): encoders for the driver and decoders for
// the virtual brick. Encoders return the telegram without the Bluetooth length
// (bluetooth_frame.h adds it). Decoders take the parameters after the type and opcode
// bytes and return nullopt when their length is not the documented one.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace nxtmap::nxt {

// Whether a command telegram asks for a reply (type 0x00/0x01) or not (0x80/0x81).
enum class ReplyMode { kWanted, kNotWanted };

struct SetOutputStateRequest {
  std::uint8_t port = 0;  // 0-2, or kOutputPortAll
  std::int8_t power = 0;  // -100..100
  std::uint8_t mode = 0;  // kModeMotorOn | kModeBrake | kModeRegulated bit flags
  std::uint8_t regulation_mode = 0;
  std::int8_t turn_ratio = 0;
  std::uint8_t run_state = 0;
  std::uint32_t tacho_limit = 0;  // degrees; 0 runs forever
  friend bool operator==(const SetOutputStateRequest&, const SetOutputStateRequest&) = default;
};

struct SetInputModeRequest {
  std::uint8_t port = 0;  // 0-3 for sensor ports 1-4
  std::uint8_t type = 0;
  std::uint8_t mode = 0;
  friend bool operator==(const SetInputModeRequest&, const SetInputModeRequest&) = default;
};

struct ResetMotorPositionRequest {
  std::uint8_t port = 0;
  bool relative = false;  // true: BlockTachoCount; false: RotationCount
  friend bool operator==(const ResetMotorPositionRequest&,
                         const ResetMotorPositionRequest&) = default;
};

struct LsWriteRequest {
  std::uint8_t port = 0;
  std::vector<std::uint8_t> tx;  // I2C address, register, data; at most 16 bytes
  std::uint8_t rx_length = 0;    // bytes to read back, at most 16
  friend bool operator==(const LsWriteRequest&, const LsWriteRequest&) = default;
};

std::vector<std::uint8_t> EncodeSetOutputState(const SetOutputStateRequest& request,
                                               ReplyMode reply);
std::vector<std::uint8_t> EncodeGetOutputState(std::uint8_t port);
std::vector<std::uint8_t> EncodeResetMotorPosition(const ResetMotorPositionRequest& request,
                                                   ReplyMode reply);
std::vector<std::uint8_t> EncodeSetInputMode(const SetInputModeRequest& request, ReplyMode reply);
std::vector<std::uint8_t> EncodeGetInputValues(std::uint8_t port);
std::vector<std::uint8_t> EncodeGetBatteryLevel();
std::vector<std::uint8_t> EncodeKeepAlive(ReplyMode reply);
// `request.tx` and `rx_length` must be at most kMaxLowSpeedBytes (checked).
std::vector<std::uint8_t> EncodeLsWrite(const LsWriteRequest& request, ReplyMode reply);
std::vector<std::uint8_t> EncodeLsGetStatus(std::uint8_t port);
std::vector<std::uint8_t> EncodeLsRead(std::uint8_t port);
std::vector<std::uint8_t> EncodeGetCurrentProgramName();
std::vector<std::uint8_t> EncodeGetFirmwareVersion();
std::vector<std::uint8_t> EncodeGetDeviceInfo();

std::optional<SetOutputStateRequest> DecodeSetOutputState(std::span<const std::uint8_t> params);
std::optional<SetInputModeRequest> DecodeSetInputMode(std::span<const std::uint8_t> params);
std::optional<ResetMotorPositionRequest> DecodeResetMotorPosition(
    std::span<const std::uint8_t> params);
// LSWRITE: also nullopt when txLen does not match the bytes that follow.
std::optional<LsWriteRequest> DecodeLsWrite(std::span<const std::uint8_t> params);
// The single port byte of GETOUTPUTSTATE, GETINPUTVALUES, LSGETSTATUS and LSREAD.
std::optional<std::uint8_t> DecodePortRequest(std::span<const std::uint8_t> params);

}  // namespace nxtmap::nxt
