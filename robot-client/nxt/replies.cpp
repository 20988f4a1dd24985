#include "robot-client/nxt/replies.h"

#include <algorithm>

#include "common/check.h"
#include "robot-client/nxt/byte_order.h"
#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

constexpr std::size_t kHeaderBytes = 3;  // 0x02, opcode, status

std::vector<std::uint8_t> Begin(std::uint8_t opcode, std::uint8_t status) {
  return {kReplyTelegram, opcode, status};
}

// Header, opcode, status and length checks shared by the decoders; on success a reader
// positioned after the status byte.
Result<ByteReader> Open(std::uint8_t opcode, std::span<const std::uint8_t> telegram,
                        std::size_t expected_bytes) {
  auto header = ParseReplyHeader(telegram);
  if (!header) return header.error();
  if (header->opcode != opcode) {
    return MakeError(ErrorCode::kProtocol, "NXT answered " + OpcodeName(header->opcode) +
                                               " to " + OpcodeName(opcode));
  }
  if (header->status != kStatusSuccess) return StatusError(opcode, header->status);
  if (telegram.size() != expected_bytes) {
    return MakeError(ErrorCode::kProtocol,
                     "NXT " + OpcodeName(opcode) + " reply has " +
                         std::to_string(telegram.size()) + " bytes, expected " +
                         std::to_string(expected_bytes));
  }
  ByteReader r(telegram);
  r.Bytes(kHeaderBytes);
  return r;
}

}  // namespace

Result<ReplyHeader> ParseReplyHeader(std::span<const std::uint8_t> telegram) {
  if (telegram.size() < kHeaderBytes) {
    return MakeError(ErrorCode::kProtocol,
                     "NXT reply too short (" + std::to_string(telegram.size()) + " bytes)");
  }
  if (telegram[0] != kReplyTelegram) {
    return MakeError(ErrorCode::kProtocol,
                     "NXT sent telegram type " + HexByte(telegram[0]) + " where a reply was due");
  }
  return ReplyHeader{telegram[1], telegram[2]};
}

std::vector<std::uint8_t> EncodeStatusReply(std::uint8_t opcode, std::uint8_t status) {
  return Begin(opcode, status);
}

std::vector<std::uint8_t> EncodeGetOutputStateReply(std::uint8_t status, const OutputState& s) {
  auto t = Begin(kGetOutputState, status);
  ByteWriter w(t);
  w.U8(s.port);
  w.S8(s.power);
  w.U8(s.mode);
  w.U8(s.regulation_mode);
  w.S8(s.turn_ratio);
  w.U8(s.run_state);
  w.U32(s.tacho_limit);
  w.S32(s.tacho_count);
  w.S32(s.block_tacho_count);
  w.S32(s.rotation_count);
  return t;
}

std::vector<std::uint8_t> EncodeGetInputValuesReply(std::uint8_t status, const InputValues& v) {
  auto t = Begin(kGetInputValues, status);
  ByteWriter w(t);
  w.U8(v.port);
  w.U8(v.valid ? 1 : 0);
  w.U8(v.calibrated ? 1 : 0);
  w.U8(v.type);
  w.U8(v.mode);
  w.U16(v.raw);
  w.U16(v.normalized);
  w.S16(v.scaled);
  w.S16(v.calibrated_value);
  return t;
}

std::vector<std::uint8_t> EncodeGetBatteryLevelReply(std::uint8_t status, std::uint16_t millivolts) {
  auto t = Begin(kGetBatteryLevel, status);
  ByteWriter(t).U16(millivolts);
  return t;
}

std::vector<std::uint8_t> EncodeKeepAliveReply(std::uint8_t status, std::uint32_t sleep_limit_ms) {
  auto t = Begin(kKeepAlive, status);
  ByteWriter(t).U32(sleep_limit_ms);
  return t;
}

std::vector<std::uint8_t> EncodeLsGetStatusReply(std::uint8_t status, std::uint8_t bytes_ready) {
  auto t = Begin(kLsGetStatus, status);
  t.push_back(bytes_ready);
  return t;
}

std::vector<std::uint8_t> EncodeLsReadReply(std::uint8_t status,
                                            std::span<const std::uint8_t> data) {
  NXTMAP_CHECK(data.size() <= kMaxLowSpeedBytes, "LSREAD carries at most 16 bytes");
  auto t = Begin(kLsRead, status);
  ByteWriter w(t);
  w.U8(static_cast<std::uint8_t>(data.size()));
  w.Bytes(data);
  w.Zeros(kMaxLowSpeedBytes - data.size());
  return t;
}

