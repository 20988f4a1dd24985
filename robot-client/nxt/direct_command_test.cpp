// Byte-exact vectors from docs/nxt.md §1.6 (Bluetooth frames as a real
// client sends them), round trips of every request and reply, and the status errors.

#include <gtest/gtest.h>

#include <vector>

#include "robot-client/nxt/bluetooth_frame.h"
#include "robot-client/nxt/direct_command.h"
#include "robot-client/nxt/replies.h"
#include "robot-client/nxt/requests.h"

namespace nxtmap::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(DirectCommandTest, GetBatteryLevelVectors) {
  EXPECT_EQ(FrameBluetooth(EncodeGetBatteryLevel()), (Bytes{0x02, 0x00, 0x00, 0x0B}));
  const Bytes reply{0x02, 0x0B, 0x00, 0xD2, 0x1E};
  EXPECT_EQ(FrameBluetooth(reply), (Bytes{0x05, 0x00, 0x02, 0x0B, 0x00, 0xD2, 0x1E}));
  auto mv = DecodeGetBatteryLevelReply(reply);
  ASSERT_TRUE(mv.ok());
  EXPECT_EQ(*mv, 7890);
  EXPECT_EQ(EncodeGetBatteryLevelReply(0x00, 7890), reply);
}

TEST(DirectCommandTest, KeepAliveVectors) {
  EXPECT_EQ(FrameBluetooth(EncodeKeepAlive(ReplyMode::kWanted)), (Bytes{0x02, 0x00, 0x00, 0x0D}));
  EXPECT_EQ(EncodeKeepAlive(ReplyMode::kNotWanted), (Bytes{0x80, 0x0D}));
  const Bytes reply{0x02, 0x0D, 0x00, 0xC0, 0x27, 0x09, 0x00};
  auto ms = DecodeKeepAliveReply(reply);
  ASSERT_TRUE(ms.ok());
  EXPECT_EQ(*ms, 600000u);
  EXPECT_EQ(EncodeKeepAliveReply(0x00, 600000), reply);
}

TEST(DirectCommandTest, SetOutputStateVector) {
  SetOutputStateRequest r;
  r.port = kOutputPortA;
  r.power = 75;
  r.mode = kModeMotorOn | kModeBrake | kModeRegulated;
  r.regulation_mode = kRegulationMotorSpeed;
  r.turn_ratio = 0;
  r.run_state = kRunStateRunning;
  r.tacho_limit = 360;
  const Bytes frame{0x0C, 0x00, 0x80, 0x04, 0x00, 0x4B, 0x07, 0x01,
                    0x00, 0x20, 0x68, 0x01, 0x00, 0x00};
  EXPECT_EQ(FrameBluetooth(EncodeSetOutputState(r, ReplyMode::kNotWanted)), frame);
  auto decoded = DecodeSetOutputState(std::span(frame).subspan(4));
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(*decoded, r);
  EXPECT_EQ(EncodeSetOutputState(r, ReplyMode::kWanted)[0], 0x00);
  // Negative power is a two's-complement s8.
  r.power = -75;
  EXPECT_EQ(EncodeSetOutputState(r, ReplyMode::kNotWanted)[3], 0xB5);
}

