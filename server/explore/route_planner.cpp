#include "server/explore/route_planner.h"

#include <algorithm>
#include <deque>

namespace nxtmap {

// Seed Algorithm 6, line by line: `opened` and `parents` are flat per-node arrays.
std::vector<NodeId> PlanRoute(const SearchNodes& nodes, NodeId current_node) {
  std::deque<NodeId> queue;
  std::vector<bool> opened(nodes.size(), false);
  std::vector<NodeId> parent(nodes.size(), -1);
  queue.push_back(current_node);
  opened[current_node] = true;
  while (!queue.empty()) {
    NodeId current = queue.front();
    queue.pop_front();
    for (NodeId node : nodes.ConnectedNodes(current)) {
      if (opened[node]) continue;
      if (!nodes.IsExplored(node)) {
        // Lines 14-19: the route runs from the first step to `node`, without current_node.
        std::vector<NodeId> route{node};
        while (current != current_node) {
          route.push_back(current);
          current = parent[current];
        }
        std::reverse(route.begin(), route.end());
        return route;
      }
      queue.push_back(node);
      opened[node] = true;
      parent[node] = current;
    }
  }
  return {};
}

}  // namespace nxtmap
