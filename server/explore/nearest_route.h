#pragma once
// Routes by robot time rather than hops (docs/algorithms.md "Route order"): the cheapest
// route over connected search nodes to the nearest target, where a route costs its length
// plus the turning it needs, both in metres (a radian of turning costs turn_cost_m_per_rad
// metres of driving: the robot's turning speed against its driving speed). The seed's
// breadth-first PlanRoute (route_planner.h) counts hops and ignores turning.

#include <vector>

#include "server/explore/search_nodes.h"

namespace nxtmap {

struct RouteRequest {
  NodeId from = 0;
  double heading_rad = 0.0;            // the robot's heading at `from`
  double turn_cost_m_per_rad = 0.0;
  std::vector<bool> target;            // per node: a route may end there
  std::vector<bool> passable;          // per node: a route may pass through it
};

// The route from request.from (excluded) to the target of least cost (included), passing
// only through passable nodes; empty when no target can be reached. Ties go to the target
// found first, neighbours expanded east, north, west, south, so the same request always
// gives the same route. `from` itself is never a target.
std::vector<NodeId> PlanNearestRoute(const SearchNodes& nodes, const RouteRequest& request);

// Per node: whether it can be reached from `from` over connections, passing only through
// passable nodes (a node reached need not be passable itself).
std::vector<bool> ReachableNodes(const SearchNodes& nodes, NodeId from,
                                 const std::vector<bool>& passable);

}  // namespace nxtmap
