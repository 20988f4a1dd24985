#pragma once
// A planar pose: position in metres, heading in radians (counter-clockwise from +x),
// the heading always normalised to (-pi, pi].

#include "common/angle.h"
#include "common/vec2.h"

namespace nxtmap {

struct Pose2 {
  double x = 0.0;      // metres
  double y = 0.0;      // metres
  double theta = 0.0;  // radians, (-pi, pi]

  Vec2 Position() const { return {x, y}; }
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

inline Pose2 MakePose(double x_m, double y_m, double theta_rad) {
  return {x_m, y_m, NormaliseAngle(theta_rad)};
}

// a (+) b: b expressed in a's frame, returned in a's parent frame.
inline Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return MakePose(a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.theta + b.theta);
}

inline Pose2 Inverse(const Pose2& a) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return MakePose(-c * a.x - s * a.y, s * a.x - c * a.y, -a.theta);
}

// The pose of `to` in the frame of `from`: Compose(from, Between(from, to)) == to.
inline Pose2 Between(const Pose2& from, const Pose2& to) { return Compose(Inverse(from), to); }

// A point given in the pose's frame, returned in the parent frame.
inline Vec2 TransformPoint(const Pose2& pose, Vec2 p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
}

}  // namespace nxtmap
