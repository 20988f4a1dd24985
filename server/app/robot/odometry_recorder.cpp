#include "server/app/robot/odometry_recorder.h"

#include "server/mapping/sonar_inserter.h"

namespace nxtmap::app {

OdometryRecorder::OdometryRecorder(Robot& inner, const GridGeometry& geometry,
                                   const SonarOptions& sonar, SweepHook after_sweep)
    : inner_(inner), sonar_(sonar), after_sweep_(std::move(after_sweep)), map_(geometry) {}

void OdometryRecorder::Track(const Pose2& odom_pose) {
  dead_reckoned_ = Compose(dead_reckoned_, Between(robot_odom_, odom_pose));
  robot_odom_ = odom_pose;
}

Result<RobotMoveResult> OdometryRecorder::MoveTo(const Pose2& target) {
  Result<RobotMoveResult> r = inner_.MoveTo(target);
  if (r.ok()) Track(r->odom_pose);
  return r;
}

Result<Pose2> OdometryRecorder::GetPose() {
  Result<Pose2> r = inner_.GetPose();
  if (r.ok()) Track(*r);
  return r;
}

Status OdometryRecorder::SetPose(const Pose2& pose) {
  Status s = inner_.SetPose(pose);
  if (s.ok()) {
    // The odometry frame changes; the robot did not move. The first SetPose (the start
    // pose) anchors the odometry-only path.
    if (!started_) dead_reckoned_ = pose;
    started_ = true;
    robot_odom_ = pose;
  }
  return s;
}

Result<std::vector<SonarReading>> OdometryRecorder::Sweep(const SweepSpec& spec) {
  Result<std::vector<SonarReading>> r = inner_.Sweep(spec);
  if (!r.ok()) return r;
  // Each reading at its odometry-only pose: the pose now, moved by the odometry change
  // from the last known pose to the reading's (the sweep's turning).
  for (const SonarReading& reading : *r) {
    if (reading.failed) continue;  // no evidence either way (common/sonar_reading.h)
    const Pose2 robot = Compose(dead_reckoned_, Between(robot_odom_, reading.odom_pose));
    InsertReading(map_, SensorPose(robot, reading.bearing_rad), reading.range_m, sonar_);
  }
  if (after_sweep_) after_sweep_(sweeps_, *r);
  ++sweeps_;
  return r;
}

}  // namespace nxtmap::app
