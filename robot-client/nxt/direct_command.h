#pragma once
// LEGO NXT direct commands: telegram types, opcodes, constants and status codes, as in
// docs/nxt.md §1.2-1.5 (firmware c_cmd.c / c_cmd.iom, LEGO BDK appendices).
// A telegram is `type opcode parameters...`; a reply is `0x02 opcode status payload...`.
// Request and reply layouts live in requests.h and replies.h; the Bluetooth length prefix
// in bluetooth_frame.h.

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/result.h"

namespace nxtmap::nxt {

// Byte 0 of a telegram (docs/nxt.md §1.2). Bit 7 set: no reply wanted.
inline constexpr std::uint8_t kDirectCommand = 0x00;
inline constexpr std::uint8_t kSystemCommand = 0x01;
inline constexpr std::uint8_t kReplyTelegram = 0x02;
inline constexpr std::uint8_t kDirectCommandNoReply = 0x80;
inline constexpr std::uint8_t kSystemCommandNoReply = 0x81;
inline constexpr std::uint8_t kNoReplyBit = 0x80;

// Direct opcodes (docs/nxt.md §1.4; only those a mapping robot and the virtual brick use).
inline constexpr std::uint8_t kPlayTone = 0x03;
inline constexpr std::uint8_t kSetOutputState = 0x04;
inline constexpr std::uint8_t kSetInputMode = 0x05;
inline constexpr std::uint8_t kGetOutputState = 0x06;
inline constexpr std::uint8_t kGetInputValues = 0x07;
inline constexpr std::uint8_t kResetMotorPosition = 0x0A;
inline constexpr std::uint8_t kGetBatteryLevel = 0x0B;
inline constexpr std::uint8_t kStopSoundPlayback = 0x0C;
inline constexpr std::uint8_t kKeepAlive = 0x0D;
inline constexpr std::uint8_t kLsGetStatus = 0x0E;
inline constexpr std::uint8_t kLsWrite = 0x0F;
inline constexpr std::uint8_t kLsRead = 0x10;
inline constexpr std::uint8_t kGetCurrentProgramName = 0x11;
// System opcodes (sent with type 0x01).
inline constexpr std::uint8_t kGetFirmwareVersion = 0x88;
inline constexpr std::uint8_t kGetDeviceInfo = 0x9B;

// Status bytes (docs/nxt.md §1.3).
inline constexpr std::uint8_t kStatusSuccess = 0x00;
inline constexpr std::uint8_t kStatusPending = 0x20;
inline constexpr std::uint8_t kStatusMailboxEmpty = 0x40;
inline constexpr std::uint8_t kStatusRequestFailed = 0xBD;
inline constexpr std::uint8_t kStatusUnknownCommand = 0xBE;
inline constexpr std::uint8_t kStatusInsanePacket = 0xBF;
inline constexpr std::uint8_t kStatusOutOfRange = 0xC0;
inline constexpr std::uint8_t kStatusBusError = 0xDD;
inline constexpr std::uint8_t kStatusNoFreeMemory = 0xDE;
inline constexpr std::uint8_t kStatusChannelInvalid = 0xDF;
inline constexpr std::uint8_t kStatusChannelBusy = 0xE0;
inline constexpr std::uint8_t kStatusNoActiveProgram = 0xEC;
inline constexpr std::uint8_t kStatusIllegalSize = 0xED;
inline constexpr std::uint8_t kStatusIllegalMailbox = 0xEE;
inline constexpr std::uint8_t kStatusInvalidField = 0xEF;
inline constexpr std::uint8_t kStatusBadInputOutput = 0xF0;
inline constexpr std::uint8_t kStatusInsufficientMemory = 0xFB;
inline constexpr std::uint8_t kStatusBadArguments = 0xFF;

// Output ports (motors) and input ports (sensors 1-4 are 0-3), docs/nxt.md §1.5.
inline constexpr std::uint8_t kOutputPortA = 0;
inline constexpr std::uint8_t kOutputPortB = 1;
inline constexpr std::uint8_t kOutputPortC = 2;
inline constexpr std::uint8_t kOutputPortAll = 0xFF;  // SETOUTPUTSTATE only
inline constexpr std::uint8_t kOutputPortCount = 3;
inline constexpr std::uint8_t kInputPortCount = 4;

// Output mode bit flags, regulation modes and run states.
inline constexpr std::uint8_t kModeCoast = 0x00;
inline constexpr std::uint8_t kModeMotorOn = 0x01;
inline constexpr std::uint8_t kModeBrake = 0x02;
inline constexpr std::uint8_t kModeRegulated = 0x04;
inline constexpr std::uint8_t kRegulationIdle = 0x00;
inline constexpr std::uint8_t kRegulationMotorSpeed = 0x01;
inline constexpr std::uint8_t kRegulationMotorSync = 0x02;
inline constexpr std::uint8_t kRunStateIdle = 0x00;
inline constexpr std::uint8_t kRunStateRampUp = 0x10;
inline constexpr std::uint8_t kRunStateRunning = 0x20;
inline constexpr std::uint8_t kRunStateRampDown = 0x40;

// Sensor types and modes used here.
inline constexpr std::uint8_t kSensorNone = 0x00;
inline constexpr std::uint8_t kSensorLowSpeed = 0x0A;
inline constexpr std::uint8_t kSensorLowSpeed9V = 0x0B;
inline constexpr std::uint8_t kSensorModeRaw = 0x00;

// Telegram size limit (BDK: 64 bytes including the type byte, excluding the BT length).
inline constexpr std::size_t kMaxTelegramBytes = 64;
// Low-speed (I2C) transfers carry at most 16 bytes each way (LSWRITE, LSREAD).
inline constexpr std::size_t kMaxLowSpeedBytes = 16;

inline bool WantsReply(std::uint8_t type) { return (type & kNoReplyBit) == 0; }

// "SETOUTPUTSTATE", "GETFIRMWAREVERSION", ... or "opcode 0x42" for others.
std::string OpcodeName(std::uint8_t opcode);

// The firmware's meaning of a status byte, e.g. "pending communication transaction in
// progress" for 0x20; "unknown status" for codes not in docs/nxt.md §1.3.
const char* StatusMeaning(std::uint8_t status);

// The error a non-zero status becomes: ErrorCode::kDevice with a message naming the
// command, the meaning and the code, e.g.
// "NXT LSREAD failed: communication bus error (status 0xDD)".
Error StatusError(std::uint8_t opcode, std::uint8_t status);

// "0x2A"
std::string HexByte(std::uint8_t b);

}  // namespace nxtmap::nxt
