#include "server/app/run/robot_sensor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/angle.h"

namespace nxtmap::app {

const char* ToString(SettingSource source) {
  switch (source) {
    case SettingSource::kModel: return "model default";
    case SettingSource::kPreset: return "preset seed";
    case SettingSource::kConfig: return "config";
    case SettingSource::kRobot: return "robot";
  }
  return "model default";
}

std::pair<std::string, std::string> SonarKeys(const SessionOptions& options) {
  if (options.mapping.sonar_model == SonarModelKind::kBeam) {
    return {"mapping.beam.reliable_range_m", "mapping.beam.half_angle_deg"};
  }
  return {"mapping.sonar.range_m", "mapping.sonar.half_angle_deg"};
}

SonarSettings ApplyRobotSensor(SessionOptions& options, const SonarKeysSet& set,
                               const protocol::Capabilities& robot) {
  const bool beam = options.mapping.sonar_model == SonarModelKind::kBeam;
  double& range = beam ? options.mapping.beam.reliable_range_m : options.mapping.sonar.range_m;
  double& half_angle = beam ? options.mapping.beam.half_angle_rad : options.mapping.sonar.half_angle_rad;
  // A description the model's own bounds refuse (options_yaml.h) is ignored, never applied:
  // it comes from the robot, and must not make the config invalid.
  const double least_range_m = beam ? options.mapping.beam.min_range_m : 0.0;
  const bool described = robot.sonar_range_m > least_range_m && std::isfinite(robot.sonar_range_m) &&
                         robot.sonar_half_angle_rad > 0.0 &&
                         robot.sonar_half_angle_rad < std::numbers::pi / 2;
  const auto source_of = [&](bool in_config) {
    if (in_config) return SettingSource::kConfig;
    if (options.preset == Preset::kSeed) return SettingSource::kPreset;
    return described ? SettingSource::kRobot : SettingSource::kModel;
  };
  const SettingSource range_source = source_of(set.range);
  const SettingSource angle_source = source_of(set.half_angle);
  if (range_source == SettingSource::kRobot) {
    range = beam ? std::min(robot.sonar_range_m, options.mapping.beam.max_range_m) : robot.sonar_range_m;
  }
  if (angle_source == SettingSource::kRobot) half_angle = robot.sonar_half_angle_rad;
  const auto [range_key, angle_key] = SonarKeys(options);
  return {{range_key, range, range_source}, {angle_key, RadToDeg(half_angle), angle_source}};
}

std::string SonarSettings::Describe(const SessionOptions& options) const {
  std::string text = options.mapping.sonar_model == SonarModelKind::kBeam
                         ? "sonar (beam model, preset "
                         : "sonar (seed cone model, preset ";
  text += options.preset == Preset::kSeed ? "seed):" : "default):";
  char buf[160];
  std::snprintf(buf, sizeof buf, " range %.3g m (%s), half-angle %.3g deg (%s)", range.value,
                ToString(range.source), half_angle.value, ToString(half_angle.source));
  return text + buf;
}

nlohmann::json SonarSettings::ToJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const SonarSetting* s : {&range, &half_angle}) {
    j[s->key] = {{"value", s->value}, {"source", ToString(s->source)}};
  }
  return j;
}

}  // namespace nxtmap::app
