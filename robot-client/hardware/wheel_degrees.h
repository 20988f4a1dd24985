#pragma once
// How far a differential drive's wheels turn for a motion: what the NXT drive commands its
// motors and what the simulated and fake drives count, so that all of them agree on the
// wheels' degrees (the TACHO_REPORT) for the same motion.

namespace nxtmap::robot {

// Degrees a wheel of `wheel_diameter_m` turns to roll `distance_m` (negative: backwards).
double WheelDegreesForDistance(double distance_m, double wheel_diameter_m);

// Degrees each wheel turns for a turn in place by `angle_rad`: each rolls an arc of
// angle x track / 2, the right wheel forwards and the left one backwards for a positive
// (counter-clockwise) turn. Returns the right wheel's; the left one's is its negation.
double WheelDegreesForTurn(double angle_rad, double track_width_m, double wheel_diameter_m);

}  // namespace nxtmap::robot
