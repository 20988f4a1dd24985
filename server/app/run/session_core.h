#pragma once
// The part of a session run shared by the live server (session_runner.h) and the replay
// (nxtmap-replay): given a Robot, run the Session to its end with the outputs attached,
// then write the final outputs and metrics.json. Live and replay thus write their maps
// through the same code, which is what makes a replay reproduce map.pgm byte for byte.
// metrics.json is written (atomically) when the session starts and after every sweep, with
// `end: running`, the counts and times so far and no scores, and at the end in full, so a
// crash at any moment leaves a complete file.

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "common/world/world.h"
#include "server/app/run/app_config.h"
#include "server/app/formats/session_log.h"
#include "server/app/run/session_outputs.h"
#include "server/app/run/session_runner.h"

namespace nxtmap::app {

struct CoreInputs {
  AppConfig config;
  Robot* robot = nullptr;             // required
  const world::World* world = nullptr;  // simulated runs: scores and the truth outline
  OutputPaths paths;
  SessionLogWriter* log = nullptr;  // live runs: sweep notes and the end record
  // The robot's time and, in simulation, the truth after sweep `index`.
  std::function<SweepNote(int index)> note_for_sweep;
  // Optional: false for a sweep whose note `log` holds already (a continued session's log
  // carries the notes of the sweeps it replays). Default: every note is written.
  std::function<bool(int index)> log_sweep_note;
  // The robot's time now (progress lines).
  std::function<double()> robot_time_s;
  const std::atomic<bool>* stop = nullptr;
  RunObserver* observer = nullptr;
  nlohmann::json metrics_base;  // fields of metrics.json known beforehand
  // Optional: adds what the caller knows to every metrics.json written (a live run: the
  // link's statistics). Called on the session's thread.
  std::function<void(nlohmann::json& metrics)> add_metrics;
  // Optional, for a watcher that needs more than snapshots (the GUI: every map's grid and
  // the session's events). Called once the Session exists; the observer it returns is
  // attached after the outputs, is given the initial snapshot, and lives until the run ends.
  std::function<std::unique_ptr<SessionObserver>(const Session& session)> make_observer;
  // Optional: called before every Session::Step (and `stop` read again after it), e.g. to
  // hold the session while the user has paused it, keeping the link alive.
  std::function<void()> before_step;
};

// Runs the session to its end; never fails before the session ran (errors are outputs
// that could not be written: RunEnd::kFailed).
RunSummary RunSessionCore(const CoreInputs& in);

// The CPU time of the whole process and of the calling thread, in seconds.
double ProcessCpuSeconds();
double ThreadCpuSeconds();

}  // namespace nxtmap::app
