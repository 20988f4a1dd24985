#include "server/app/run/session_runner.h"

#include <string>

#include "common/exit_codes.h"
#include "server/app/run/live_robot.h"
#include "server/app/run/session_core.h"

namespace nxtmap::app {
namespace {

constexpr const char* kProgram = "nxtmap-server 0.1.0";

// The run's observer, which also asks for a stop once `sweeps` sweeps are done
// (RunOptions::stop_after_sweeps): the session ends as a stopped one, everything saved.
class StopAfterSweeps final : public RunObserver {
 public:
  StopAfterSweeps(RunObserver* inner, std::optional<int> sweeps, std::atomic<bool>& stop)
      : inner_(inner), sweeps_(sweeps), stop_(stop) {}
  void OnInfo(const std::string& line) override {
    if (inner_ != nullptr) inner_->OnInfo(line);
  }
  void OnProgress(const RunProgress& progress) override {
    if (sweeps_ && progress.counters.sweeps >= *sweeps_ && !stop_.exchange(true)) fired_ = true;
    if (inner_ != nullptr) inner_->OnProgress(progress);
  }
  void OnSnapshot(const std::shared_ptr<const SessionSnapshot>& snapshot) override {
    if (inner_ != nullptr) inner_->OnSnapshot(snapshot);
  }
  bool fired() const { return fired_; }

 private:
  RunObserver* inner_;
  std::optional<int> sweeps_;
  std::atomic<bool>& stop_;
  bool fired_ = false;
};

// The message of a session --stop-after-sweeps `asked` stopped after `done` sweeps: more
// than asked when they were a continued session's replayed ones, as the earlier log is
// replayed to its end before a stop is honoured (replay_then_live_robot.h).
std::string StoppedAfterSweeps(int asked, int done, const std::string& session_log) {
  const std::string why =
      done > asked ? " (--stop-after-sweeps " + std::to_string(asked) + ": the earlier session's " +
                         std::to_string(done) + " sweeps are replayed before a stop)"
                   : " (--stop-after-sweeps)";
  return "stopped after " + std::to_string(done) + " sweeps" + why + "; go on with --continue " + session_log;
}

}  // namespace

const char* ToString(RunEnd end) {
  switch (end) {
    case RunEnd::kFinished:
      return "finished";
    case RunEnd::kStopped:
      return "stopped";
    case RunEnd::kLinkLost:
      return "link-lost";
    case RunEnd::kFailed:
      return "failed";
  }
  return "?";
}

int ExitCodeFor(StartFailure failure) {
  switch (failure) {
    case StartFailure::kBadInput:
      return exit_code::kBadInput;
    case StartFailure::kUnreachable:
      return exit_code::kUnreachable;
    case StartFailure::kFailed:
      return exit_code::kFailed;
  }
  return exit_code::kFailed;
}

int ExitCodeFor(RunEnd end, int signal) {
  switch (end) {
    case RunEnd::kFinished:
      return exit_code::kOk;
    case RunEnd::kStopped:
      return signal != 0 ? exit_code::kSignalBase + signal : exit_code::kOk;
    case RunEnd::kLinkLost:
      return exit_code::kLinkLost;
    case RunEnd::kFailed:
      return exit_code::kFailed;
  }
  return exit_code::kFailed;
}

SessionRunner::SessionRunner(RunOptions options) : options_(std::move(options)) {}

Result<RunSummary> SessionRunner::Run() {
  const RobotLink::Info info = [&](const std::string& line) {
    if (observer_ != nullptr) observer_->OnInfo(line);
  };
  // 1.-5. The config, the endpoint, the output folder and its log, the link (live_robot.h).
  Result<std::unique_ptr<LiveRobot>> opened =
      LiveRobot::Open(options_, kProgram, &stop_, {info, {}, {}}, &start_failure_);
  if (!opened.ok()) return opened.error();
  LiveRobot& live = **opened;

  // 5. The session; 6. stop the robot (the session is over however it ended) unless the
  // link is gone, and add the link's statistics to metrics.json.
  StopAfterSweeps observer(observer_, options_.stop_after_sweeps, stop_);
  CoreInputs in = live.SessionInputs(&stop_);
  in.observer = &observer;
  RunSummary summary = RunSessionCore(in);
  if (observer.fired() && summary.end == RunEnd::kStopped) {
    summary.message = StoppedAfterSweeps(*options_.stop_after_sweeps, summary.counters.sweeps,
                                         live.paths().session_log);
    summary.metrics["message"] = summary.message;
  }
  live.Finish(summary, info);
  return summary;
}

}  // namespace nxtmap::app
