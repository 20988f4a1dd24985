#pragma once
// For tests and tools that ask what the server sent the robot: the messages of a session
// log's outgoing frames, in order (each frame's header type; corrupt frames left out).

#include <string>
#include <vector>

#include "protocol/frame_parser.h"
#include "protocol/messages.h"
#include "server/app/formats/session_log.h"

namespace nxtmap::gui::testing {

// The types of the frames the server sent in the session log at `path`; empty when the
// log cannot be read (a test then fails on what it expected).
inline std::vector<protocol::MessageType> SentMessageTypes(const std::string& path) {
  std::vector<protocol::MessageType> types;
  const Result<app::SessionLog> log = app::ReadSessionLog(path);
  if (!log.ok()) return types;
  for (const app::LoggedFrame& f : log->frames) {
    if (f.direction != protocol::FrameDirection::kOutgoing) continue;
    protocol::FrameParser parser;
    parser.Feed(f.bytes);
    for (std::optional<protocol::Frame> frame = parser.Next(); frame; frame = parser.Next()) {
      if (const auto type = protocol::ToMessageType(frame->header.type)) types.push_back(*type);
    }
  }
  return types;
}

inline bool SentA(const std::string& path, protocol::MessageType type) {
  for (protocol::MessageType t : SentMessageTypes(path)) {
    if (t == type) return true;
  }
  return false;
}

}  // namespace nxtmap::gui::testing
