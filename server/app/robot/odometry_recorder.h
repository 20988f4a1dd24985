#pragma once
// A Robot decorator that watches every request of the session and its reply, and keeps
// what the particle filter does not: the path of odometry alone (every odometry change
// chained from the start, ignoring the session's re-synchronisations, style of the seed's
// "without the maps") and a map built from the same readings placed by that path, with no
// particle filter (one grid, seed Algorithm 4 only). It also counts the sweeps and calls a
// hook after each, so the caller can note the robot's time and, in simulation, the truth.

#include <functional>
#include <vector>

#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"
#include "server/session/robot.h"

namespace nxtmap::app {

class OdometryRecorder final : public Robot {
 public:
  // Called after every successful sweep with its index (0 = the first).
  using SweepHook = std::function<void(int index, const std::vector<SonarReading>& readings)>;

  // `inner` must outlive the recorder.
  OdometryRecorder(Robot& inner, const GridGeometry& geometry, const SonarOptions& sonar,
                   SweepHook after_sweep = {});

  Result<RobotMoveResult> MoveTo(const Pose2& target) override;
  Result<Pose2> GetPose() override;
  Status SetPose(const Pose2& pose) override;
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override;

  // Odometry alone, in the frame of the first SetPose (the start pose).
  const Pose2& dead_reckoned() const { return dead_reckoned_; }
  const OccupancyGrid& odometry_map() const { return map_; }
  int sweeps() const { return sweeps_; }

 private:
  // The robot's odometry moved to `odom_pose` (in its current, re-synchronised frame).
  void Track(const Pose2& odom_pose);

  Robot& inner_;
  SonarOptions sonar_;
  SweepHook after_sweep_;
  OccupancyGrid map_;
  bool started_ = false;
  Pose2 robot_odom_;     // the robot's last known odometry pose
  Pose2 dead_reckoned_;  // where odometry alone puts the robot at robot_odom_
  int sweeps_ = 0;
};

}  // namespace nxtmap::app
