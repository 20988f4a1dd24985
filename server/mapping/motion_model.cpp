#include "server/mapping/motion_model.h"

#include <cmath>

#include "common/angle.h"

namespace nxtmap {

// docs/algorithms.md "Motion model" (seed Algorithm 2), line for line; gaussian(s) = s * N(0, 1).
Pose2 SampleMotion(const Pose2& pose, const Pose2& odom_last, const Pose2& odom_current,
                   const MotionNoise& noise, Rng& rng) {
  const double dx = odom_current.x - odom_last.x;
  const double dy = odom_current.y - odom_last.y;
  const double tran = std::hypot(dx, dy);
  const double rot1 =
      tran < kPureRotationEpsilon_m ? 0.0 : NormaliseAngle(std::atan2(dy, dx) - odom_last.theta);
  const double rot2 = NormaliseAngle(odom_current.theta - odom_last.theta - rot1);

  const double rot1_noisy = rot1 - rng.Gaussian(noise.a * std::abs(rot1) + noise.b * tran);
  const double tran_noisy =
      tran - rng.Gaussian(noise.c * tran + noise.d * (std::abs(rot1) + std::abs(rot2)));
  const double rot2_noisy = rot2 - rng.Gaussian(noise.a * std::abs(rot2) + noise.b * tran);

  const double heading = pose.theta + rot1_noisy;
  return MakePose(pose.x + tran_noisy * std::cos(heading), pose.y + tran_noisy * std::sin(heading),
                  pose.theta + rot1_noisy + rot2_noisy);
}

}  // namespace nxtmap
