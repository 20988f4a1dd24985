#pragma once
// Angles: radians inside, normalised to (-pi, pi] (docs/algorithms.md, "Units everywhere").

#include <cmath>
#include <numbers>

namespace nxtmap {

inline constexpr double kPi = std::numbers::pi;

// The one angle normalisation in the project: maps any finite angle to (-pi, pi].
inline double NormaliseAngle(double angle_rad) {
  double a = std::fmod(angle_rad, 2.0 * kPi);  // (-2pi, 2pi)
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Smallest signed difference a - b, normalised.
inline double AngleDiff(double a_rad, double b_rad) { return NormaliseAngle(a_rad - b_rad); }

}  // namespace nxtmap
