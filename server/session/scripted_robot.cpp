#include "server/session/scripted_robot.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace nxtmap::testing {

std::optional<double> CastRay(const std::vector<Segment>& walls, Vec2 origin, double heading_rad) {
  const Vec2 dir{std::cos(heading_rad), std::sin(heading_rad)};
  std::optional<double> nearest;
  for (const Segment& s : walls) {
    const Vec2 e = s.b - s.a;
    const double denom = Cross(dir, e);
    if (std::abs(denom) < 1e-12) continue;  // parallel
    const Vec2 w = s.a - origin;
    const double t = Cross(w, e) / denom;   // along the ray
    const double u = Cross(w, dir) / denom; // along the segment
    if (t >= 0.0 && u >= 0.0 && u <= 1.0 && (!nearest || t < *nearest)) nearest = t;
  }
  return nearest;
}

std::vector<Segment> SquareRoom(double side_m) {
  const double h = 0.5 * side_m;
  return {{{-h, -h}, {h, -h}}, {{h, -h}, {h, h}}, {{h, h}, {-h, h}}, {{-h, h}, {-h, -h}}};
}

ScriptedRobot::ScriptedRobot(std::vector<Segment> walls, const Pose2& true_start,
                             ScriptedRobotOptions options)
    : walls_(std::move(walls)), options_(std::move(options)), true_pose_(true_start) {}

std::optional<Error> ScriptedRobot::Record(RequestKind kind, const Pose2& pose) {
  const int index = static_cast<int>(requests_.size());
  requests_.push_back({kind, pose, std::nullopt});
  if (options_.fail_at && *options_.fail_at == index) return options_.error;
  return std::nullopt;
}

// Rotate to face the target, translate (stopping short of a wall), rotate to its heading.
Result<RobotMoveResult> ScriptedRobot::MoveTo(const Pose2& target) {
  if (auto e = Record(RequestKind::kMoveTo, target)) return *e;
  const int index = static_cast<int>(requests_.size()) - 1;
  const Pose2 goal = Compose(Inverse(odom_from_true_), target);
  const Vec2 from = true_pose_.Position();
  const Vec2 delta = goal.Position() - from;
  const double length = Norm(delta);
  const double heading = length > 1e-12 ? std::atan2(delta.y, delta.x) : true_pose_.theta;
  RobotMoveResult result;
  const std::optional<double> hit = CastRay(walls_, from, heading);
  if (options_.blocked_at.count(index) != 0) {
    result.outcome = MoveOutcome::kBlocked;
  } else if (hit && *hit < length + options_.stop_distance_m) {
    const double travel = std::max(0.0, *hit - options_.stop_distance_m);
    true_pose_ = MakePose(from.x + travel * std::cos(heading), from.y + travel * std::sin(heading),
                          heading);
    result.outcome = MoveOutcome::kBlocked;
  } else {
    true_pose_ = goal;
    result.outcome = MoveOutcome::kArrived;
  }
  result.odom_pose = OdomPose();
  requests_.back().outcome = result.outcome;
  return result;
}

Result<Pose2> ScriptedRobot::GetPose() {
  if (auto e = Record(RequestKind::kGetPose, {})) return *e;
  return OdomPose();
}

Status ScriptedRobot::SetPose(const Pose2& pose) {
  if (auto e = Record(RequestKind::kSetPose, pose)) return *e;
  odom_from_true_ = Compose(pose, Inverse(true_pose_));
  return Status::Ok();
}

Result<std::vector<SonarReading>> ScriptedRobot::Sweep(const SweepSpec& spec) {
  if (auto e = Record(RequestKind::kSweep, {})) return *e;
  const Pose2 start = true_pose_;
  std::vector<SonarReading> readings;
  for (int i = 0; i < spec.count; ++i) {
    true_pose_ = MakePose(start.x, start.y, start.theta + i * spec.step_rad);
    SonarReading r;
    r.bearing_rad = 0.0;
    const std::optional<double> range = CastRay(walls_, true_pose_.Position(), true_pose_.theta);
    if (range && *range <= options_.max_range_m) r.range_m = *range;
    r.odom_pose = OdomPose();
    readings.push_back(r);
  }
  if (options_.sweep_returns) true_pose_ = start;
  return readings;
}

}  // namespace nxtmap::testing
