#include "server/app/robot/replay_then_live_robot.h"

#include <utility>

namespace nxtmap::app {
namespace {

Error StoppedBeforeSending() { return MakeError(ErrorCode::kCancelled, "stopped on request"); }

}  // namespace

ReplayThenLiveRobot::ReplayThenLiveRobot(ReplayRobot& replay, Robot& live, std::optional<Pose2> alignment,
                                         const std::atomic<bool>* stop, Hooks hooks)
    : replay_(replay), live_robot_(live), alignment_(alignment), stop_(stop), hooks_(std::move(hooks)) {}

Status ReplayThenLiveRobot::GoLive() {
  if (stop_requested()) return StoppedBeforeSending();
  if (alignment_) {
    if (Status s = live_robot_.SetPose(*alignment_); !s.ok()) return s;
  }
  live_ = true;
  return Status::Ok();
}

template <typename R, typename Call>
R ReplayThenLiveRobot::Forward(Call call) {
  if (!switched_) {
    if (hooks_.while_replaying) hooks_.while_replaying();
    R replayed = call(replay_);
    if (replayed.ok() || !replay_.AtEnd()) return replayed;
    switched_ = true;
    if (hooks_.on_switch) hooks_.on_switch();
  }
  if (!live_) {
    if (Status s = GoLive(); !s.ok()) return s.error();
  } else if (stop_requested()) {
    return StoppedBeforeSending();
  }
  return call(live_robot_);
}

Result<RobotMoveResult> ReplayThenLiveRobot::MoveTo(const Pose2& target) {
  return Forward<Result<RobotMoveResult>>([&](Robot& r) { return r.MoveTo(target); });
}

Result<Pose2> ReplayThenLiveRobot::GetPose() {
  return Forward<Result<Pose2>>([](Robot& r) { return r.GetPose(); });
}

Status ReplayThenLiveRobot::SetPose(const Pose2& pose) {
  return Forward<Status>([&](Robot& r) { return r.SetPose(pose); });
}

Result<std::vector<SonarReading>> ReplayThenLiveRobot::Sweep(const SweepSpec& spec) {
  return Forward<Result<std::vector<SonarReading>>>([&](Robot& r) { return r.Sweep(spec); });
}

}  // namespace nxtmap::app