TEST(DirectCommandTest, GetOutputStateVectors) {
  EXPECT_EQ(FrameBluetooth(EncodeGetOutputState(0)), (Bytes{0x03, 0x00, 0x00, 0x06, 0x00}));
  const Bytes frame{0x19, 0x00, 0x02, 0x06, 0x00, 0x00, 0x00, 0x07, 0x01, 0x00, 0x00,
                    0x68, 0x01, 0x00, 0x00, 0x68, 0x01, 0x00, 0x00, 0x68, 0x01, 0x00,
                    0x00, 0x68, 0x01, 0x00, 0x00};
  BluetoothFrameParser parser;
  parser.Feed(frame);
  auto telegram = parser.Next();
  ASSERT_TRUE(telegram.has_value());
  ASSERT_EQ(telegram->size(), kGetOutputStateReplyBytes);
  auto s = DecodeGetOutputStateReply(*telegram);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->port, 0);
  EXPECT_EQ(s->power, 0);
  EXPECT_EQ(s->mode, 0x07);
  EXPECT_EQ(s->regulation_mode, kRegulationMotorSpeed);
  EXPECT_EQ(s->turn_ratio, 0);
  EXPECT_EQ(s->run_state, kRunStateIdle);
  EXPECT_EQ(s->tacho_limit, 360u);
  EXPECT_EQ(s->tacho_count, 360);
  EXPECT_EQ(s->block_tacho_count, 360);
  EXPECT_EQ(s->rotation_count, 360);
  EXPECT_EQ(FrameBluetooth(EncodeGetOutputStateReply(0x00, *s)), frame);
}

TEST(DirectCommandTest, NegativeTachoCountsDecode) {
  OutputState s;
  s.port = 2;
  s.tacho_count = -1234567;
  s.block_tacho_count = -1;
  s.rotation_count = 42;
  auto back = DecodeGetOutputStateReply(EncodeGetOutputStateReply(0x00, s));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, s);
}

TEST(DirectCommandTest, ResetMotorPositionVectors) {
  EXPECT_EQ(FrameBluetooth(EncodeResetMotorPosition({0, true}, ReplyMode::kWanted)),
            (Bytes{0x04, 0x00, 0x00, 0x0A, 0x00, 0x01}));
  const Bytes reply{0x02, 0x0A, 0x00};
  EXPECT_EQ(FrameBluetooth(reply), (Bytes{0x03, 0x00, 0x02, 0x0A, 0x00}));
  EXPECT_TRUE(DecodeStatusReply(kResetMotorPosition, reply).ok());
  auto decoded = DecodeResetMotorPosition(Bytes{0x00, 0x01});
  ASSERT_TRUE(decoded.has_value());
  EXPECT_TRUE(decoded->relative);
}

TEST(DirectCommandTest, SetInputModeVector) {
  const Bytes frame{0x05, 0x00, 0x80, 0x05, 0x03, 0x0B, 0x00};
  EXPECT_EQ(FrameBluetooth(EncodeSetInputMode({3, kSensorLowSpeed9V, kSensorModeRaw},
                                              ReplyMode::kNotWanted)),
            frame);
  auto decoded = DecodeSetInputMode(std::span(frame).subspan(4));
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(*decoded, (SetInputModeRequest{3, kSensorLowSpeed9V, kSensorModeRaw}));
}

TEST(DirectCommandTest, LsWriteVectors) {
  EXPECT_EQ(FrameBluetooth(EncodeLsWrite({3, {0x02, 0x42}, 1}, ReplyMode::kWanted)),
            (Bytes{0x07, 0x00, 0x00, 0x0F, 0x03, 0x02, 0x01, 0x02, 0x42}));
  const Bytes single_shot{0x08, 0x00, 0x00, 0x0F, 0x03, 0x03, 0x00, 0x02, 0x41, 0x01};
  EXPECT_EQ(FrameBluetooth(EncodeLsWrite({3, {0x02, 0x41, 0x01}, 0}, ReplyMode::kWanted)),
            single_shot);
  auto decoded = DecodeLsWrite(std::span(single_shot).subspan(4));
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(*decoded, (LsWriteRequest{3, {0x02, 0x41, 0x01}, 0}));
  EXPECT_TRUE(DecodeStatusReply(kLsWrite, Bytes{0x02, 0x0F, 0x00}).ok());
  // txLen that does not match the bytes that follow is refused.
  EXPECT_FALSE(DecodeLsWrite(Bytes{0x03, 0x03, 0x00, 0x02, 0x41}).has_value());
}

