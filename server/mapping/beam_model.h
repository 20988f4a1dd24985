#pragma once
// The long-range sonar model (docs/sensor_model.md "The beam model"): what one reading of the
// NXT ultrasonic sensor says about the cells of its cone, as pure functions of a cell's
// distance and angle off the acoustic axis. The echo is the nearest surface anywhere in the
// cone, so every cell of the cone nearer than the echo is evidence of free space, and the
// surface is somewhere on the arc at the echo's range; how the arc's evidence is shared
// between its cells is the inserter's business (sweep_evidence_inserter.h), since it depends
// on what the map already knows. The seed's cone model (perception_model.h) stays as it was.

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/angle.h"

namespace nxtmap {

struct BeamModelOptions {
  // The sensor's largest answer: 255 cm means nothing answered; a reading at or beyond this
  // is no echo.
  double max_range_m = 2.54;
  // Walls answer reliably up to here; beyond it a miss is as likely as an echo, so the
  // evidence of free space and of surface fades to nothing at max_range_m.
  double reliable_range_m = 1.6;
  // Half the cone: the robot's own description of its sensor sets it when it has one.
  double half_angle_rad = DegToRad(15.0);
  // Nearer than this the sensor cannot hear its own echo; such a reading is left out.
  double min_range_m = 0.07;
  // The sensor's calibration, reading = range_scale * true + range_offset_m; the model
  // works on the true range this gives back.
  double range_scale = 0.976;
  double range_offset_m = 0.019;
  // The range's standard deviation at range r: sigma_m + sigma_per_m * r.
  double sigma_m = 0.017;
  double sigma_per_m = 0.01;
  // The surface band: within this many sigma of the echo's range; free space ends there.
  double band_sigmas = 0.8;
  // Log-odds of one reading's evidence near the axis: free space nearer than the echo
  // (negative), and the surface on the arc (positive, shared by the arc model).
  double free_log_odds = -0.85;
  double occupied_log_odds = 3.0;
  // The arc model: an arc cell's share of the occupied evidence is (q / q_best)^arc_sharpness,
  // q = P(occ) x the arc's profile there; and the prior that the echo came from angle a off
  // the axis falls from 1 on the axis to arc_edge_weight at the cone's edge (the sensor is
  // most sensitive on its axis).
  double arc_sharpness = 1.0;
  double arc_edge_weight = 1.0;
  // How many equally likely cells an arc may spread its evidence over undiluted: with n of
  // them (the sum of q / q_best), each gets min(1, arc_spread_cells / n) of it, since "one of
  // n unknown cells is occupied" says little of each (Bayes: P = p / (1 - (1 - p)^n)). 0: no
  // dilution.
  double arc_spread_cells = 8.0;
  // A no-echo reading's free-space evidence as a fraction of an echo's: smooth walls at
  // oblique incidence and soft targets are missed, so "nothing" is weaker evidence.
  double no_echo_free_fraction = 0.4;
  // A later echo's surface evidence as a fraction of the first echo's. 0 by default: the
  // likelihood counts later echoes (the echo may have come from any of them), but their arcs
  // put phantom surfaces into the maps (measured: occupied precision 0.72 against 0.82).
  double later_echo_fraction = 0.0;

  friend bool operator==(const BeamModelOptions&, const BeamModelOptions&) = default;
};

// The true range of a reported one (the calibration undone); nullopt for no echo, for a
// reading at or beyond the maximum range, and for one nearer than the minimum range.
inline std::optional<double> TrueRange(const std::optional<double>& reported_m,
                                       const BeamModelOptions& o) {
  if (!reported_m.has_value() || *reported_m >= o.max_range_m) return std::nullopt;
  const double r = (*reported_m - o.range_offset_m) / o.range_scale;
  if (r < o.min_range_m) return std::nullopt;
  return r;
}

// A reading's range spread at true range r.
inline double RangeSigma(double range_m, const BeamModelOptions& o) {
  return o.sigma_m + o.sigma_per_m * range_m;
}

// How much a reading says at distance d: 1 up to the reliable range, then falling
// linearly to 0 at the maximum range.
inline double RangeReliability(double distance_m, const BeamModelOptions& o) {
  if (distance_m <= o.reliable_range_m) return 1.0;
  if (distance_m >= o.max_range_m) return 0.0;
  return (o.max_range_m - distance_m) / (o.max_range_m - o.reliable_range_m);
}

// How much a reading says at angle a off its axis: 1 within the inner 70 % of the cone,
// falling linearly to 0 at its edge, since the edge of the beam is not sharp.
inline double ConeEdgeWeight(double angle_off_axis_rad, const BeamModelOptions& o) {
  constexpr double kInner = 0.7;
  const double u = angle_off_axis_rad / o.half_angle_rad;
  if (u <= kInner) return 1.0;
  if (u >= 1.0) return 0.0;
  return (1.0 - u) / (1.0 - kInner);
}

// Where the free space of a reading of true range r ends: band_sigmas before the echo, so
// the surface band is never called free. A no-echo reading is free to the maximum range.
inline double FreeEnd(const std::optional<double>& true_range_m, const BeamModelOptions& o) {
  if (!true_range_m.has_value()) return o.max_range_m;
  return std::max(0.0, *true_range_m - o.band_sigmas * RangeSigma(*true_range_m, o));
}

// The free-space log-odds a reading adds at (distance, angle): 0 outside the cone or past
// FreeEnd, else free_log_odds weighted by the cone's edge, the range's reliability and, for
// no echo, no_echo_free_fraction.
inline double FreeLogOdds(double distance_m, double angle_off_axis_rad,
                          const std::optional<double>& true_range_m, const BeamModelOptions& o) {
  if (angle_off_axis_rad >= o.half_angle_rad || distance_m >= FreeEnd(true_range_m, o)) return 0.0;
  const double kind = true_range_m.has_value() ? 1.0 : o.no_echo_free_fraction;
  return o.free_log_odds * kind * ConeEdgeWeight(angle_off_axis_rad, o) *
         RangeReliability(distance_m, o);
}

// The arc model's prior over where on the arc the echo came from, at angle a off the axis:
// 1 on the axis, arc_edge_weight at the edge, quadratic between.
inline double ArcAnglePrior(double angle_off_axis_rad, const BeamModelOptions& o) {
  const double u = std::min(1.0, angle_off_axis_rad / o.half_angle_rad);
  return 1.0 - (1.0 - o.arc_edge_weight) * u * u;
}

// The surface profile across the arc of an echo at true range r: exp(-(d - r)^2 / 2 s^2)
// within band_sigmas of r (0 beyond), s = RangeSigma(r).
inline double ArcProfile(double distance_m, double true_range_m, const BeamModelOptions& o) {
  const double s = RangeSigma(true_range_m, o);
  const double u = (distance_m - true_range_m) / s;
  if (std::abs(u) > o.band_sigmas) return 0.0;
  return std::exp(-0.5 * u * u);
}

}  // namespace nxtmap
