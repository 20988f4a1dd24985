#include "robot-client/sim/motion_noise.h"

namespace nxtmap::sim {

MotionError SampleMotionError(const MotionNoiseOptions& noise, Rng& rng) {
  MotionError e;
  e.distance_scale = 1.0 + noise.distance_bias + rng.Gaussian(noise.distance_sigma);
  e.rotation_scale = 1.0 + noise.rotation_bias + rng.Gaussian(noise.rotation_sigma);
  e.heading_drift_rad_per_m = rng.Gaussian(noise.heading_drift_sigma_rad_per_m);
  return e;
}

BodyMotion ApplyMotionError(const MotionError& error, BodyMotion commanded) {
  BodyMotion truth;
  truth.forward_m = commanded.forward_m * error.distance_scale;
  // Unequal wheels: the heading changes in proportion to the signed distance driven.
  truth.turn_rad = commanded.turn_rad * error.rotation_scale +
                   commanded.forward_m * error.heading_drift_rad_per_m;
  return truth;
}

}  // namespace nxtmap::sim
