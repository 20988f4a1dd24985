#include "server/app/host/host_phase.h"

namespace nxtmap::host {

const char* ToString(HostPhase phase) {
  switch (phase) {
    case HostPhase::kIdle: return "disconnected";
    case HostPhase::kConnecting: return "connecting";
    case HostPhase::kConnected: return "connected";
    case HostPhase::kRunning: return "running";
    case HostPhase::kPaused: return "paused";
    case HostPhase::kStopping: return "stopping";
    case HostPhase::kReplaying: return "replaying";
  }
  return "?";
}

}  // namespace nxtmap::host
