#pragma once
// A Robot decorator for a live session in a front end: when a request comes back cut short
// by an emergency stop (kCancelled with `emergency` raised), it stops the robot at once,
// before the session core saves its outputs (tens of milliseconds with many maps), so the
// STOP leaves within the cancel's poll interval (protocol::kCancelPollInterval). The stop
// at the session's end (app::LiveRobot::Finish) still follows; STOP is idempotent.

#include <atomic>
#include <functional>

#include "server/session/robot.h"

namespace nxtmap::host {

class StopAtOnce final : public Robot {
 public:
  // `inner` and `emergency` must outlive this; `stop` sends the robot STOP.
  StopAtOnce(Robot& inner, const std::atomic<bool>& emergency, std::function<void()> stop)
      : inner_(inner), emergency_(emergency), stop_(std::move(stop)) {}

  Result<RobotMoveResult> MoveTo(const Pose2& target) override { return Checked(inner_.MoveTo(target)); }
  Result<Pose2> GetPose() override { return Checked(inner_.GetPose()); }
  Status SetPose(const Pose2& pose) override { return Checked(inner_.SetPose(pose)); }
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override { return Checked(inner_.Sweep(spec)); }

  bool stopped() const { return stopped_; }

 private:
  template <typename R>
  R Checked(R result) {
    if (!result.ok() && result.error().code == ErrorCode::kCancelled && emergency_.load() && !stopped_) {
      stopped_ = true;
      stop_();
    }
    return result;
  }

  Robot& inner_;
  const std::atomic<bool>& emergency_;
  std::function<void()> stop_;
  bool stopped_ = false;
};

}  // namespace nxtmap::host
