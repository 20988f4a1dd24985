#pragma once
// The motion-model harness's numbers (docs/algorithms.md "Motion model"; seed 3.2, Figure 3.4):
// samples of seed Algorithm 2 for the seed's two test movements, and their spread.

#include <string>
#include <vector>

#include "common/pose2.h"
#include "common/rng.h"
#include "server/mapping/motion_model.h"

namespace nxtmap::tools {

// The seed drove its robot 30 times along each of these and sampled the model 100 times.
inline constexpr int kSeedSamples = 100;
inline constexpr double kMoveLength_m = 0.3;

struct Movement {
  std::string name;    // "straight 0.3 m"
  Pose2 odom_current;  // the odometry change from (0, 0, 0): one rotate-translate-rotate
};

// Straight 0.3 m: (0, 0, 0) -> (0.3, 0, 0). Turn 90 degrees then 0.3 m: (0, 0, 0) ->
// (0, 0.3, 90 deg), i.e. rot1 = 90 deg, tran = 0.3 m, rot2 = 0, as a MoveTo to that pose
// is decomposed (seed 4.1) and as the session applies it (one ApplyMotion per move).
std::vector<Movement> SeedMovements();

struct Spread {
  double mean_x_m = 0.0, sd_x_m = 0.0;
  double mean_y_m = 0.0, sd_y_m = 0.0;
  double mean_theta_rad = 0.0, sd_theta_rad = 0.0;  // about the movement's nominal heading
};

struct Cloud {
  Movement movement;
  std::vector<Pose2> ends;  // sampled end poses from the start pose (0, 0, 0)
  Spread spread;
};

// `samples` draws of SampleMotion from (0, 0, 0) for `movement`, in order from `rng`.
Cloud SampleCloud(const Movement& movement, int samples, const MotionNoise& noise, Rng& rng);

// Sample mean and standard deviation (n - 1 in the denominator); headings are taken as
// differences from `nominal_theta_rad`, so clouds straddling +/-pi are fine.
Spread SpreadOf(const std::vector<Pose2>& poses, double nominal_theta_rad);

// "straight 0.3 m: n=100  x 0.3000 +/- 0.0021 m  y ... m  heading ... +/- ... deg"
std::string FormatSpread(const Cloud& cloud);

}  // namespace nxtmap::tools
