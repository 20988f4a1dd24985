#pragma once
// The odometry motion model (docs/algorithms.md "Motion model"; seed Algorithm 2; Thrun et al.
// 2005, sample_motion_model_odometry): the odometry change is decomposed into
// rotate-translate-rotate, each part is perturbed by zero-mean Gaussian noise whose
// standard deviation grows with the size of the motion, and the noisy motion is applied to
// a map's pose.

#include "common/pose2.h"
#include "common/rng.h"

namespace nxtmap {

// Below this translation (metres) a motion is a pure rotation: rot1 = 0, since the atan2
// of a zero vector is meaningless (docs/algorithms.md "Motion model").
inline constexpr double kPureRotationEpsilon_m = 1e-6;

// The four noise parameters of seed Algorithm 2. Each is a standard deviation per unit of
// motion. Defaults: a 90 degree turn errs by up to ~5 degrees (3 sigma; seed 2.4 "errors
// of up to five degrees can occur on a ninety degree turn") and a straight move by a few
// percent of its length (3 sigma 4.5 %).
struct MotionNoise {
  double a = 0.0185;  // A: rotation error (rad) per radian turned; 3 * 0.0185 * pi/2 = 5 deg
  double b = 0.005;   // B: heading error (rad) per metre driven
  double c = 0.015;   // C: distance error (m) per metre driven
  double d = 0.002;   // D: distance error (m) per radian turned
};

// One sample of the pose reached from `pose` when the odometry moved from `odom_last` to
// `odom_current`. Draws exactly three Gaussians from `rng`, in the order rot1, tran, rot2.
Pose2 SampleMotion(const Pose2& pose, const Pose2& odom_last, const Pose2& odom_current,
                   const MotionNoise& noise, Rng& rng);

}  // namespace nxtmap
