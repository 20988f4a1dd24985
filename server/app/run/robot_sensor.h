#pragma once
// The robot's own description of its sonar (HELLO_ACK's capabilities) as the sonar model's
// defaults (docs/sensor_model.md "Whose sensor values"): the reliable range and the cone's
// half-angle the robot reports replace the model's, unless the config file sets the key, or
// the `seed` preset is in force (its values are the seed's measurement of the sensor). The
// result says which value is in force and where each came from, for the session log, the
// summary and metrics.json.

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

#include "protocol/messages.h"
#include "server/session/session_options.h"

namespace nxtmap::app {

// Which of the two sonar keys a config file set itself, for the model it selects.
struct SonarKeysSet {
  bool range = false;
  bool half_angle = false;
  friend bool operator==(const SonarKeysSet&, const SonarKeysSet&) = default;
};

enum class SettingSource { kModel, kPreset, kConfig, kRobot };
const char* ToString(SettingSource source);  // "model default", "preset seed", "config", "robot"

struct SonarSetting {
  std::string key;     // the config key, "mapping.beam.reliable_range_m"
  double value = 0.0;  // in the key's unit: metres, or degrees for a _deg key
  SettingSource source = SettingSource::kModel;
};

struct SonarSettings {
  SonarSetting range;
  SonarSetting half_angle;
  // "sonar (beam model): reliable range 1.6 m (robot), half-angle 15 deg (config)"
  std::string Describe(const SessionOptions& options) const;
  nlohmann::json ToJson() const;
};

// The config keys of the model `options` selects: range and half-angle.
std::pair<std::string, std::string> SonarKeys(const SessionOptions& options);

// Applies `robot`'s sonar description to `options` where neither the config nor the seed
// preset sets it. A reported range above the beam model's maximum range is capped there; a
// description that is not a range above the model's minimum range and a half-angle in (0, 90)
// degrees is ignored.
SonarSettings ApplyRobotSensor(SessionOptions& options, const SonarKeysSet& set,
                               const protocol::Capabilities& robot);

}  // namespace nxtmap::app
