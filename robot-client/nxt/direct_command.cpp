#include "robot-client/nxt/direct_command.h"

#include <cstdio>

namespace nxtmap::nxt {

std::string HexByte(std::uint8_t b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", b);
  return buf;
}

std::string OpcodeName(std::uint8_t opcode) {
  switch (opcode) {
    case kPlayTone: return "PLAYTONE";
    case kSetOutputState: return "SETOUTPUTSTATE";
    case kSetInputMode: return "SETINPUTMODE";
    case kGetOutputState: return "GETOUTPUTSTATE";
    case kGetInputValues: return "GETINPUTVALUES";
    case kResetMotorPosition: return "RESETMOTORPOSITION";
    case kGetBatteryLevel: return "GETBATTERYLEVEL";
    case kStopSoundPlayback: return "STOPSOUNDPLAYBACK";
    case kKeepAlive: return "KEEPALIVE";
    case kLsGetStatus: return "LSGETSTATUS";
    case kLsWrite: return "LSWRITE";
    case kLsRead: return "LSREAD";
    case kGetCurrentProgramName: return "GETCURRENTPROGRAMNAME";
    case kGetFirmwareVersion: return "GETFIRMWAREVERSION";
    case kGetDeviceInfo: return "GETDEVICEINFO";
    default: return "opcode " + HexByte(opcode);
  }
}

const char* StatusMeaning(std::uint8_t status) {
  switch (status) {
    case kStatusSuccess: return "success";
    case kStatusPending: return "pending communication transaction in progress";
    case kStatusMailboxEmpty: return "specified mailbox queue is empty";
    case kStatusRequestFailed: return "request failed";
    case kStatusUnknownCommand: return "unknown command opcode";
    case kStatusInsanePacket: return "insane packet";
    case kStatusOutOfRange: return "data contains out-of-range values";
    case kStatusBusError: return "communication bus error";
    case kStatusNoFreeMemory: return "no free memory in communication buffer";
    case kStatusChannelInvalid: return "specified channel/connection is not valid";
    case kStatusChannelBusy: return "specified channel/connection not configured or busy";
    case kStatusNoActiveProgram: return "no active program";
    case kStatusIllegalSize: return "illegal size specified";
    case kStatusIllegalMailbox: return "illegal mailbox queue ID";
    case kStatusInvalidField: return "attempted to access invalid field of a structure";
    case kStatusBadInputOutput: return "bad input or output specified";
    case kStatusInsufficientMemory: return "insufficient memory available";
    case kStatusBadArguments: return "bad arguments";
    default:
      if (status >= 0x81 && status <= 0x93) return "system command (file system) error";
      return "unknown status";
  }
}

Error StatusError(std::uint8_t opcode, std::uint8_t status) {
  return MakeError(ErrorCode::kDevice, "NXT " + OpcodeName(opcode) + " failed: " +
                                           StatusMeaning(status) + " (status " +
                                           HexByte(status) + ")");
}

}  // namespace nxtmap::nxt
