#pragma once
// The next route of an exploration and, at its end, why the nodes left were not explored
// (docs/algorithms.md "Exploration strategies", "Route order", "Reaching every node"). Pure
// functions of the search nodes, the best map and the options; the session calls them.

#include <vector>

#include "common/pose2.h"
#include "common/sweep_spec.h"
#include "server/explore/explore_options.h"
#include "server/explore/search_nodes.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"
#include "server/session/unexplored_counts.h"

namespace nxtmap {

// What the map says of the ground at a node: kOccupied when a cell within clearance_m of
// it is shown occupied, kFree when the node's own cell is known free, kUnknown otherwise.
enum class NodeGround { kUnknown, kFree, kOccupied };

struct PlanInputs {
  const SearchNodes& nodes;
  const OccupancyGrid& map;   // the best map's grid
  NodeId current = 0;         // the node the robot is at
  double heading_rad = 0.0;   // the robot's heading there
  const ExploreOptions& explore;
  const SonarOptions& sonar;
  const SweepSpec& sweep;     // a full sweep
};

std::vector<NodeGround> GroundAtNodes(const SearchNodes& nodes, const OccupancyGrid& map,
                                      double clearance_m);

// The route to the next target (the current node excluded, the target last), or empty when
// the exploration is done: the seed's breadth-first route (seed_bfs with bfs order) or the
// cheapest route to the strategy's nearest target.
std::vector<NodeId> NextRoute(const PlanInputs& in);

// Why the unexplored nodes were left when NextRoute found nothing more.
UnexploredCounts CountUnexplored(const PlanInputs& in);

}  // namespace nxtmap
