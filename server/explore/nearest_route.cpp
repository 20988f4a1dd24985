#include "server/explore/nearest_route.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>
#include <tuple>

#include "common/angle.h"
#include "common/check.h"

namespace nxtmap {
namespace {

// Dijkstra over (node, heading of arrival): the turn a step needs depends on the way the
// robot came in. Headings are the four grid directions, index 4 the start's own heading.
constexpr int kHeadings = 5;

double StepHeading(const SearchNode& a, const SearchNode& b) {
  return std::atan2(static_cast<double>(b.row - a.row), static_cast<double>(b.col - a.col));
}

int HeadingIndex(const SearchNode& a, const SearchNode& b) {
  if (b.col > a.col) return 0;
  if (b.row > a.row) return 1;
  if (b.col < a.col) return 2;
  return 3;
}

}  // namespace

std::vector<NodeId> PlanNearestRoute(const SearchNodes& nodes, const RouteRequest& request) {
  const std::size_t n = static_cast<std::size_t>(nodes.size());
  NXTMAP_CHECK(request.target.size() == n && request.passable.size() == n,
               "route request masks must have one entry a node");
  const double kInf = std::numeric_limits<double>::infinity();
  const auto state = [](NodeId node, int h) { return static_cast<std::size_t>(node) * kHeadings + h; };
  std::vector<double> cost(n * kHeadings, kInf);
  std::vector<std::size_t> parent(n * kHeadings, static_cast<std::size_t>(-1));
  // (cost, order of insertion, state): the insertion order breaks cost ties deterministically.
  using Entry = std::tuple<double, long, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  long order = 0;
  const std::size_t start = state(request.from, 4);
  cost[start] = 0.0;
  open.emplace(0.0, order++, start);
  const double spacing = nodes.spacing_m();
  while (!open.empty()) {
    const auto [c, unused_order, s] = open.top();
    open.pop();
    if (c > cost[s]) continue;
    const NodeId at = static_cast<NodeId>(s / kHeadings);
    const int h = static_cast<int>(s % kHeadings);
    if (at != request.from && request.target[static_cast<std::size_t>(at)]) {
      std::vector<NodeId> route;
      for (std::size_t t = s; t != start; t = parent[t]) route.push_back(static_cast<NodeId>(t / kHeadings));
      std::reverse(route.begin(), route.end());
      return route;
    }
    if (at != request.from && !request.passable[static_cast<std::size_t>(at)]) continue;
    const SearchNode& a = nodes.node(at);
    const double heading = h == 4 ? request.heading_rad : kPi / 2.0 * h;
    for (NodeId next : nodes.ConnectedNodes(at)) {
      const SearchNode& b = nodes.node(next);
      const double turn = std::abs(AngleDiff(StepHeading(a, b), heading));
      const double nc = c + spacing + request.turn_cost_m_per_rad * turn;
      const std::size_t ns = state(next, HeadingIndex(a, b));
      if (nc < cost[ns]) {
        cost[ns] = nc;
        parent[ns] = s;
        open.emplace(nc, order++, ns);
      }
    }
  }
  return {};
}

std::vector<bool> ReachableNodes(const SearchNodes& nodes, NodeId from,
                                 const std::vector<bool>& passable) {
  std::vector<bool> reached(static_cast<std::size_t>(nodes.size()), false);
  std::deque<NodeId> queue{from};
  reached[static_cast<std::size_t>(from)] = true;
  while (!queue.empty()) {
    const NodeId at = queue.front();
    queue.pop_front();
    if (at != from && !passable[static_cast<std::size_t>(at)]) continue;
    for (NodeId next : nodes.ConnectedNodes(at)) {
      if (reached[static_cast<std::size_t>(next)]) continue;
      reached[static_cast<std::size_t>(next)] = true;
      queue.push_back(next);
    }
  }
  return reached;
}

}  // namespace nxtmap
