#pragma once
// Internal to nxtmap_protocol (not for its users): the pieces the Connection, the request
// helpers and the handshake build their error messages from, so the same thing is worded
// the same way everywhere.

#include <chrono>
#include <string>

#include "common/clock.h"
#include "common/duration_text.h"
#include "common/result.h"
#include "protocol/messages.h"

namespace nxtmap::protocol::detail {

// The robot answered `command` with ERROR `e`: a kDevice error naming both.
inline Error RefusedError(MessageType command, const ErrorMessage& e) {
  return MakeError(ErrorCode::kDevice, std::string("robot refused ") + ToString(command) + " (" +
                                           ToString(e.kind) + "): " + e.text);
}

}  // namespace nxtmap::protocol::detail
