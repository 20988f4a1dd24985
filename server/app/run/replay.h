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
#include "server/app/run/session_core.h"

namespace nxtmap::app {

// An error when the log cannot be read or holds no config; otherwise how the replayed
// session ended (the same as the live one: finished, stopped, link lost...).
Result<RunSummary> ReplaySessionLog(const std::string& log_path, const std::string& out_dir,
                                    RunObserver* observer = nullptr);

// Where a replay is, just before one of its session's steps (each Step makes one robot
// request: a move, a pose query or a whole sweep), for pacing and progress (the GUI).
struct ReplayStep {
  int index = 0;  // the log's commands replayed so far: 0 before the first step
  int total = 0;  // the log's commands (resent copies after a reconnect count too)
  // When the live session sent the command this step replays, and the log's last frame, in
  // seconds since the log was opened.
  double log_time_s = 0.0;
  double log_end_s = 0.0;
  // The same two moments on the robot's clock (the simulator's, else the server's since the
  // session started: session_log.h SweepNote), which the log has after every sweep: exact
  // at the sweeps, interpolated by log time between them, from 0 at the first command.
  // A simulated session run as fast as possible has its time here, not in log_time_s.
  double robot_time_s = 0.0;
  double robot_end_s = 0.0;
};

struct ReplayOptions {
  RunObserver* observer = nullptr;  // may be null
  const std::atomic<bool>* stop = nullptr;  // may be null: ends the replay before a request
  std::string program = "nxtmap-replay 0.1.0";  // metrics.json's "program"
  // Optional: called with the core's inputs just before the run, and the world (null when
  // none), e.g. to set CoreInputs::make_observer and before_step (the GUI).
  std::function<void(CoreInputs& in, const std::shared_ptr<const world::World>& world)> prepare;
  // Optional: called before every step (before the before_step `prepare` may have set, and
  // `stop` read again after both); it may wait, e.g. to pace or pause the replay. It only
  // watches: the replay's steps and outputs are the same with or without it.
  std::function<void(const ReplayStep& step)> before_step;
};
Result<RunSummary> ReplaySessionLog(const std::string& log_path, const std::string& out_dir,
                                    const ReplayOptions& options);

}  // namespace nxtmap::app
