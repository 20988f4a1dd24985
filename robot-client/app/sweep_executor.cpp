#include "robot-client/app/sweep_executor.h"

#include "common/angle.h"

namespace nxtmap::robot {

SweepExecutor::SweepExecutor(Drive& drive, SonarReader& reader) : drive_(drive), reader_(reader) {}

Status SweepExecutor::Start(const protocol::SweepRequest& request) {
  NXTMAP_CHECK(!active_, "SweepExecutor::Start while a sweep is in progress");
  NXTMAP_CHECK(request.count > 0, "SweepExecutor::Start with no readings");
  request_ = request;
  readings_.clear();
  readings_.reserve(static_cast<std::size_t>(request.count));
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  start_heading_rad_ = pose->theta;
  active_ = true;
  if (Status s = ReadAndTurn(); !s) {
    active_ = false;
    (void)drive_.Stop();
    return s;
  }
  return Status::Ok();
}

Status SweepExecutor::ReadAndTurn() {
  Result<SonarReading> reading = reader_.Take();
  if (!reading) return reading.error();
  readings_.push_back(*reading);
  const int next = static_cast<int>(readings_.size());
  if (next >= request_.count) {
    active_ = false;
    return Status::Ok();
  }
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  const double heading = start_heading_rad_ + next * request_.step_rad;
  return drive_.StartRotate(AngleDiff(heading, pose->theta));
}

Result<bool> SweepExecutor::Step() {
  if (!active_) return false;
  Result<bool> turning = drive_.Update();
  Status status = turning ? Status::Ok() : Status(turning.error());
  if (status && !*turning) status = ReadAndTurn();
  if (!status) {
    active_ = false;
    (void)drive_.Stop();
    return status.error();
  }
  return active_;
}

Status SweepExecutor::Abort() {
  if (!active_) return Status::Ok();
  active_ = false;
  return drive_.Stop();
}

}  // namespace nxtmap::robot
