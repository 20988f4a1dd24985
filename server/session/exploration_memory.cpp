#include "server/session/exploration_memory.h"

#include <algorithm>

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

std::vector<NodeId> ExplorationMemory::Route(SearchNodes& nodes, const PlanInputs& plan) {
  std::vector<NodeId> route = NextRoute(plan);
  if (route.empty() && !set_aside_.empty()) {
    // docs/algorithms.md "Reaching every node": nothing is left to reach without the links
    // set aside, so they are tried again.
    for (const auto& [a, b] : set_aside_) nodes.RestoreConnection(a, b);
    set_aside_.clear();
    route = NextRoute(plan);
  }
  return route;
}

}  // namespace nxtmap
