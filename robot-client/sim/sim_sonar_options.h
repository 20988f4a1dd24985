#pragma once
// The simulated ultrasonic sensor's options, for both of its models:
// - kNxt (the default): the LEGO NXT ultrasonic sensor as measured and documented (range to
//   2.54 m, reliability falling beyond 1.6 m and with incidence and target size, the
//   measured bias and noise, the 7 cm minimum range, false echoes, up to 8 echoes a ping);
//   nxt_sonar_model.h. The figures and their public sources: robot-client/sim/README.md.
// - kSeed: the seed report's sensor (seed 3.2: 0.5 m reliable range, a 20 degree
//   half-angle cone, +/-5 cm error), exactly as the simulator had it before the NXT model,
//   draw for draw; seed_sonar_model.h. SeedSonarOptions() gives its values.
// The fields shared by both models come first; the NXT model's own follow.

#include "common/angle.h"

namespace nxtmap::sim {

enum class SonarModel { kNxt, kSeed };
const char* ToString(SonarModel model);  // "nxt", "seed"

struct SimSonarOptions {
  SonarModel model = SonarModel::kNxt;
  double max_range_m = 2.54;                // 255 is no echo: 254 cm is the farthest answer
  double half_angle_rad = DegToRad(15.0);   // the cone for a large target head on
  int rays = 31;                            // rays across the cone (1 degree apart)
  double noise_sigma_m = 0.012;             // Gaussian range noise ...
  double max_error_m = 0.03;                // ... clipped to +/- this
  double resolution_m = 0.01;               // the NXT reports whole centimetres; 0: none
  // A smooth surface answers a ray only when the ray's incidence is at most this (beyond,
  // the sound is reflected away): a smooth wall at 60 degrees to the axis gives no echo.
  double smooth_max_incidence_rad = DegToRad(25.0);
  // Seed: the chance a soft surface answers a ping. NXT: a soft surface's echo strength
  // (it scales both its chance of answering and its effective cone and range).
  double soft_echo_probability = 0.5;
  // Seed: a uniform random reading in (0, max_range] instead of the echo. NXT: a false
  // echo at a uniform range in [min_range, max_range] added to the ping's echoes.
  double spurious_probability = 0.02;

  // The NXT model only (the seed model ignores them).
  double reliable_range_m = 1.6;   // a large hard target answers every ping up to here ...
                                   // ... and less often beyond, never past max_range_m
  double bias_scale = 0.976;       // reading = bias_scale x true + bias_offset_m + noise
  double bias_offset_m = 0.019;
  double min_range_m = 0.07;       // nearer targets give no echo or an odd reading
  // A diffuse surface answers fully up to this incidence, less and less up to the next.
  double oblique_full_rad = DegToRad(30.0);
  double oblique_zero_rad = DegToRad(80.0);
  // A target this large (its longest extent) or larger has the full cone and range;
  // smaller ones have a narrower cone and a shorter range.
  double large_target_m = 0.3;
  int max_echoes = 8;                  // 1: continuous mode's single echo
  double min_echo_separation_m = 0.05; // nearer echoes merge into the first of them

  friend bool operator==(const SimSonarOptions&, const SimSonarOptions&) = default;
};

// The seed's sensor: model kSeed with the seed 3.2 values the simulator had before the NXT
// model (0.5 m, 20 degrees, 41 rays, sigma 2 cm clipped to 5 cm, 1 cm steps, smooth to 25
// degrees, soft 0.3, spurious 0.01). The NXT-only fields keep their defaults, unused.
SimSonarOptions SeedSonarOptions();

}  // namespace nxtmap::sim
