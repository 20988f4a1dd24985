#pragma once
// A SessionHost's live connection, run on the host's thread (session_host.h): opens the
// robot (sim:WORLD in process, or a transport endpoint), the output folder and its
// session.log, and handshakes, as the headless server does
// (server/app/run/session_runner.cpp); then keeps the link alive until Start runs one
// session on it or Disconnect (or a stop) closes it. A session's end closes the link too: a
// new session starts from a new connection, as the robot must start at its start pose.

#include "server/app/host/host_sink.h"
#include "server/app/host/host_state.h"
#include "server/app/run/session_runner.h"

namespace nxtmap::host {

// Enters kConnected once the handshake is done, and kRunning (or kPaused) when the session
// starts; returns when the link is closed, its outputs written and the last LinkReport
// (closed) sent. Failures are reported to `sink` as log lines; the caller enters kIdle.
void RunLiveConnection(app::RunOptions options, HostState& state, HostSink& sink);

}  // namespace nxtmap::host
