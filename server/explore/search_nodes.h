#pragma once
// The search nodes of the exploration (docs/algorithms.md "Search nodes and routes"; seed 3.3,
// "Search Node Initialisation", Figure 3.7): a uniform grid of positions inside the mapped
// area shrunk by the border, placed outward from the centre node (where the robot always
// starts) at `spacing_m`; each node starts connected to its horizontal and vertical
// neighbours; a connection found blocked is removed for good. A plain value type: copying
// it (for a snapshot) copies a few small vectors.

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "common/vec2.h"
#include "server/explore/explore_options.h"

namespace nxtmap {

using NodeId = int;

struct SearchNode {
  // Grid coordinates relative to the centre node: position = centre + spacing * (col, row).
  int col = 0;
  int row = 0;
  Vec2 position;  // metres, map frame
  bool explored = false;
};

class SearchNodes {
 public:
  // Places the nodes; `options` must pass ValidateExploreOptions (checked).
  explicit SearchNodes(const ExploreOptions& options);

  int size() const { return static_cast<int>(nodes_.size()); }
  const SearchNode& node(NodeId id) const;
  const std::vector<SearchNode>& nodes() const { return nodes_; }
  double spacing_m() const { return spacing_m_; }

  // The node at the centre of the area, where the robot starts (seed 3.3).
  NodeId CentreNode() const;
  // The node at grid coordinates (col, row) relative to the centre, if there is one.
  std::optional<NodeId> Find(int col, int row) const;
  // Columns run -half_cols..half_cols, rows -half_rows..half_rows.
  int half_cols() const { return half_cols_; }
  int half_rows() const { return half_rows_; }

  // The neighbours still connected to `id`, in the fixed order east (+x), north (+y),
  // west (-x), south (-y): between zero and four nodes (Algorithm 6's connectednodes).
  // The fixed order is what makes route ties break the same way every run.
  std::vector<NodeId> ConnectedNodes(NodeId id) const;
  bool Connected(NodeId a, NodeId b) const;
  // Removes the connection between neighbours `a` and `b` (seed 3.3, "Route Traversal":
  // a blocked move is never planned again). False when they were not connected.
  bool RemoveConnection(NodeId a, NodeId b);
  // Connects neighbours `a` and `b` again (a blocked link to be tried once more,
  // docs/algorithms.md "Reaching every node"). False when they are not neighbours or were
  // connected already.
  bool RestoreConnection(NodeId a, NodeId b);
  // Every remaining connection once, as (lower id, higher id), sorted.
  std::vector<std::pair<NodeId, NodeId>> Connections() const;

  bool IsExplored(NodeId id) const { return node(id).explored; }
  void MarkExplored(NodeId id);
  int ExploredCount() const;

 private:
  // Direction bits, in ConnectedNodes order.
  static constexpr std::array<std::pair<int, int>, 4> kSteps = {
      {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
  // Which of kSteps leads from `a` to its neighbour `b`, or -1 when they are not neighbours.
  int StepBetween(NodeId a, NodeId b) const;

  double spacing_m_ = 0.0;
  int half_cols_ = 0;
  int half_rows_ = 0;
  std::vector<SearchNode> nodes_;
  std::vector<std::uint8_t> links_;  // per node: bit k set when connected along kSteps[k]
};

}  // namespace nxtmap
