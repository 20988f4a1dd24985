#pragma once
// Options of a mapping session (docs/algorithms.md "Session flow"; seed Figure 4.2): the map set,
// the exploration and the sweep. Loaded from YAML by options_yaml.h; defaults are the
// seed's evaluation (seed 5).

#include <cstdint>

#include "server/explore/explore_options.h"
#include "server/mapping/particle_set.h"
#include "server/session/robot.h"

namespace nxtmap {

// How often the session re-orders the move back to the previous node after a blocked move
// (seed 3.3 "Route Traversal") before it sweeps where the robot stands: the way back was
// free a moment ago, so a repeated block means the robot is stuck there.
inline constexpr int kDefaultBackOffAttempts = 3;

// The pose the robot is synchronised to after every sweep. kBestMap is the seed's (4.3,
// the default); kWeightedMean (ParticleSet::WeightedMeanPose) is our option: when the
// weights are nearly flat the best map is close to a random pick, and the mean is not
// (measured in tools/experiments/README.md).
enum class SynchroniseTo { kBestMap, kWeightedMean };

// The preset a config started from (presets.h).
enum class Preset { kSeed, kDefault };

struct SessionOptions {
  Preset preset = Preset::kSeed;
  ParticleSetOptions mapping;
  // The mapping grid is centred on explore.area.centre, where the robot starts.
  ExploreOptions explore;
  // Seed 4.3: 23 readings 15 degrees apart.
  SweepSpec sweep{kSweepReadings, kSweepStepRad};
  // The seed of the Rng the caller builds for the session; kept here so the effective
  // options written to a session log reproduce the run.
  std::uint64_t seed = 1;
  int max_back_off_attempts = kDefaultBackOffAttempts;
  SynchroniseTo synchronise_to = SynchroniseTo::kBestMap;
  // The robot's heading at the start node in the map frame (the seed's maps start at 0: the
  // map's x axis is the way the robot first faces). A simulated session sets the world's
  // start heading, so the maps come out in the world's frame.
  double start_heading_rad = 0.0;
};

}  // namespace nxtmap
