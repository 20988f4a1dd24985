#pragma once
// The phases of a SessionHost (session_host.h): one link at a time, from its opening to its
// end, or one replay.

namespace nxtmap::host {

enum class HostPhase {
  kIdle,        // no link
  kConnecting,  // opening the link and handshaking
  kConnected,   // link up, no session yet
  kRunning,     // a session is running
  kPaused,      // a session is paused between two robot requests
  kStopping,    // a stop was requested; the robot's command ends, then everything is saved
  kReplaying,   // a session log is being replayed
};

// For people: "disconnected", "connecting", "connected", "running", ...
const char* ToString(HostPhase phase);

}  // namespace nxtmap::host
