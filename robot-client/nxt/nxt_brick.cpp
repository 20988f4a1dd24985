#include "robot-client/nxt/nxt_brick.h"

#include <array>

#include "common/duration_text.h"
#include "robot-client/nxt/direct_command.h"

namespace nxtmap::nxt {
namespace {

using std::chrono::steady_clock;

}  // namespace

NxtBrick::NxtBrick(ByteStream& stream, NxtBrickOptions options)
    : stream_(stream), options_(options) {}

Status NxtBrick::WriteFrame(std::span<const std::uint8_t> telegram) {
  const auto frame = FrameBluetooth(telegram);
  auto written = stream_.WriteAll(frame, options_.write_timeout);
  if (!written) {
    return MakeError(written.error().code, "NXT " + OpcodeName(telegram[1]) + " not sent to " +
                                               stream_.Describe() + ": " +
                                               written.error().message);
  }
  return Status::Ok();
}

// A reply that arrives after its request timed out must not be taken for the answer to
// the next request: whatever is waiting before a request is sent is discarded.
void NxtBrick::DrainStaleInput() {
  std::array<std::uint8_t, 256> scratch{};
  for (;;) {
    auto n = stream_.ReadSome(scratch, Duration::zero());
    if (!n || *n == 0) break;
  }
  parser_.Clear();
}

Status NxtBrick::Send(std::span<const std::uint8_t> telegram) {
  NXTMAP_CHECK(telegram.size() >= 2 && !WantsReply(telegram[0]), "Send() takes no-reply telegrams");
  sent_since_reply_ = true;
  return WriteFrame(telegram);
}

Result<std::vector<std::uint8_t>> NxtBrick::Transact(std::span<const std::uint8_t> telegram) {
  NXTMAP_CHECK(telegram.size() >= 2 && WantsReply(telegram[0]), "Transact() takes reply telegrams");
  const std::uint8_t opcode = telegram[1];
  DrainStaleInput();
  if (auto sent = WriteFrame(telegram); !sent) return sent.error();

  // The ByteStream's timeouts are real time, so the deadline is too.
  const auto deadline = steady_clock::now() + options_.reply_timeout;
  std::array<std::uint8_t, 128> buffer{};
  for (;;) {
    while (auto reply = parser_.Next()) {
      // A reply to another opcode is a leftover from an earlier exchange: skip it.
      if (reply->size() >= 2 && (*reply)[0] == kReplyTelegram && (*reply)[1] != opcode) continue;
      sent_since_reply_ = false;
      if (auto header = ParseReplyHeader(*reply); !header) return header.error();
      return std::move(*reply);
    }
    const auto now = steady_clock::now();
    if (now >= deadline) {
      return MakeError(ErrorCode::kTimeout,
                       "NXT on " + stream_.Describe() + " did not answer " + OpcodeName(opcode) +
                           " within " + MillisText(options_.reply_timeout) +
                           (parser_.buffered() ? " (partial frame of " +
                                                     std::to_string(parser_.buffered()) +
                                                     " bytes)"
                                               : ""));
    }
    auto n = stream_.ReadSome(buffer, deadline - now);
    if (!n) {
      return MakeError(n.error().code, "NXT " + OpcodeName(opcode) + " reply from " +
                                           stream_.Describe() + ": " + n.error().message);
    }
    parser_.Feed(std::span<const std::uint8_t>(buffer.data(), *n));
  }
}

Status NxtBrick::SetOutputState(const SetOutputStateRequest& request, ReplyMode reply) {
  const auto telegram = EncodeSetOutputState(request, reply);
  if (reply == ReplyMode::kNotWanted) return Send(telegram);
  auto r = Transact(telegram);
  if (!r) return r.error();
  return DecodeStatusReply(kSetOutputState, *r);
}

Result<OutputState> NxtBrick::GetOutputState(std::uint8_t port) {
  auto r = Transact(EncodeGetOutputState(port));
  if (!r) return r.error();
  return DecodeGetOutputStateReply(*r);
}

Status NxtBrick::ResetMotorPosition(std::uint8_t port, bool relative, ReplyMode reply) {
  const auto telegram = EncodeResetMotorPosition({port, relative}, reply);
  if (reply == ReplyMode::kNotWanted) return Send(telegram);
  auto r = Transact(telegram);
  if (!r) return r.error();
  return DecodeStatusReply(kResetMotorPosition, *r);
}

Status NxtBrick::SetInputMode(const SetInputModeRequest& request, ReplyMode reply) {
  const auto telegram = EncodeSetInputMode(request, reply);
  if (reply == ReplyMode::kNotWanted) return Send(telegram);
  auto r = Transact(telegram);
  if (!r) return r.error();
  return DecodeStatusReply(kSetInputMode, *r);
}

Result<InputValues> NxtBrick::GetInputValues(std::uint8_t port) {
  auto r = Transact(EncodeGetInputValues(port));
  if (!r) return r.error();
  return DecodeGetInputValuesReply(*r);
}

Result<bool> NxtBrick::LsWrite(const LsWriteRequest& request) {
  auto r = Transact(EncodeLsWrite(request, ReplyMode::kWanted));
  if (!r) return r.error();
  if ((*r)[2] == kStatusChannelBusy) return false;
  if (auto s = DecodeStatusReply(kLsWrite, *r); !s) return s.error();
  return true;
}

Status NxtBrick::LsWriteNoReply(const LsWriteRequest& request) {
  return Send(EncodeLsWrite(request, ReplyMode::kNotWanted));
}

Result<std::optional<std::uint8_t>> NxtBrick::LsGetStatus(std::uint8_t port) {
  auto r = Transact(EncodeLsGetStatus(port));
  if (!r) return r.error();
  if ((*r)[2] == kStatusPending) return std::optional<std::uint8_t>{};
  auto ready = DecodeLsGetStatusReply(*r);
  if (!ready) return ready.error();
  return std::optional<std::uint8_t>{*ready};
}

Result<std::optional<std::vector<std::uint8_t>>> NxtBrick::LsRead(std::uint8_t port) {
  auto r = Transact(EncodeLsRead(port));
  if (!r) return r.error();
  if ((*r)[2] == kStatusPending) return std::optional<std::vector<std::uint8_t>>{};
  auto data = DecodeLsReadReply(*r);
  if (!data) return data.error();
  return std::optional<std::vector<std::uint8_t>>{std::move(*data)};
}

Result<std::uint16_t> NxtBrick::BatteryMillivolts() {
  auto r = Transact(EncodeGetBatteryLevel());
  if (!r) return r.error();
  return DecodeGetBatteryLevelReply(*r);
}

Result<std::chrono::milliseconds> NxtBrick::KeepAlive() {
  auto r = Transact(EncodeKeepAlive(ReplyMode::kWanted));
  if (!r) return r.error();
  auto ms = DecodeKeepAliveReply(*r);
  if (!ms) return ms.error();
  return std::chrono::milliseconds(*ms);
}

Status NxtBrick::KeepAliveNoReply() { return Send(EncodeKeepAlive(ReplyMode::kNotWanted)); }

Result<FirmwareVersion> NxtBrick::GetFirmwareVersion() {
  auto r = Transact(EncodeGetFirmwareVersion());
  if (!r) return r.error();
  return DecodeGetFirmwareVersionReply(*r);
}

Result<DeviceInfo> NxtBrick::GetDeviceInfo() {
  auto r = Transact(EncodeGetDeviceInfo());
  if (!r) return r.error();
  return DecodeGetDeviceInfoReply(*r);
}

}  // namespace nxtmap::nxt
