#include "server/app/formats/map_picture.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "common/angle.h"

namespace nxtmap::app {
namespace {

constexpr Rgb kNodeExplored{40, 170, 60};
constexpr Rgb kNodeOpen{240, 150, 20};
constexpr Rgb kConnection{150, 190, 235};
constexpr Rgb kEstimate{30, 80, 220};
constexpr Rgb kOdometry{220, 40, 40};
constexpr Rgb kTruth{120, 200, 120};

// World -> picture pixel.
struct Projection {
  Vec2 origin;
  double resolution_m;
  int scale;
  int height_px;
  int X(double x) const {
    return static_cast<int>(std::floor((x - origin.x) / resolution_m * scale));
  }
  int Y(double y) const {
    return height_px - 1 - static_cast<int>(std::floor((y - origin.y) / resolution_m * scale));
  }
};

void DrawSegment(RgbImage& image, const Projection& p, Vec2 a, Vec2 b, Rgb colour, int thickness) {
  image.DrawLine(p.X(a.x), p.Y(a.y), p.X(b.x), p.Y(b.y), colour, thickness);
}

void DrawWorld(RgbImage& image, const Projection& p, const world::World& world) {
  for (const world::Obstacle& o : world::Surfaces(world)) {
    if (const auto* box = std::get_if<world::Box>(&o.shape)) {
      const Vec2 a = box->min, b{a.x + box->width_m, a.y},
                 c{a.x + box->width_m, a.y + box->height_m}, d{a.x, a.y + box->height_m};
      DrawSegment(image, p, a, b, kTruth, 1);
      DrawSegment(image, p, b, c, kTruth, 1);
      DrawSegment(image, p, c, d, kTruth, 1);
      DrawSegment(image, p, d, a, kTruth, 1);
    } else if (const auto* circle = std::get_if<world::Circle>(&o.shape)) {
      image.DrawCircle(p.X(circle->centre.x), p.Y(circle->centre.y),
                       std::max(1, static_cast<int>(circle->radius_m / p.resolution_m * p.scale)),
                       kTruth);
    } else if (const auto* poly = std::get_if<world::Polygon>(&o.shape)) {
      for (std::size_t i = 0; i < poly->vertices.size(); ++i) {
        DrawSegment(image, p, poly->vertices[i], poly->vertices[(i + 1) % poly->vertices.size()],
                    kTruth, 1);
      }
    } else if (const auto* seg = std::get_if<world::Segment>(&o.shape)) {
      DrawSegment(image, p, seg->a, seg->b, kTruth, 1);
    }
  }
}

void DrawPath(RgbImage& image, const Projection& p, const std::vector<Pose2>& path, Rgb colour,
              int thickness) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    DrawSegment(image, p, path[i].Position(), path[i + 1].Position(), colour, thickness);
  }
  for (const Pose2& pose : path) image.FillDisc(p.X(pose.x), p.Y(pose.y), thickness + 1, colour);
  if (!path.empty()) {  // the last pose's heading
    const Pose2& last = path.back();
    const double len = 0.06;
    DrawSegment(image, p, last.Position(),
                last.Position() + len * Vec2{std::cos(last.theta), std::sin(last.theta)}, colour,
                thickness);
  }
}

}  // namespace

RgbImage DrawMapPicture(const MapPictureInput& input, int target_size_px) {
  const GridGeometry& g = input.grid->geometry();
  const int scale = std::max(1, target_size_px / std::max(g.width(), g.height()));
  const int width_px = g.width() * scale, height_px = g.height() * scale;
  RgbImage image(width_px, height_px);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const double p_occ = input.grid->Probability({x, y});
      const auto v = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - p_occ)));
      const int top = (g.height() - 1 - y) * scale;
      image.FillRect(x * scale, top, x * scale + scale - 1, top + scale - 1, {v, v, v});
    }
  }
  const Projection p{g.origin(), g.resolution_m(), scale, height_px};
  if (input.world != nullptr) DrawWorld(image, p, *input.world);
  const int node_radius = std::max(2, scale * 2);
  if (input.nodes != nullptr) {
    for (const auto& [a, b] : input.nodes->Connections()) {
      DrawSegment(image, p, input.nodes->node(a).position, input.nodes->node(b).position,
                  kConnection, std::max(1, scale / 2));
    }
  }
  DrawPath(image, p, input.odometry_path, kOdometry, std::max(1, scale / 2));
  DrawPath(image, p, input.estimated_path, kEstimate, std::max(1, scale / 2));
  if (input.nodes != nullptr) {
    for (NodeId id = 0; id < input.nodes->size(); ++id) {
      const SearchNode& n = input.nodes->node(id);
      image.FillDisc(p.X(n.position.x), p.Y(n.position.y), node_radius,
                     n.explored ? kNodeExplored : kNodeOpen);
      if (input.current_node == id) {
        image.DrawCircle(p.X(n.position.x), p.Y(n.position.y), node_radius + 3, {0, 0, 0});
      }
    }
  }
  return image;
}

}  // namespace nxtmap::app
