#pragma once
// The simulated robot's motion error, calibrated to the NXT (seed 2.4: "errors of up to
// five degrees can occur on a ninety degree turn"; a few percent on distance). Errors are
// drawn once per motion and are systematic over it (slip and scrub depend on the floor and
// the motion, not on how often the simulation is stepped), so the result does not depend
// on the step size. The model: for a commanded forward distance ds and turn dtheta,
//   ds'     = ds * (1 + distance_bias + distance_error)
//   dtheta' = dtheta * (1 + rotation_bias + rotation_error) + ds * heading_drift
// with distance_error ~ N(0, distance_sigma), rotation_error ~ N(0, rotation_sigma),
// heading_drift ~ N(0, heading_drift_sigma_rad_per_m).

#include "common/rng.h"

namespace nxtmap::sim {

struct MotionNoiseOptions {
  // 0.018 of 90 degrees is 1.6 degrees: 3 sigma is about 5 degrees on a 90 degree turn.
  double rotation_sigma = 0.018;
  // 1.5 % of the distance: 3 sigma is about 4.5 %.
  double distance_sigma = 0.015;
  // Heading change per metre driven straight (unequal wheels): 1 degree per metre.
  double heading_drift_sigma_rad_per_m = 0.0175;
  // Systematic errors (a wheel diameter or track width set wrong), 0 by default.
  double rotation_bias = 0.0;
  double distance_bias = 0.0;

  friend bool operator==(const MotionNoiseOptions&, const MotionNoiseOptions&) = default;
};

// The error factors of one motion.
struct MotionError {
  double distance_scale = 1.0;
  double rotation_scale = 1.0;
  double heading_drift_rad_per_m = 0.0;
};

// Draws the error of one motion (always three Gaussian draws, so a replay stays aligned).
MotionError SampleMotionError(const MotionNoiseOptions& noise, Rng& rng);

// The true (ds', dtheta') of a commanded (ds, dtheta) under `error`.
struct BodyMotion {
  double forward_m = 0.0;
  double turn_rad = 0.0;
};
BodyMotion ApplyMotionError(const MotionError& error, BodyMotion commanded);

}  // namespace nxtmap::sim
