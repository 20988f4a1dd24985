#include "server/app/host/host_state.h"

namespace nxtmap::host {

HostPhase CurrentPhase(const HostState& state) {
  std::lock_guard lock(state.mu);
  return state.phase;
}

void EnterPhase(HostState& state, HostSink& sink, HostPhase phase) {
  {
    std::lock_guard lock(state.mu);
    state.phase = phase;
  }
  sink.OnPhase(phase);
}

}  // namespace nxtmap::host
