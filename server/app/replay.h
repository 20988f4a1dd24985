#pragma once
// Replaying a recorded session (nxtmap-replay): the config and seed from the log, a
// ReplayRobot answering from the logged replies, and the same session core and outputs as
// the live run, so map.pgm (and map.yaml, odometry_map.*, trajectory.csv) come out byte
// for byte the same. In a simulated session the world named in the log is loaded for the
// scores and the picture's outline (skipped, with a note, when it cannot be found).

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "common/result.h"
#include "server/app/session_core.h"

namespace nxtmap::app {

// An error when the log cannot be read or holds no config; otherwise how the replayed
// session ended (the same as the live one: finished, stopped, link lost...).
Result<RunSummary> ReplaySessionLog(const std::string& log_path, const std::string& out_dir,
                                    RunObserver* observer = nullptr);

struct ReplayOptions {
  RunObserver* observer = nullptr;  // may be null
  const std::atomic<bool>* stop = nullptr;  // may be null: ends the replay before a request
  std::string program = "nxtmap-replay 0.1.0";  // metrics.json's "program"
  // Optional: called with the core's inputs just before the run, and the world (null when
  // none), e.g. to set CoreInputs::make_observer and before_step (the GUI).
  std::function<void(CoreInputs& in, const std::shared_ptr<const sim::World>& world)> prepare;
};
Result<RunSummary> ReplaySessionLog(const std::string& log_path, const std::string& out_dir,
                                    const ReplayOptions& options);

}  // namespace nxtmap::app
