#include "robot-client/nxt/requests.h"

#include "common/check.h"
#include "robot-client/nxt/byte_order.h"
#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

constexpr std::size_t kSetOutputStateParams = 10;
constexpr std::size_t kSetInputModeParams = 3;
constexpr std::size_t kResetMotorPositionParams = 2;
constexpr std::size_t kLsWriteHeaderParams = 3;  // port, txLen, rxLen

std::uint8_t DirectType(ReplyMode reply) {
  return reply == ReplyMode::kWanted ? kDirectCommand : kDirectCommandNoReply;
}

std::vector<std::uint8_t> Header(std::uint8_t type, std::uint8_t opcode) { return {type, opcode}; }

}  // namespace

std::vector<std::uint8_t> EncodeSetOutputState(const SetOutputStateRequest& r, ReplyMode reply) {
  auto t = Header(DirectType(reply), kSetOutputState);
  ByteWriter w(t);
  w.U8(r.port);
  w.S8(r.power);
  w.U8(r.mode);
  w.U8(r.regulation_mode);
  w.S8(r.turn_ratio);
  w.U8(r.run_state);
  w.U32(r.tacho_limit);
  return t;
}

std::vector<std::uint8_t> EncodeGetOutputState(std::uint8_t port) {
  return {kDirectCommand, kGetOutputState, port};
}

std::vector<std::uint8_t> EncodeResetMotorPosition(const ResetMotorPositionRequest& r,
                                                   ReplyMode reply) {
  return {DirectType(reply), kResetMotorPosition, r.port, static_cast<std::uint8_t>(r.relative)};
}

std::vector<std::uint8_t> EncodeSetInputMode(const SetInputModeRequest& r, ReplyMode reply) {
  return {DirectType(reply), kSetInputMode, r.port, r.type, r.mode};
}

std::vector<std::uint8_t> EncodeGetInputValues(std::uint8_t port) {
  return {kDirectCommand, kGetInputValues, port};
}

std::vector<std::uint8_t> EncodeGetBatteryLevel() { return {kDirectCommand, kGetBatteryLevel}; }

std::vector<std::uint8_t> EncodeKeepAlive(ReplyMode reply) {
  return {DirectType(reply), kKeepAlive};
}

std::vector<std::uint8_t> EncodeLsWrite(const LsWriteRequest& r, ReplyMode reply) {
  NXTMAP_CHECK(r.tx.size() <= kMaxLowSpeedBytes, "LSWRITE sends at most 16 bytes");
  NXTMAP_CHECK(r.rx_length <= kMaxLowSpeedBytes, "LSWRITE reads at most 16 bytes");
  auto t = Header(DirectType(reply), kLsWrite);
  ByteWriter w(t);
  w.U8(r.port);
  w.U8(static_cast<std::uint8_t>(r.tx.size()));
  w.U8(r.rx_length);
  w.Bytes(r.tx);
  return t;
}

std::vector<std::uint8_t> EncodeLsGetStatus(std::uint8_t port) {
  return {kDirectCommand, kLsGetStatus, port};
}

std::vector<std::uint8_t> EncodeLsRead(std::uint8_t port) { return {kDirectCommand, kLsRead, port}; }

std::vector<std::uint8_t> EncodeGetCurrentProgramName() {
  return {kDirectCommand, kGetCurrentProgramName};
}

std::vector<std::uint8_t> EncodeGetFirmwareVersion() {
  return {kSystemCommand, kGetFirmwareVersion};
}

std::vector<std::uint8_t> EncodeGetDeviceInfo() { return {kSystemCommand, kGetDeviceInfo}; }

std::optional<SetOutputStateRequest> DecodeSetOutputState(std::span<const std::uint8_t> params) {
  if (params.size() != kSetOutputStateParams) return std::nullopt;
  ByteReader r(params);
  SetOutputStateRequest s;
  s.port = r.U8();
  s.power = r.S8();
  s.mode = r.U8();
  s.regulation_mode = r.U8();
  s.turn_ratio = r.S8();
  s.run_state = r.U8();
  s.tacho_limit = r.U32();
  return s;
}

std::optional<SetInputModeRequest> DecodeSetInputMode(std::span<const std::uint8_t> params) {
  if (params.size() != kSetInputModeParams) return std::nullopt;
  return SetInputModeRequest{params[0], params[1], params[2]};
}

std::optional<ResetMotorPositionRequest> DecodeResetMotorPosition(
    std::span<const std::uint8_t> params) {
  if (params.size() != kResetMotorPositionParams) return std::nullopt;
  return ResetMotorPositionRequest{params[0], params[1] != 0};
}

std::optional<LsWriteRequest> DecodeLsWrite(std::span<const std::uint8_t> params) {
  if (params.size() < kLsWriteHeaderParams) return std::nullopt;
  const std::size_t tx_length = params[1];
  if (params.size() != kLsWriteHeaderParams + tx_length) return std::nullopt;
  LsWriteRequest r;
  r.port = params[0];
  r.rx_length = params[2];
  r.tx.assign(params.begin() + kLsWriteHeaderParams, params.end());
  return r;
}

std::optional<std::uint8_t> DecodePortRequest(std::span<const std::uint8_t> params) {
  if (params.size() != 1) return std::nullopt;
  return params[0];
}

}  // namespace nxtmap::nxt
