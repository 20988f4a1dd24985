#pragma once
// Direct-command reply telegrams (docs/nxt.md §1.4): `0x02 opcode status payload`. Encoders for
// the virtual brick, which pads every reply to its documented length as the firmware does;
// decoders for the driver, which check the type and opcode, turn a non-zero status into
// StatusError (before looking at the length, since an unknown-opcode reply has no payload)
// and then check the length.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/result.h"

namespace nxtmap::nxt {

// Whole reply telegram lengths (type, opcode and status included).
inline constexpr std::size_t kStatusReplyBytes = 3;
inline constexpr std::size_t kGetOutputStateReplyBytes = 25;
inline constexpr std::size_t kGetInputValuesReplyBytes = 16;
inline constexpr std::size_t kGetBatteryLevelReplyBytes = 5;
inline constexpr std::size_t kKeepAliveReplyBytes = 7;
inline constexpr std::size_t kLsGetStatusReplyBytes = 4;
inline constexpr std::size_t kLsReadReplyBytes = 20;
inline constexpr std::size_t kGetCurrentProgramNameReplyBytes = 23;
inline constexpr std::size_t kGetFirmwareVersionReplyBytes = 7;
inline constexpr std::size_t kGetDeviceInfoReplyBytes = 33;
inline constexpr std::size_t kProgramNameBytes = 20;
inline constexpr std::size_t kBrickNameBytes = 15;
inline constexpr std::size_t kBluetoothAddressBytes = 7;

struct OutputState {
  std::uint8_t port = 0;
  std::int8_t power = 0;
  std::uint8_t mode = 0;
  std::uint8_t regulation_mode = 0;
  std::int8_t turn_ratio = 0;
  std::uint8_t run_state = 0;
  std::uint32_t tacho_limit = 0;
  std::int32_t tacho_count = 0;        // since the last reset (never by a standard command)
  std::int32_t block_tacho_count = 0;  // reset by RESETMOTORPOSITION relative=true
  std::int32_t rotation_count = 0;     // reset by RESETMOTORPOSITION relative=false
  friend bool operator==(const OutputState&, const OutputState&) = default;
};

struct InputValues {
  std::uint8_t port = 0;
  bool valid = false;
  bool calibrated = false;
  std::uint8_t type = 0;
  std::uint8_t mode = 0;
  std::uint16_t raw = 0;
  std::uint16_t normalized = 0;
  std::int16_t scaled = 0;
  std::int16_t calibrated_value = 0;
  friend bool operator==(const InputValues&, const InputValues&) = default;
};

struct FirmwareVersion {
  std::uint8_t protocol_minor = 0;
  std::uint8_t protocol_major = 0;
  std::uint8_t firmware_minor = 0;
  std::uint8_t firmware_major = 0;
  friend bool operator==(const FirmwareVersion&, const FirmwareVersion&) = default;
};

struct DeviceInfo {
  std::string name;  // at most 14 characters (15 bytes, NUL-padded)
  std::array<std::uint8_t, kBluetoothAddressBytes> bluetooth_address{};
  std::uint32_t signal_strength = 0;
  std::uint32_t free_flash_bytes = 0;
  friend bool operator==(const DeviceInfo&, const DeviceInfo&) = default;
};

// The common part of every reply.
struct ReplyHeader {
  std::uint8_t opcode = 0;
  std::uint8_t status = 0;
};

// Checks that `telegram` is a reply (type 0x02, at least 3 bytes) and returns its header;
// kProtocol otherwise.
Result<ReplyHeader> ParseReplyHeader(std::span<const std::uint8_t> telegram);

// Brick side.
std::vector<std::uint8_t> EncodeStatusReply(std::uint8_t opcode, std::uint8_t status);
std::vector<std::uint8_t> EncodeGetOutputStateReply(std::uint8_t status, const OutputState& s);
std::vector<std::uint8_t> EncodeGetInputValuesReply(std::uint8_t status, const InputValues& v);
std::vector<std::uint8_t> EncodeGetBatteryLevelReply(std::uint8_t status, std::uint16_t millivolts);
std::vector<std::uint8_t> EncodeKeepAliveReply(std::uint8_t status, std::uint32_t sleep_limit_ms);
std::vector<std::uint8_t> EncodeLsGetStatusReply(std::uint8_t status, std::uint8_t bytes_ready);
// `data` (at most 16 bytes) is padded with zeros to 16.
std::vector<std::uint8_t> EncodeLsReadReply(std::uint8_t status, std::span<const std::uint8_t> data);
std::vector<std::uint8_t> EncodeGetCurrentProgramNameReply(std::uint8_t status,
                                                           const std::string& name);
std::vector<std::uint8_t> EncodeGetFirmwareVersionReply(std::uint8_t status,
                                                        const FirmwareVersion& v);
std::vector<std::uint8_t> EncodeGetDeviceInfoReply(std::uint8_t status, const DeviceInfo& info);

// Driver side.
Status DecodeStatusReply(std::uint8_t opcode, std::span<const std::uint8_t> telegram);
Result<OutputState> DecodeGetOutputStateReply(std::span<const std::uint8_t> telegram);
Result<InputValues> DecodeGetInputValuesReply(std::span<const std::uint8_t> telegram);
Result<std::uint16_t> DecodeGetBatteryLevelReply(std::span<const std::uint8_t> telegram);
Result<std::uint32_t> DecodeKeepAliveReply(std::span<const std::uint8_t> telegram);
Result<std::uint8_t> DecodeLsGetStatusReply(std::span<const std::uint8_t> telegram);
// The first bytesRead bytes of the 16-byte data field.
Result<std::vector<std::uint8_t>> DecodeLsReadReply(std::span<const std::uint8_t> telegram);
Result<FirmwareVersion> DecodeGetFirmwareVersionReply(std::span<const std::uint8_t> telegram);
Result<DeviceInfo> DecodeGetDeviceInfoReply(std::span<const std::uint8_t> telegram);

}  // namespace nxtmap::nxt
