#include "server/explore/search_nodes.h"

#include <cmath>
#include <string>

#include "common/check.h"

namespace nxtmap {
namespace {

// How many whole spacings fit between the centre and the edge of the region: a node may
// sit exactly on the edge (0.3 m in a 0.3 m half-width), since the border is a minimum
// distance (seed 3.3).
int HalfCount(double half_extent_m, double spacing_m) {
  return static_cast<int>(NodesPerHalfSide(half_extent_m, spacing_m));
}

}  // namespace

SearchNodes::SearchNodes(const ExploreOptions& options) : spacing_m_(options.spacing_m) {
  const Status valid = ValidateExploreOptions(options);
  NXTMAP_CHECK(valid.ok(), valid.ok() ? "" : valid.error().message.c_str());
  const AreaRect region = ExplorationRegion(options);
  half_cols_ = HalfCount(0.5 * region.width_m, spacing_m_);
  half_rows_ = HalfCount(0.5 * region.height_m, spacing_m_);
  // Row-major from the south-west corner; positions are computed from the centre outward
  // (centre + k * spacing) so the centre node is exactly the area's centre.
  for (int row = -half_rows_; row <= half_rows_; ++row) {
    for (int col = -half_cols_; col <= half_cols_; ++col) {
      SearchNode n;
      n.col = col;
      n.row = row;
      n.position = {region.centre.x + col * spacing_m_, region.centre.y + row * spacing_m_};
      nodes_.push_back(n);
    }
  }
  links_.assign(nodes_.size(), 0);
  for (NodeId id = 0; id < size(); ++id) {
    for (int k = 0; k < 4; ++k) {
      if (Find(nodes_[id].col + kSteps[k].first, nodes_[id].row + kSteps[k].second)) {
        links_[id] |= static_cast<std::uint8_t>(1u << k);
      }
    }
  }
}

const SearchNode& SearchNodes::node(NodeId id) const {
  NXTMAP_CHECK(id >= 0 && id < size(), "node id out of range");
  return nodes_[id];
}

NodeId SearchNodes::CentreNode() const { return *Find(0, 0); }

std::optional<NodeId> SearchNodes::Find(int col, int row) const {
  if (col < -half_cols_ || col > half_cols_ || row < -half_rows_ || row > half_rows_) {
    return std::nullopt;
  }
  return (row + half_rows_) * (2 * half_cols_ + 1) + (col + half_cols_);
}

std::vector<NodeId> SearchNodes::ConnectedNodes(NodeId id) const {
  const SearchNode& n = node(id);
  std::vector<NodeId> out;
  for (int k = 0; k < 4; ++k) {
    if (links_[id] & (1u << k)) out.push_back(*Find(n.col + kSteps[k].first, n.row + kSteps[k].second));
  }
  return out;
}

int SearchNodes::StepBetween(NodeId a, NodeId b) const {
  const SearchNode& na = node(a);
  const SearchNode& nb = node(b);
  for (int k = 0; k < 4; ++k) {
    if (nb.col - na.col == kSteps[k].first && nb.row - na.row == kSteps[k].second) return k;
  }
  return -1;
}

bool SearchNodes::Connected(NodeId a, NodeId b) const {
  const int k = StepBetween(a, b);
  return k >= 0 && (links_[a] & (1u << k)) != 0;
}

bool SearchNodes::RemoveConnection(NodeId a, NodeId b) {
  if (!Connected(a, b)) return false;
  links_[a] &= static_cast<std::uint8_t>(~(1u << StepBetween(a, b)));
  links_[b] &= static_cast<std::uint8_t>(~(1u << StepBetween(b, a)));
  return true;
}

bool SearchNodes::RestoreConnection(NodeId a, NodeId b) {
  const int k = StepBetween(a, b);
  if (k < 0 || Connected(a, b)) return false;
  links_[a] |= static_cast<std::uint8_t>(1u << k);
  links_[b] |= static_cast<std::uint8_t>(1u << StepBetween(b, a));
  return true;
}

std::vector<std::pair<NodeId, NodeId>> SearchNodes::Connections() const {
  std::vector<std::pair<NodeId, NodeId>> out;
  for (NodeId a = 0; a < size(); ++a) {
    for (NodeId b : ConnectedNodes(a)) {
      if (a < b) out.emplace_back(a, b);
    }
  }
  // Sorted by construction: a ascends, and of a's neighbours only east (a + 1) and
  // north (a + row length) are higher, in that order.
  return out;
}

void SearchNodes::MarkExplored(NodeId id) {
  NXTMAP_CHECK(id >= 0 && id < size(), "node id out of range");
  nodes_[id].explored = true;
}

int SearchNodes::ExploredCount() const {
  int count = 0;
  for (const SearchNode& n : nodes_) count += n.explored ? 1 : 0;
  return count;
}

}  // namespace nxtmap
