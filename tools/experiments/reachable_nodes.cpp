#include "tools/experiments/reachable_nodes.h"

#include <cmath>
#include <deque>

#include "common/world/geometry.h"

namespace nxtmap::experiments {

std::vector<bool> ReachableNodes(const world::World& world, const std::vector<Vec2>& positions,
                                 double spacing_m, double radius_m) {
  std::vector<bool> reached(positions.size(), false);
  if (positions.empty()) return reached;
  const std::vector<world::Obstacle> surfaces = world::Surfaces(world);
  std::size_t start = 0;
  for (std::size_t i = 1; i < positions.size(); ++i) {
    if (Norm(positions[i] - world.start.Position()) < Norm(positions[start] - world.start.Position())) {
      start = i;
    }
  }
  if (world::DiscCollides(surfaces, positions[start], radius_m)) return reached;
  const double slack = 1e-6 * spacing_m;
  std::deque<std::size_t> queue{start};
  reached[start] = true;
  while (!queue.empty()) {
    const std::size_t a = queue.front();
    queue.pop_front();
    for (std::size_t b = 0; b < positions.size(); ++b) {
      if (reached[b]) continue;
      const Vec2 d = positions[b] - positions[a];
      const bool neighbour = (std::abs(std::abs(d.x) - spacing_m) < slack && std::abs(d.y) < slack) ||
                             (std::abs(std::abs(d.y) - spacing_m) < slack && std::abs(d.x) < slack);
      if (!neighbour) continue;
      const Vec2 dir{d.x / spacing_m, d.y / spacing_m};
      if (world::FreeTravel(surfaces, positions[a], dir, spacing_m, radius_m) < spacing_m - slack) continue;
      reached[b] = true;
      queue.push_back(b);
    }
  }
  return reached;
}

}  // namespace nxtmap::experiments
