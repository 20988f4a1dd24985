#include "robot-client/hardware/wheel_degrees.h"

#include "common/angle.h"

namespace nxtmap::robot {
namespace {

constexpr double kDegreesPerTurn = 360.0;

}  // namespace

double WheelDegreesForDistance(double distance_m, double wheel_diameter_m) {
  return distance_m / (kPi * wheel_diameter_m) * kDegreesPerTurn;
}

double WheelDegreesForTurn(double angle_rad, double track_width_m, double wheel_diameter_m) {
  return WheelDegreesForDistance(angle_rad * 0.5 * track_width_m, wheel_diameter_m);
}

}  // namespace nxtmap::robot