std::vector<std::uint8_t> EncodeGetCurrentProgramNameReply(std::uint8_t status,
                                                           const std::string& name) {
  auto t = Begin(kGetCurrentProgramName, status);
  const std::size_t n = std::min(name.size(), kProgramNameBytes - 1);
  t.insert(t.end(), name.begin(), name.begin() + static_cast<std::ptrdiff_t>(n));
  ByteWriter(t).Zeros(kProgramNameBytes - n);
  return t;
}

std::vector<std::uint8_t> EncodeGetFirmwareVersionReply(std::uint8_t status,
                                                        const FirmwareVersion& v) {
  auto t = Begin(kGetFirmwareVersion, status);
  t.insert(t.end(), {v.protocol_minor, v.protocol_major, v.firmware_minor, v.firmware_major});
  return t;
}

std::vector<std::uint8_t> EncodeGetDeviceInfoReply(std::uint8_t status, const DeviceInfo& info) {
  auto t = Begin(kGetDeviceInfo, status);
  const std::size_t n = std::min(info.name.size(), kBrickNameBytes - 1);
  t.insert(t.end(), info.name.begin(), info.name.begin() + static_cast<std::ptrdiff_t>(n));
  ByteWriter w(t);
  w.Zeros(kBrickNameBytes - n);
  w.Bytes(info.bluetooth_address);
  w.U32(info.signal_strength);
  w.U32(info.free_flash_bytes);
  return t;
}

Status DecodeStatusReply(std::uint8_t opcode, std::span<const std::uint8_t> telegram) {
  auto r = Open(opcode, telegram, kStatusReplyBytes);
  if (!r) return r.error();
  return Status::Ok();
}

Result<OutputState> DecodeGetOutputStateReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kGetOutputState, telegram, kGetOutputStateReplyBytes);
  if (!r) return r.error();
  OutputState s;
  s.port = r->U8();
  s.power = r->S8();
  s.mode = r->U8();
  s.regulation_mode = r->U8();
  s.turn_ratio = r->S8();
  s.run_state = r->U8();
  s.tacho_limit = r->U32();
  s.tacho_count = r->S32();
  s.block_tacho_count = r->S32();
  s.rotation_count = r->S32();
  return s;
}

Result<InputValues> DecodeGetInputValuesReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kGetInputValues, telegram, kGetInputValuesReplyBytes);
  if (!r) return r.error();
  InputValues v;
  v.port = r->U8();
  v.valid = r->U8() != 0;
  v.calibrated = r->U8() != 0;
  v.type = r->U8();
  v.mode = r->U8();
  v.raw = r->U16();
  v.normalized = r->U16();
  v.scaled = r->S16();
  v.calibrated_value = r->S16();
  return v;
}

Result<std::uint16_t> DecodeGetBatteryLevelReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kGetBatteryLevel, telegram, kGetBatteryLevelReplyBytes);
  if (!r) return r.error();
  return r->U16();
}

Result<std::uint32_t> DecodeKeepAliveReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kKeepAlive, telegram, kKeepAliveReplyBytes);
  if (!r) return r.error();
  return r->U32();
}

Result<std::uint8_t> DecodeLsGetStatusReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kLsGetStatus, telegram, kLsGetStatusReplyBytes);
  if (!r) return r.error();
  return r->U8();
}

Result<std::vector<std::uint8_t>> DecodeLsReadReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kLsRead, telegram, kLsReadReplyBytes);
  if (!r) return r.error();
  const std::size_t bytes_read = r->U8();
  if (bytes_read > kMaxLowSpeedBytes) {
    return MakeError(ErrorCode::kProtocol,
                     "NXT LSREAD reports " + std::to_string(bytes_read) + " bytes read (max 16)");
  }
  const auto data = r->Bytes(bytes_read);
  return std::vector<std::uint8_t>(data.begin(), data.end());
}

Result<FirmwareVersion> DecodeGetFirmwareVersionReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kGetFirmwareVersion, telegram, kGetFirmwareVersionReplyBytes);
  if (!r) return r.error();
  FirmwareVersion v;
  v.protocol_minor = r->U8();
  v.protocol_major = r->U8();
  v.firmware_minor = r->U8();
  v.firmware_major = r->U8();
  return v;
}

Result<DeviceInfo> DecodeGetDeviceInfoReply(std::span<const std::uint8_t> telegram) {
  auto r = Open(kGetDeviceInfo, telegram, kGetDeviceInfoReplyBytes);
  if (!r) return r.error();
  DeviceInfo info;
  const auto name = r->Bytes(kBrickNameBytes);
  info.name.assign(name.begin(), std::find(name.begin(), name.end(), std::uint8_t{0}));
  const auto address = r->Bytes(kBluetoothAddressBytes);
  std::copy(address.begin(), address.end(), info.bluetooth_address.begin());
  info.signal_strength = r->U32();
  info.free_flash_bytes = r->U32();
  return info;
}

}  // namespace nxtmap::nxt
