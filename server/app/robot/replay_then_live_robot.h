#pragma once
// The Robot of a continued session (--continue; server/app/README.md "Continuing a session"):
// it answers from the earlier session's log (a ReplayRobot) while the log has answers, so the
// session rebuilds exactly the maps, particles, exploration and generator state the earlier
// one had; from the first request the log cannot answer (ReplayRobot::AtEnd: no command
// left, a STOP, a command that never got its reply) it forwards every request to the live
// robot. Before the first, it aligns the live robot's odometry with the session's: a robot
// client started afresh counts from zero, so it is sent SET_POSE(`alignment`), the odometry
// pose the log last reported (log_end_pose.h). The request that met the log's end then goes
// to the live robot whole (a move's or sweep's attempts start again there).
//
// A stop (`stop`) is honoured from the switch on, before anything is sent (kCancelled). No
// request goes to the live robot before it took the alignment: an alignment that a stop (or
// a failed SET_POSE) kept from it is sent first with the next request. While the log is
// replayed a stop waits for the switch: the replay makes no robot move, takes moments, and a
// session stopped part-way through it could not be replayed from the new log (whose earlier
// records would answer further than the session went).

#include <atomic>
#include <functional>
#include <optional>

#include "server/app/robot/replay_robot.h"
#include "server/session/robot.h"

namespace nxtmap::app {

class ReplayThenLiveRobot final : public Robot {
 public:
  struct Hooks {
    // Before every replayed request (keeps the live link alive while the session replays).
    std::function<void()> while_replaying;
    // Once, when the log has ended and before anything goes to the live robot.
    std::function<void()> on_switch;
  };

  // `replay`, `live` and `stop` (may be null) must outlive this.
  ReplayThenLiveRobot(ReplayRobot& replay, Robot& live, std::optional<Pose2> alignment,
                      const std::atomic<bool>* stop, Hooks hooks);

  Result<RobotMoveResult> MoveTo(const Pose2& target) override;
  Result<Pose2> GetPose() override;
  Status SetPose(const Pose2& pose) override;
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override;

  // True once the log has ended and the live robot is aligned: every request goes to it.
  bool live() const { return live_; }

 private:
  // `call` on the replay until its log ends, then (after the switch) on the live robot.
  template <typename R, typename Call>
  R Forward(Call call);
  // After the switch: the alignment, unless a stop came first; an error is the request's,
  // and the next request tries again.
  Status GoLive();
  bool stop_requested() const { return stop_ != nullptr && stop_->load(); }

  ReplayRobot& replay_;
  Robot& live_robot_;
  std::optional<Pose2> alignment_;
  const std::atomic<bool>* stop_;
  Hooks hooks_;
  bool switched_ = false;  // the log has ended (on_switch was called)
  bool live_ = false;      // and the live robot took the alignment
};

}  // namespace nxtmap::app
