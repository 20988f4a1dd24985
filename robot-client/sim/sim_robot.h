#pragma once
// The simulated robot's body: a disc of configurable radius in a World, with a true pose
// that only the simulator (and the truth log) knows. It is moved by commanded wheel motion
// (what the encoders count) and moves by a noisy version of it (motion_noise.h); contact
// with a surface stops it, and the body never penetrates. Two users drive it: SimDrive
// (sim_drive.h, the in-process Drive) and the virtual NXT brick, whose motors call Move().
// Not thread-safe: one thread owns a SimRobot.

#include <vector>

#include "common/pose2.h"
#include "common/result.h"
#include "common/rng.h"
#include "robot-client/sim/motion_noise.h"
#include "common/world/world.h"

namespace nxtmap::sim {

struct SimRobotOptions {
  double radius_m = 0.08;  // the NXT tribot's footprint, as a disc
  MotionNoiseOptions noise;

  friend bool operator==(const SimRobotOptions&, const SimRobotOptions&) = default;
};

// Ok when a disc of `radius_m` at the world's start pose overlaps no surface; else
// kInvalidArgument naming the world. Check a loaded world with it before making a SimRobot
// (a body placed overlapping a surface is not refused, but it can only move out of it).
Status CheckStartClear(const world::World& world, double radius_m);

class SimRobot {
 public:
  // The body starts at world.start. `world` and `rng` must outlive the robot.
  SimRobot(const world::World& world, SimRobotOptions options, Rng& rng);

  // Starts a new motion: draws its error factors (one motion = one rotate or one travel,
  // or what the virtual brick's motors do between two motor commands).
  void BeginMotion();

  // Moves by the commanded motion `commanded` (forward along the heading, then the turn;
  // callers keep steps small, e.g. <= 5 mm and <= 1 degree, so a step is a short chord).
  // The body moves by the noisy version; a contact on the way stops it at the point of
  // contact. Returns the fraction in [0, 1] of the commanded step done before contact
  // (1 when free), so a caller can stop its wheel counts there.
  double Move(BodyMotion commanded);

  const Pose2& true_pose() const { return pose_; }
  // Places the body (tests, a reset); see CheckStartClear about overlapping poses.
  void SetTruePose(const Pose2& pose);
  // True when the last Move stopped at a contact.
  bool in_contact() const { return in_contact_; }
  double radius_m() const { return options_.radius_m; }
  const world::World& world() const { return world_; }
  const std::vector<world::Obstacle>& surfaces() const { return surfaces_; }

 private:
  const world::World& world_;
  SimRobotOptions options_;
  Rng& rng_;
  std::vector<world::Obstacle> surfaces_;
  Pose2 pose_;
  MotionError error_;
  bool in_contact_ = false;
};

}  // namespace nxtmap::sim
