#include "server/session/exploration_memory.h"

#include <algorithm>

#include "server/explore/nearest_route.h"
#include "server/session/corridor_view.h"
#include "server/session/informative_sweep.h"

namespace nxtmap {

ExplorationMemory::ExplorationMemory(int node_count)
    : swept_(static_cast<std::size_t>(node_count), false),
      unknown_after_sweep_m2_(static_cast<std::size_t>(node_count), 0.0) {}

SweepSpec ExplorationMemory::SweepAt(NodeId node, const SearchNodes& nodes,
                                     const OccupancyGrid& best, const Pose2& pose,
                                     const SweepSpec& full, const SonarOptions& sonar,
                                     const ExploreOptions& explore) const {
  if (explore.sweeps == SweepPolicy::kFull) return full;  // seed Figure 4.2
  const std::size_t i = static_cast<std::size_t>(node);
  // A node is swept again only when the map there has lost what its last sweep gave it
  // (the best map is now another, say).
  if (swept_[i] && UnknownAround(best, nodes.node(node).position, full, sonar) <=
                       unknown_after_sweep_m2_[i] + explore.min_reading_gain_m2) {
    return {0, full.step_rad};
  }
  return InformativeSweep(best, pose, full, sonar, explore.min_reading_gain_m2);
}

void ExplorationMemory::NoteSwept(NodeId node, const SearchNodes& nodes, const OccupancyGrid& best,
                                  const SweepSpec& full, const SonarOptions& sonar,
                                  const ExploreOptions& explore) {
  const std::size_t i = static_cast<std::size_t>(node);
  swept_[i] = true;
  if (explore.sweeps == SweepPolicy::kInformative) {
    unknown_after_sweep_m2_[i] = UnknownAround(best, nodes.node(node).position, full, sonar);
  }
}

void ExplorationMemory::NoteBlocked(NodeId a, NodeId b, int link_tries) {
  const std::pair<NodeId, NodeId> link = std::minmax(a, b);
  if (++link_blocks_[link] < link_tries) set_aside_.push_back(link);
}

namespace {

// How many unexplored nodes the map shows free a route over free or explored nodes could
// reach from plan.current. Unknown ground does not count: beyond an outer wall everything
// is unknown, and that is not a room worth a second try.
int OpenUnexplored(const SearchNodes& nodes, const PlanInputs& plan,
                   const std::vector<NodeGround>& ground) {
  std::vector<bool> passable(static_cast<std::size_t>(nodes.size()));
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(id);
    passable[i] = nodes.IsExplored(id) || ground[i] == NodeGround::kFree;
  }
  const std::vector<bool> reached = ReachableNodes(nodes, plan.current, passable);
  int count = 0;
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(id);
    count += reached[i] && passable[i] && !nodes.IsExplored(id) ? 1 : 0;
  }
  return count;
}

}  // namespace

std::vector<NodeId> ExplorationMemory::Route(SearchNodes& nodes, const PlanInputs& plan) {
  std::vector<NodeId> route = NextRoute(plan);
  if (!route.empty() || set_aside_.empty()) return route;
  // docs/algorithms.md "Reaching every node": nothing is left to reach without the links set
  // aside, so they are tried again when they lead on to a part of the area the map shows
  // free (a room behind a doorway), not to a node or two in a corner; and only those the
  // new route drives, so that a retry costs one trip, not a tour of every link blocked.
  const std::vector<NodeGround> ground = GroundAtNodes(nodes, plan.map, plan.explore.clearance_m);
  const int before = OpenUnexplored(nodes, plan, ground);
  // A link the map now shows a wall across (a node beyond an outer wall the sonar's missed
  // echoes made look free) is not tried again; a doorway grazed at a jamb is.
  for (const auto& [a, b] : set_aside_) {
    const CorridorView across = ViewCorridor(plan.map, nodes.node(a).position,
                                             nodes.node(b).position, plan.explore.clearance_m);
    if (across.occupied == 0) nodes.RestoreConnection(a, b);
  }
  const bool worth_it = OpenUnexplored(nodes, plan, ground) - before >= plan.explore.retry_min_nodes;
  if (worth_it) route = NextRoute(plan);
  std::vector<std::pair<NodeId, NodeId>> driven;
  NodeId from = plan.current;
  for (NodeId to : route) {
    driven.push_back(std::minmax(from, to));
    from = to;
  }
  std::vector<std::pair<NodeId, NodeId>> still_aside;
  for (const auto& link : set_aside_) {
    if (std::find(driven.begin(), driven.end(), link) != driven.end()) continue;
    nodes.RemoveConnection(link.first, link.second);
    still_aside.push_back(link);
  }
  set_aside_ = std::move(still_aside);
  return route;
}

}  // namespace nxtmap
