#pragma once
// A session continued from an earlier one's session.log (--continue; server/app/README.md
// "Continuing a session"). It runs the earlier session's config and seed as its log records
// them (logged_config.h) and replays that log to its end, which rebuilds exactly the maps,
// particles, exploration state and generator state the earlier session had; from there the
// live robot goes on (replay_then_live_robot.h), aligned to the odometry pose the log last
// reported and, in simulation, placed where the log last saw the robot (log_end_pose.h).
// The new session.log carries the earlier log's records, a continue record and the new
// link's records (session_log.h WriteContinuation), so nxtmap-replay rebuilds the continued
// session's maps from it alone. The earlier session's folder is never written.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/result.h"
#include "server/app/formats/session_log.h"
#include "server/app/robot/log_end_pose.h"
#include "server/app/robot/replay_robot.h"
#include "server/app/robot/replay_then_live_robot.h"
#include "server/app/run/app_config.h"
#include "server/app/run/session_core.h"
#include "server/app/run/session_runner.h"

namespace nxtmap::app {

// --config, --seed and --particles have no place beside --continue: the continued session
// must run the earlier one's config and seed, or the replay of its log would diverge.
// Refused (kInvalidArgument) naming the flag; Ok without options.continue_log.
Status CheckContinueOptions(const RunOptions& options);

class Continuation {
 public:
  // Reads `log_path` and checks it as a replay would: its config record and its frames. An
  // error names the file (and the line, for a bad record).
  static Result<std::unique_ptr<Continuation>> Load(const std::string& log_path);
  // For a run with options.continue_log: the options checked (CheckContinueOptions, and an
  // --out that is not the earlier session's folder: CheckOutDir), the log loaded, and a line
  // to `info` (may be empty) when the earlier session had finished (EarlierEndNote).
  static Result<std::unique_ptr<Continuation>> ForRun(const RunOptions& options,
                                                      const std::function<void(const std::string&)>& info);

  const SessionLog& log() const { return log_; }
  // The earlier session's config, as its log records it.
  const AppConfig& config() const { return config_; }
  // A line for the user when the earlier session had nothing left to do (it finished), else empty.
  std::string EarlierEndNote() const;
  // Where a simulated robot starts: the log's last truth carried on by the odometry after it,
  // else its last odometry pose (kept in the maps' frame by the synchronisations), else none.
  std::optional<Pose2> SimStart() const;

  // Refuses an `out_dir` that is the earlier session's folder (empty: a fresh folder, fine).
  Status CheckOutDir(const std::string& out_dir) const;
  // The new log's records after its header: the earlier log's config record, its other
  // records, and the continue record (with `sim_start` in simulation).
  Status WriteLogStart(SessionLogWriter& log, std::optional<Pose2> sim_start) const;

  // Turns `in`, a live session's inputs on its robot (LiveRobot::SessionInputs), into the
  // continued session's: its robot replays this log and then goes on with in.robot
  // (`keep_alive` polled before every replayed request), its stop is that robot's to honour
  // (replay_then_live_robot.h), the sweep notes of the sweeps it replays are this log's (not
  // written again), and its robot time runs on from the earlier session's. `on_switch` is
  // called when the log has ended, before the live robot is sent anything. Call once; this
  // must outlive the session.
  void Continue(CoreInputs& in, std::function<void()> keep_alive, std::function<void()> on_switch);
  // After the session: whether it went on with the live robot.
  bool went_live() const { return robot_ != nullptr && robot_->live(); }
  // After the session: when it never went live, its summary's message (and metrics' message)
  // says so: the earlier session had finished, or this one ended while replaying.
  void NoteInSummary(RunSummary& summary) const;

 private:
  Continuation() = default;

  std::string log_path_;
  SessionLog log_;
  AppConfig config_;
  std::optional<ReplayRobot> replay_;
  LogEndPose end_;
  std::unique_ptr<ReplayThenLiveRobot> robot_;
  double replayed_time_s_ = 0.0;  // the robot's time at the last sweep replayed
  double live_time_at_switch_s_ = 0.0;
};

}  // namespace nxtmap::app
