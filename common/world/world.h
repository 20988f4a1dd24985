#pragma once
// The world model: a rectangular area (origin at the lower-left corner, metres, radians),
// optional walls along its edges, the robot's start pose, and obstacles (box, circle,
// polygon, segment), each with an acoustic material. The simulator moves and pings in it,
// the scorer judges maps against it and the GUI draws it; world_file.h reads it from YAML
// (the format: common/world/README.md) and arenas.h holds the built-in ones.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/pose2.h"
#include "common/vec2.h"

namespace nxtmap::world {

// How a surface returns sound (seed 3.2: smooth surfaces at an angle reflect sound
// away; soft, damping ones reflect too little).
enum class Material {
  kNormal,  // diffuse: answers from any angle
  kSmooth,  // specular: no echo at steep incidence
  kSoft,    // absorbing: often no echo
};
const char* ToString(Material material);

// Axis-aligned box: lower-left corner, width (x) and height (y).
struct Box {
  Vec2 min;
  double width_m = 0.0;
  double height_m = 0.0;
  friend bool operator==(const Box&, const Box&) = default;
};
struct Circle {
  Vec2 centre;
  double radius_m = 0.0;
  friend bool operator==(const Circle&, const Circle&) = default;
};
// A closed simple polygon, at least 3 vertices, either winding.
struct Polygon {
  std::vector<Vec2> vertices;
  friend bool operator==(const Polygon&, const Polygon&) = default;
};
// A thin wall between two distinct points; both faces answer.
struct Segment {
  Vec2 a;
  Vec2 b;
  friend bool operator==(const Segment&, const Segment&) = default;
};

using Shape = std::variant<Box, Circle, Polygon, Segment>;

struct Obstacle {
  Shape shape;
  Material material = Material::kNormal;
  friend bool operator==(const Obstacle&, const Obstacle&) = default;
};

struct World {
  std::string name;
  double width_m = 1.6;
  double height_m = 1.6;
  bool walls = true;  // four normal walls along the edges of the area
  Pose2 start;
  std::vector<Obstacle> obstacles;
  friend bool operator==(const World&, const World&) = default;
};

// Every obstacle of the world, the walls (when `walls`) appended as four segments of
// material normal: what geometry.h casts rays and collides against.
std::vector<Obstacle> Surfaces(const World& world);

}  // namespace nxtmap::world
