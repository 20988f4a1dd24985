#include "tools/motion_harness/motion_clouds.h"

#include <cmath>
#include <cstdio>

#include "common/angle.h"

namespace nxtmap::tools {

std::vector<Movement> SeedMovements() {
  return {{"straight 0.3 m", MakePose(kMoveLength_m, 0.0, 0.0)},
          {"turn 90 deg + 0.3 m", MakePose(0.0, kMoveLength_m, DegToRad(90.0))}};
}

Cloud SampleCloud(const Movement& movement, int samples, const MotionNoise& noise, Rng& rng) {
  Cloud cloud{movement, {}, {}};
  const Pose2 start;
  cloud.ends.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    cloud.ends.push_back(SampleMotion(start, start, movement.odom_current, noise, rng));
  }
  cloud.spread = SpreadOf(cloud.ends, movement.odom_current.theta);
  return cloud;
}

Spread SpreadOf(const std::vector<Pose2>& poses, double nominal_theta_rad) {
  Spread s;
  const double n = static_cast<double>(poses.size());
  if (poses.empty()) return s;
  double mean_dtheta = 0.0;
  for (const Pose2& p : poses) {
    s.mean_x_m += p.x / n;
    s.mean_y_m += p.y / n;
    mean_dtheta += AngleDiff(p.theta, nominal_theta_rad) / n;
  }
  s.mean_theta_rad = NormaliseAngle(nominal_theta_rad + mean_dtheta);
  if (poses.size() < 2) return s;
  double vx = 0.0, vy = 0.0, vt = 0.0;
  for (const Pose2& p : poses) {
    vx += (p.x - s.mean_x_m) * (p.x - s.mean_x_m);
    vy += (p.y - s.mean_y_m) * (p.y - s.mean_y_m);
    const double dt = AngleDiff(p.theta, nominal_theta_rad) - mean_dtheta;
    vt += dt * dt;
  }
  s.sd_x_m = std::sqrt(vx / (n - 1.0));
  s.sd_y_m = std::sqrt(vy / (n - 1.0));
  s.sd_theta_rad = std::sqrt(vt / (n - 1.0));
  return s;
}

std::string FormatSpread(const Cloud& cloud) {
  const Spread& s = cloud.spread;
  char line[256];
  std::snprintf(line, sizeof line,
                "%-20s n=%zu  x mean %+.4f sd %.4f m  y mean %+.4f sd %.4f m  "
                "heading mean %+.2f sd %.2f deg",
                cloud.movement.name.c_str(), cloud.ends.size(), s.mean_x_m, s.sd_x_m, s.mean_y_m,
                s.sd_y_m, RadToDeg(s.mean_theta_rad), RadToDeg(s.sd_theta_rad));
  return line;
}

}  // namespace nxtmap::tools
