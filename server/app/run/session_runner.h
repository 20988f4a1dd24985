#pragma once
// A whole mapping session from options to saved outputs (docs/algorithms.md "Session flow"):
// the headless program runs one on its main thread; the GUI runs one on a worker thread
// and watches it through a RunObserver. Steps: load the config (--config, then --seed and
// --particles on top), claim the output folder, open the robot (sim:WORLD in process, or a
// transport endpoint), handshake, write the held session log, run the Session until it
// finishes, the link is lost, the robot fails or a stop is requested, then stop the robot
// and write everything (session_outputs.h).

#include <atomic>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/clock.h"
#include "common/result.h"
#include "server/app/robot/protocol_robot.h"
#include "server/app/run/output_folder.h"
#include "server/session/session.h"

namespace nxtmap::app {

struct RunOptions {
  std::string robot;                  // endpoint URI: tcp://, serial://, rfcomm://, sim:WORLD
  std::string config_path;            // YAML session config; empty: the defaults
  std::optional<std::uint64_t> seed;  // overrides the config's seed
  std::optional<int> particles;       // overrides mapping.particles
  std::string out_dir;                // created if missing; empty: a fresh out/session-... folder
  bool overwrite = false;             // out_dir may hold an earlier session, replaced
  bool realtime_sim = false;          // sim: motions take real time
  // Overrides the config's app.connect_timeout_s (opening the link and the handshake).
  std::optional<Duration> connect_timeout_override;
  // Overrides the config's app.memory_limit_mb (the map set's estimated memory).
  std::optional<int> memory_limit_mb;
  // The shared token's file (protocol/README.md "Shared token"): the HELLO proves it and
  // the robot must prove it back. Empty: none.
  std::string token_file;
  // An earlier session's session.log to continue (continuation.h): its config and seed are
  // the session's (config_path, seed and particles must be unset), it is replayed to its
  // end, and the robot goes on from there. Empty: a new session.
  std::string continue_log;
  // Stops the session (as a stop request) once this many sweeps are done, to continue it
  // later (--stop-after-sweeps). None: it runs to its end.
  std::optional<int> stop_after_sweeps;
};

// How a session ended, and the program's exit code for it (common/exit_codes.h).
enum class RunEnd {
  kFinished,  // every reachable node explored                     exit 0
  kStopped,   // a stop request (Ctrl-C, SIGTERM, the GUI)          exit 128 + signal, or 0
  kLinkLost,  // the robot stopped answering / went away            exit 4
  kFailed,    // the robot refused a command, or an output failed   exit 5
};
const char* ToString(RunEnd end);

// Why a run could not start a session (the error of SessionRunner::Run, LiveRobot::Open),
// and the program's exit code for it. It is the step that failed that decides, not the
// error's code: a serial device that is not there (kNotFound) is an unreachable robot.
enum class StartFailure {
  kBadInput,     // an option, the config, the world, --out: nothing was touched   exit 2
  kUnreachable,  // the robot could not be reached or did not handshake in time    exit 3
  kFailed,       // reached, but no session: it cannot move, or the outputs failed  exit 5
};

// The exit codes (common/exit_codes.h) of a run that could not start, and of a session
// that ended `end`; `signal` is the signal that asked for the stop (0: none).
int ExitCodeFor(StartFailure failure);
int ExitCodeFor(RunEnd end, int signal);

struct RunSummary {
  RunEnd end = RunEnd::kFinished;
  std::string message;  // why it ended, for people
  SessionCounters counters;
  double robot_time_s = 0.0;
  RobotTimeByKind robot_time;  // robot_time_s by kind of request (where the robot's clock is known)
  double wall_time_s = 0.0;
  double cpu_time_s = 0.0;          // the whole process (session, link, simulator)
  double session_cpu_time_s = 0.0;  // the session's thread alone
  std::string out_dir;
  std::string map_yaml;
  std::string map_png;
  nlohmann::json metrics;  // what metrics.json holds
};

struct RunProgress {
  SessionPhase phase = SessionPhase::kSetStartPose;
  SessionCounters counters;
  double robot_time_s = 0.0;
};

// Called on the runner's thread.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void OnInfo(const std::string& /*line*/) {}  // "connected to ...", warnings
  virtual void OnProgress(const RunProgress& /*progress*/) {}
  virtual void OnSnapshot(const std::shared_ptr<const SessionSnapshot>& /*snapshot*/) {}
};

class SessionRunner {
 public:
  explicit SessionRunner(RunOptions options);

  // Non-owning, may be null; set before Run().
  void SetObserver(RunObserver* observer) { observer_ = observer; }

  // From any thread, or a signal handler (a lock-free store): the session stops after the
  // robot's current command (whose wait is cut short), the robot is stopped and everything
  // is saved.
  void RequestStop() { stop_.store(true); }
  bool stop_requested() const { return stop_.load(); }

  // Runs the whole session. An error means nothing could be started (a bad config value,
  // a missing world, an unreachable robot): its message says what and names the key or
  // the endpoint. Otherwise the summary says how the session ended.
  Result<RunSummary> Run();
  // After Run() returned an error: which step failed.
  StartFailure start_failure() const { return start_failure_; }

 private:
  RunOptions options_;
  StartFailure start_failure_ = StartFailure::kBadInput;
  RunObserver* observer_ = nullptr;
  std::atomic<bool> stop_{false};
};

static_assert(std::atomic<bool>::is_always_lock_free);

}  // namespace nxtmap::app
