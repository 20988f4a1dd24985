#pragma once
// The seed's simulated sonar (seed 3.2 parameters; sim_sonar_options.h SeedSonarOptions):
// each ray across the cone answers from the first surface it meets (smooth surfaces only
// near normal incidence, soft ones only sometimes), the nearest answer wins, noise is
// added, and a rare spurious reading replaces it. Nothing answering within range gives
// nullopt (the NXT's 255). Kept draw for draw as the simulator had it, so the seed
// configuration reproduces its outputs byte for byte.

#include <optional>
#include <vector>

#include "common/pose2.h"
#include "common/rng.h"
#include "common/world/world.h"
#include "robot-client/sim/sim_sonar_options.h"

namespace nxtmap::sim {

// One ping of the seed's sensor at `sensor_pose` against Surfaces(world).
std::optional<double> SimulateSeedPing(const std::vector<world::Obstacle>& surfaces,
                                       const Pose2& sensor_pose, const SimSonarOptions& options,
                                       Rng& rng);

// `range_m` in whole steps of `resolution_m` (0: as is), at least one step: the NXT
// reports whole centimetres and 0 cm means something else.
double QuantiseRange(double range_m, double resolution_m);

}  // namespace nxtmap::sim
