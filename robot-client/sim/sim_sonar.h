#pragma once
// The simulated NXT ultrasonic sensor. SimulateEchoes is a pure function of the world, the
// sensor pose, the options and the generator, and runs the model options.model names
// (sim_sonar_options.h): the NXT sensor as measured (nxt_sonar_model.h, the default) or the
// seed's (seed_sonar_model.h). SimSonar puts it on the simulated body as a RangeSensor.

#include <optional>
#include <vector>

#include "common/clock.h"
#include "common/pose2.h"
#include "common/rng.h"
#include "common/world/world.h"
#include "robot-client/hardware/range_sensor.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/sim/sim_sonar_options.h"

namespace nxtmap::sim {

// One ping from a sensor at `sensor_pose` (position and acoustic axis) in `world`: every
// echo in metres, nearest first, strictly ascending; empty for no echo (the NXT's 255).
// The seed model gives at most one. Deterministic per seed.
std::vector<double> SimulateEchoes(const std::vector<world::Obstacle>& surfaces,
                                   const Pose2& sensor_pose, const SimSonarOptions& options,
                                   Rng& rng);
// The first echo of the same ping (the same draws); nullopt for none.
std::optional<double> SimulatePing(const world::World& world, const Pose2& sensor_pose,
                                   const SimSonarOptions& options, Rng& rng);
// The same, against precomputed Surfaces(world) (what SimSonar uses).
std::optional<double> SimulatePing(const std::vector<world::Obstacle>& surfaces,
                                   const Pose2& sensor_pose, const SimSonarOptions& options,
                                   Rng& rng);

// Empty when `options` are usable, else what is wrong ("max_range_m must be > 0").
std::string SimSonarOptionsError(const SimSonarOptions& options);

// The robot time one ping of the NXT's sensor takes.
inline constexpr double kDefaultPingDurationS = 0.03;

// A RangeSensor on the simulated body: pings from the body's true pose composed with the
// sensor's `mount` (identity: at the centre, looking forward). With a `clock`, each ping
// takes `ping_duration_s` of robot time (clock->SleepFor).
class SimSonar final : public robot::RangeSensor {
 public:
  // Aborts (NXTMAP_CHECK) on invalid options; validate them where they are loaded.
  SimSonar(const SimRobot& robot, SimSonarOptions options, Rng& rng, Pose2 mount = {},
           Clock* clock = nullptr, double ping_duration_s = kDefaultPingDurationS);
  Result<robot::Echoes> PingEchoes() override;

 private:
  const SimRobot& robot_;
  SimSonarOptions options_;
  Rng& rng_;
  Pose2 mount_;
  Clock* clock_;
  double ping_duration_s_;
};

}  // namespace nxtmap::sim
