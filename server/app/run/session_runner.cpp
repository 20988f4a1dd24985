#include "server/app/run/session_runner.h"

#include "server/app/run/live_robot.h"
#include "server/app/run/session_core.h"

namespace nxtmap::app {
namespace {

constexpr const char* kProgram = "nxtmap-server 0.1.0";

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

SessionRunner::SessionRunner(RunOptions options) : options_(std::move(options)) {}

Result<RunSummary> SessionRunner::Run() {
  const RobotLink::Info info = [&](const std::string& line) {
    if (observer_ != nullptr) observer_->OnInfo(line);
  };
  // 1.-5. The config, the endpoint, the output folder and its log, the link (live_robot.h).
  Result<std::unique_ptr<LiveRobot>> opened = LiveRobot::Open(options_, kProgram, &stop_, {info, {}});
  if (!opened.ok()) return opened.error();
  LiveRobot& live = **opened;

  // 5. The session; 6. stop the robot (the session is over however it ended) unless the
  // link is gone, and add the link's statistics to metrics.json.
  CoreInputs in = live.SessionInputs(&stop_);
  in.observer = observer_;
  RunSummary summary = RunSessionCore(in);
  live.Finish(summary, info);
  return summary;
}

}  // namespace nxtmap::app
