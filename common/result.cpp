#include "common/result.h"

namespace nxtmap {

const char* ToString(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument: return "invalid argument";
    case ErrorCode::kNotFound: return "not found";
    case ErrorCode::kTimeout: return "timeout";
    case ErrorCode::kDisconnected: return "disconnected";
    case ErrorCode::kIo: return "i/o error";
    case ErrorCode::kProtocol: return "protocol error";
    case ErrorCode::kUnsupported: return "unsupported";
    case ErrorCode::kDevice: return "device error";
    case ErrorCode::kCancelled: return "cancelled";
    case ErrorCode::kInternal: return "internal error";
  }
  return "unknown error";
}

std::string Error::ToString() const { return std::string(nxtmap::ToString(code)) + ": " + message; }

}  // namespace nxtmap
