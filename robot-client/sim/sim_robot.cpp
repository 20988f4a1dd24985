#include "robot-client/sim/sim_robot.h"

#include <cmath>

#include "common/check.h"
#include "common/world/geometry.h"

namespace nxtmap::sim {

Status CheckStartClear(const world::World& world, double radius_m) {
  if (world::DiscCollides(world::Surfaces(world), world.start.Position(), radius_m)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "world '" + world.name + "': a robot of radius " + std::to_string(radius_m) +
                         " m at the start (" + std::to_string(world.start.x) + ", " +
                         std::to_string(world.start.y) + ") overlaps an obstacle or wall");
  }
  return Status::Ok();
}

SimRobot::SimRobot(const world::World& world, SimRobotOptions options, Rng& rng)
    : world_(world), options_(options), rng_(rng), surfaces_(world::Surfaces(world)) {
  NXTMAP_CHECK(options_.radius_m > 0.0, "SimRobot radius must be > 0");
  SetTruePose(world.start);
}

void SimRobot::SetTruePose(const Pose2& pose) {
  pose_ = pose;
  in_contact_ = false;
}

void SimRobot::BeginMotion() {
  error_ = SampleMotionError(options_.noise, rng_);
  in_contact_ = false;
}

double SimRobot::Move(BodyMotion commanded) {
  const BodyMotion truth = ApplyMotionError(error_, commanded);
  // The step is a chord of the arc: along the mid-step heading.
  const double mid = pose_.theta + truth.turn_rad / 2.0;
  const double length = std::abs(truth.forward_m);
  Vec2 dir{std::cos(mid), std::sin(mid)};
  if (truth.forward_m < 0.0) dir = -1.0 * dir;
  double fraction = 1.0;
  double moved = length;
  if (length > 0.0) {
    moved = world::FreeTravel(surfaces_, pose_.Position(), dir, length, options_.radius_m);
    if (moved < length) fraction = moved / length;
  }
  in_contact_ = fraction < 1.0;
  const Vec2 p = pose_.Position() + moved * dir;
  pose_ = MakePose(p.x, p.y, pose_.theta + fraction * truth.turn_rad);
  return fraction;
}

}  // namespace nxtmap::sim
