#pragma once
// A SessionHost's replay of a session log, run on the host's thread (session_host.h):
// app::ReplaySessionLog (server/app/run/replay.h) itself, so the same steps and outputs as
// the live session, with a view's hooks and the gate (replay_gate.h) before every step. A
// seek back ends the run and replays again from the log's start (the replay is
// deterministic).

#include <string>

#include "server/app/host/host_sink.h"
#include "server/app/host/replay_gate.h"

namespace nxtmap::host {

// Returns when the replay ended, its outputs written to `out_dir` and its summary sent, or
// when the log could not be replayed (reported as a log line); the caller enters kIdle.
void RunReplay(const std::string& log_path, const std::string& out_dir, ReplayGate& gate, HostSink& sink);

}  // namespace nxtmap::host
