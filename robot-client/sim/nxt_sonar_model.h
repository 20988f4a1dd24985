#pragma once
// The LEGO NXT ultrasonic sensor as simulated by default (sim_sonar_options.h kNxt). Every
// surface in the cone may answer a ping with one echo; the chance that it does falls with
// range, with incidence and off the axis, and more steeply for small or soft targets (their
// cone is narrower and their range shorter). An echo reads 0.976 x true + 1.9 cm plus noise,
// in whole centimetres; targets nearer than the 7 cm minimum range give no echo or an odd
// reading; a false echo appears now and then; the echoes of a ping come back nearest first,
// up to 8 (single-shot mode). The figures and their sources: robot-client/sim/README.md.

#include <vector>

#include "common/pose2.h"
#include "common/rng.h"
#include "common/world/world.h"
#include "robot-client/sim/sim_sonar_options.h"
#include "robot-client/sim/sonar_cone.h"

namespace nxtmap::sim {

// The longest extent of an obstacle (a circle's diameter, a segment's length, a box's or a
// polygon's longer bounding side): how large a target it is for the sound.
double TargetExtent(const world::Obstacle& obstacle);

// A target's echo strength in (0, 1]: 1 for one at least options.large_target_m across and
// not soft; smaller ones in proportion down to kMinSizeStrength; soft ones times
// options.soft_echo_probability.
double TargetStrength(double extent_m, world::Material material, const SimSonarOptions& options);
inline constexpr double kMinSizeStrength = 0.2;

// The chance that a target of `strength` answers through the ray `ray`: the product of
// - off the axis: 1 inside 60 % of the target's cone, falling linearly to 0 at its edge;
//   the cone is half_angle_rad x (0.4 + 0.6 strength);
// - incidence: smooth surfaces up to smooth_max_incidence_rad only; others fully up to
//   oblique_full_rad, falling linearly to 0 at oblique_zero_rad;
// - range: 1 up to reliable_range_m x k, falling linearly to 0 at max_range_m x k, where
//   k = 0.3 + 0.7 strength;
// - soft surfaces: times soft_echo_probability.
double RayAnswerProbability(const ConeRayHit& ray, double strength, const SimSonarOptions& options);

// The noise-free reading of a target `true_range_m` away: bias_scale x true + bias_offset_m.
double BiasedRange(double true_range_m, const SimSonarOptions& options);

// One ping: the echoes in metres, nearest first, strictly ascending, at most
// options.max_echoes; empty for none (the NXT's 255). Deterministic per generator state.
std::vector<double> SimulateNxtPing(const std::vector<world::Obstacle>& surfaces,
                                    const Pose2& sensor_pose, const SimSonarOptions& options,
                                    Rng& rng);

}  // namespace nxtmap::sim