TEST(DirectCommandTest, LsGetStatusVectors) {
  EXPECT_EQ(FrameBluetooth(EncodeLsGetStatus(3)), (Bytes{0x03, 0x00, 0x00, 0x0E, 0x03}));
  const Bytes pending{0x02, 0x0E, 0x20, 0x00};
  EXPECT_EQ(FrameBluetooth(pending), (Bytes{0x04, 0x00, 0x02, 0x0E, 0x20, 0x00}));
  EXPECT_EQ(EncodeLsGetStatusReply(kStatusPending, 0), pending);
  auto p = DecodeLsGetStatusReply(pending);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code, ErrorCode::kDevice);
  EXPECT_EQ(p.error().message,
            "NXT LSGETSTATUS failed: pending communication transaction in progress (status 0x20)");
  auto ready = DecodeLsGetStatusReply(Bytes{0x02, 0x0E, 0x00, 0x01});
  ASSERT_TRUE(ready.ok());
  EXPECT_EQ(*ready, 1);
}

TEST(DirectCommandTest, LsReadVectors) {
  EXPECT_EQ(FrameBluetooth(EncodeLsRead(3)), (Bytes{0x03, 0x00, 0x00, 0x10, 0x03}));
  Bytes frame{0x14, 0x00, 0x02, 0x10, 0x00, 0x01, 0x78};
  frame.resize(2 + kLsReadReplyBytes, 0x00);  // 15 pad bytes
  const Bytes data{0x78};
  EXPECT_EQ(FrameBluetooth(EncodeLsReadReply(0x00, data)), frame);
  auto read = DecodeLsReadReply(std::span(frame).subspan(2));
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(*read, data);  // 120 cm
}

TEST(DirectCommandTest, GetInputValuesRoundTrip) {
  EXPECT_EQ(EncodeGetInputValues(1), (Bytes{0x00, 0x07, 0x01}));
  InputValues v{1, true, false, kSensorLowSpeed9V, kSensorModeRaw, 1023, 512, -3, 7};
  const auto reply = EncodeGetInputValuesReply(0x00, v);
  ASSERT_EQ(reply.size(), kGetInputValuesReplyBytes);
  auto back = DecodeGetInputValuesReply(reply);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, v);
}

TEST(DirectCommandTest, SystemCommandsRoundTrip) {
  EXPECT_EQ(EncodeGetFirmwareVersion(), (Bytes{0x01, 0x88}));
  EXPECT_EQ(EncodeGetDeviceInfo(), (Bytes{0x01, 0x9B}));
  const FirmwareVersion fw{124, 1, 31, 1};
  const auto fw_reply = EncodeGetFirmwareVersionReply(0x00, fw);
  EXPECT_EQ(fw_reply, (Bytes{0x02, 0x88, 0x00, 124, 1, 31, 1}));
  auto fw_back = DecodeGetFirmwareVersionReply(fw_reply);
  ASSERT_TRUE(fw_back.ok());
  EXPECT_EQ(*fw_back, fw);

  DeviceInfo info{"NXT", {0x00, 0x16, 0x53, 0x01, 0x02, 0x03, 0x00}, 0, 81920};
  const auto info_reply = EncodeGetDeviceInfoReply(0x00, info);
  ASSERT_EQ(info_reply.size(), kGetDeviceInfoReplyBytes);
  EXPECT_EQ(info_reply[3], 'N');
  EXPECT_EQ(info_reply[6], 0x00);  // NUL-padded name
  EXPECT_EQ(info_reply[18], 0x00);
  EXPECT_EQ(info_reply[19], 0x16);
  auto info_back = DecodeGetDeviceInfoReply(info_reply);
  ASSERT_TRUE(info_back.ok());
  EXPECT_EQ(*info_back, info);
}

