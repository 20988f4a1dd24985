#pragma once
// The simulated NXT ultrasonic sensor (seed 3.2 parameters: 0.5 m reliable range, a
// 20 degree half-angle cone, +/-5 cm error). SimulatePing is a pure function of the world,
// the sensor pose, the options and the generator: rays are cast across the cone (and
// toward every surface feature in it, so the nearest surface is found exactly), each ray
// answers from the first surface it meets (smooth surfaces only near normal incidence,
// soft ones only sometimes), the nearest answer wins, noise is added, and a rare spurious
// reading replaces it. Nothing answering within range gives nullopt (the NXT's 255).

#include <optional>

#include "common/clock.h"
#include "common/pose2.h"
#include "common/rng.h"
#include "robot-client/hardware/range_sensor.h"
#include "robot-client/sim/sim_robot.h"
#include "common/world/world.h"

namespace nxtmap::sim {

struct SimSonarOptions {
  double max_range_m = 0.5;                       // reliable range: beyond it, no echo
  double half_angle_rad = DegToRad(20.0);         // the cone
  int rays = 41;                                  // rays across the cone (1 degree apart)
  double noise_sigma_m = 0.02;                    // Gaussian range noise ...
  double max_error_m = 0.05;                      // ... clipped to +/- this
  double resolution_m = 0.01;                     // the NXT reports whole centimetres; 0: none
  // A smooth surface answers a ray only when the ray's incidence is at most this (beyond,
  // the sound is reflected away): a smooth wall at 60 degrees to the axis gives no echo.
  double smooth_max_incidence_rad = DegToRad(25.0);
  double soft_echo_probability = 0.3;             // per soft surface per ping
  double spurious_probability = 0.01;             // a uniform random range in (0, max_range]

  friend bool operator==(const SimSonarOptions&, const SimSonarOptions&) = default;
};

// One ping from a sensor at `sensor_pose` (position and acoustic axis) in `world`.
// Always makes the same number of draws for a given outcome path; deterministic per seed.
std::optional<double> SimulatePing(const world::World& world, const Pose2& sensor_pose,
                                   const SimSonarOptions& options, Rng& rng);
// The same, against precomputed Surfaces(world) (what SimSonar uses).
std::optional<double> SimulatePing(const std::vector<world::Obstacle>& surfaces,
                                   const Pose2& sensor_pose, const SimSonarOptions& options,
                                   Rng& rng);

// The robot time one ping of the NXT's sensor takes.
inline constexpr double kDefaultPingDurationS = 0.03;

// A RangeSensor on the simulated body: pings from the body's true pose composed with the
// sensor's `mount` (identity: at the centre, looking forward). With a `clock`, each ping
// takes `ping_duration_s` of robot time (clock->SleepFor).
class SimSonar final : public robot::RangeSensor {
 public:
  SimSonar(const SimRobot& robot, SimSonarOptions options, Rng& rng, Pose2 mount = {},
           Clock* clock = nullptr, double ping_duration_s = kDefaultPingDurationS);
  Result<std::optional<double>> Ping() override;

 private:
  const SimRobot& robot_;
  SimSonarOptions options_;
  Rng& rng_;
  Pose2 mount_;
  Clock* clock_;
  double ping_duration_s_;
};

}  // namespace nxtmap::sim
