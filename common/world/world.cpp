#include "common/world/world.h"

namespace nxtmap::world {

const char* ToString(Material material) {
  switch (material) {
    case Material::kNormal: return "normal";
    case Material::kSmooth: return "smooth";
    case Material::kSoft: return "soft";
  }
  return "unknown";
}

std::vector<Obstacle> Surfaces(const World& world) {
  std::vector<Obstacle> out = world.obstacles;
  if (world.walls) {
    const double w = world.width_m, h = world.height_m;
    out.push_back({Segment{{0.0, 0.0}, {w, 0.0}}, Material::kNormal});
    out.push_back({Segment{{w, 0.0}, {w, h}}, Material::kNormal});
    out.push_back({Segment{{w, h}, {0.0, h}}, Material::kNormal});
    out.push_back({Segment{{0.0, h}, {0.0, 0.0}}, Material::kNormal});
  }
  return out;
}

}  // namespace nxtmap::world
