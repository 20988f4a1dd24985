#pragma once
// Replaying a recorded session (nxtmap-replay): the config and seed from the log, a
// ReplayRobot answering from the logged replies, and the same session core and outputs as
// the live run, so map.pgm (and map.yaml, odometry_map.*, trajectory.csv) come out byte
// for byte the same. In a simulated session the world named in the log is loaded for the
// scores and the picture's outline (skipped, with a note, when it cannot be found).

#include <string>

#include "common/result.h"
#include "server/app/session_runner.h"

namespace nxtmap::app {

// An error when the log cannot be read or holds no config; otherwise how the replayed
// session ended (the same as the live one: finished, stopped, link lost...).
Result<RunSummary> ReplaySessionLog(const std::string& log_path, const std::string& out_dir,
                                    RunObserver* observer = nullptr);

}  // namespace nxtmap::app
