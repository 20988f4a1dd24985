#pragma once
// Which search nodes a robot could reach at all: the ground truth an exploration is judged
// against (tools/experiments/README.md). A node is reachable when the robot's body, a disc,
// fits there and can slide there from the start node along links between horizontal and
// vertical neighbours, each link swept by the disc against the world's surfaces.

#include <vector>

#include "common/vec2.h"
#include "common/world/world.h"

namespace nxtmap::experiments {

// Per node of `positions` (a grid `spacing_m` apart): reachable from the node nearest
// `world.start` by a disc of `radius_m`.
std::vector<bool> ReachableNodes(const world::World& world, const std::vector<Vec2>& positions,
                                 double spacing_m, double radius_m);

}  // namespace nxtmap::experiments
