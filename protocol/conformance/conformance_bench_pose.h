#pragma once
// Internal to the conformance suite: the pose the bench checks set with SET_POSE and expect
// the robot to keep (the checks that send bad frames look that nothing moved it), and how
// near a reported pose must come to it.

#include "common/angle.h"
#include "common/pose2.h"

namespace nxtmap::conformance::checks {

// The pose the bench checks set and expect back (README section 10's SET_POSE vector).
inline const Pose2 kBenchPose = MakePose(0.25, 0.125, DegToRad(-45.0));
// Wire resolution: 1 mm, 0.1 degree (README section 8), with rounding.
inline constexpr double kPoseToleranceM = 0.0011;
inline constexpr double kPoseToleranceRad = DegToRad(0.11);
// How near the pose must stay when a check asks whether a bad frame moved it: a drive whose
// wheels settle after the last turn (the NXT's brake over a slow link) may shift the
// odometry by a millimetre or a few tenths of a degree, while the bad frames' poses are
// metres and radians away.
inline constexpr double kKeptPoseToleranceM = 0.01;
inline constexpr double kKeptPoseToleranceRad = DegToRad(1.0);

}  // namespace nxtmap::conformance::checks