TEST(DirectCommandTest, UnknownOpcodeReplyIsNamedError) {
  const Bytes reply = EncodeStatusReply(0x42, kStatusUnknownCommand);
  EXPECT_EQ(reply, (Bytes{0x02, 0x42, 0xBE}));
  auto s = DecodeStatusReply(0x42, reply);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "NXT opcode 0x42 failed: unknown command opcode (status 0xBE)");
  // A padded reply with an error status is the status error, not a length error.
  auto padded = DecodeGetOutputStateReply(EncodeGetOutputStateReply(kStatusOutOfRange, {}));
  ASSERT_FALSE(padded.ok());
  EXPECT_EQ(padded.error().message,
            "NXT GETOUTPUTSTATE failed: data contains out-of-range values (status 0xC0)");
}

TEST(DirectCommandTest, EveryStatusHasAName) {
  const std::uint8_t codes[] = {0x20, 0x40, 0xBD, 0xBE, 0xBF, 0xC0, 0xDD, 0xDE, 0xDF,
                                0xE0, 0xEC, 0xED, 0xEE, 0xEF, 0xF0, 0xFB, 0xFF, 0x87};
  for (std::uint8_t c : codes) EXPECT_STRNE(StatusMeaning(c), "unknown status") << int(c);
  EXPECT_STREQ(StatusMeaning(0x55), "unknown status");
  EXPECT_EQ(StatusError(kLsRead, kStatusBusError).message,
            "NXT LSREAD failed: communication bus error (status 0xDD)");
  EXPECT_EQ(StatusError(kLsWrite, kStatusChannelBusy).code, ErrorCode::kDevice);
}

TEST(DirectCommandTest, RepliesAreCheckedForTypeOpcodeAndLength) {
  auto wrong_type = DecodeStatusReply(kLsWrite, Bytes{0x00, 0x0F, 0x00});
  ASSERT_FALSE(wrong_type.ok());
  EXPECT_EQ(wrong_type.error().code, ErrorCode::kProtocol);
  auto wrong_opcode = DecodeStatusReply(kLsWrite, Bytes{0x02, 0x05, 0x00});
  ASSERT_FALSE(wrong_opcode.ok());
  EXPECT_EQ(wrong_opcode.error().message, "NXT answered SETINPUTMODE to LSWRITE");
  auto short_reply = DecodeGetBatteryLevelReply(Bytes{0x02, 0x0B, 0x00, 0xD2});
  ASSERT_FALSE(short_reply.ok());
  EXPECT_EQ(short_reply.error().message, "NXT GETBATTERYLEVEL reply has 4 bytes, expected 5");
}

TEST(BluetoothFrameTest, ParserReassemblesBytePieces) {
  Bytes stream = FrameBluetooth(Bytes{0x02, 0x0B, 0x00, 0xD2, 0x1E});
  const Bytes second = FrameBluetooth(Bytes{0x02, 0x0D, 0x00, 0xC0, 0x27, 0x09, 0x00});
  stream.insert(stream.end(), second.begin(), second.end());
  BluetoothFrameParser parser;
  std::vector<Bytes> out;
  for (std::uint8_t b : stream) {
    parser.Feed(std::span(&b, 1));
    while (auto t = parser.Next()) out.push_back(*t);
  }
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], (Bytes{0x02, 0x0B, 0x00, 0xD2, 0x1E}));
  EXPECT_EQ(out[1][1], 0x0D);
  EXPECT_EQ(parser.buffered(), 0u);
}

TEST(BluetoothFrameTest, LengthIsLittleEndianAndZeroFramesAreSkipped) {
  Bytes big(300, 0xAA);
  const auto frame = FrameBluetooth(big);
  EXPECT_EQ(frame[0], 0x2C);
  EXPECT_EQ(frame[1], 0x01);
  BluetoothFrameParser parser;
  parser.Feed(Bytes{0x00, 0x00});
  parser.Feed(frame);
  auto t = parser.Next();
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->size(), 300u);
}

}  // namespace
}  // namespace nxtmap::nxt
