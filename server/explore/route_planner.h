#pragma once
// Route planning over the search nodes (docs/algorithms.md "Search nodes and routes"; seed
// Algorithm 6, GET_NEXT_ROUTE): breadth-first search from the current node over connected
// nodes to the nearest node not yet explored.

#include <vector>

#include "server/explore/search_nodes.h"

namespace nxtmap {

// The route from `current` to the nearest (in hops) unexplored node reachable over
// connections, excluding `current` and ending at that node. Empty when every reachable
// node is explored: exploration is finished. Only explored nodes are passed through, as
// in the seed. Ties between equally near nodes go to the one found first, expanding
// neighbours in SearchNodes::ConnectedNodes order (east, north, west, south), so the same
// nodes always give the same route.
std::vector<NodeId> PlanRoute(const SearchNodes& nodes, NodeId current);

}  // namespace nxtmap
