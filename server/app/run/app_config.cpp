#include "server/app/run/app_config.h"

#include <cstdio>

#include "common/config_values.h"
#include "robot-client/sim/sim_options_yaml.h"
#include "server/session/memory_estimate.h"
#include "server/session/options_yaml.h"

namespace nxtmap::app {
namespace {

Duration ReadSeconds(const ConfigReader& r, const char* key, Duration fallback) {
  return FromSeconds(
      r.Get<double>(key, ToSeconds(fallback), FiniteBetween(0.0, false, kMaxAppSeconds, true)));
}

std::string Seconds(Duration d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", ToSeconds(d));
  return buf;
}

}  // namespace

AppConfig ReadAppConfig(const YAML::Node& root, const std::string& source_name) {
  const ConfigReader reader(root, "", source_name);
  reader.RejectUnknownKeys(
      {kPresetKey, kMappingSection, kExploreSection, kSessionSection, kAppSection, sim::kSimSection});
  AppConfig c;
  c.session = ReadSessionOptions(reader);
  {
    const ConfigReader mapping = reader.Section(kMappingSection);
    const bool beam = c.session.mapping.sonar_model == SonarModelKind::kBeam;
    const ConfigReader sonar = mapping.Section(beam ? "beam" : "sonar");
    c.sonar_keys = {sonar.Has(beam ? "reliable_range_m" : "range_m"), sonar.Has("half_angle_deg")};
  }
  const ConfigReader app = reader.Section(kAppSection);
  app.RejectUnknownKeys({"connect_timeout_s", "move_timeout_s", "sweep_timeout_s",
                         "reply_timeout_s", "reconnect_for_s", "memory_limit_mb"});
  c.connect_timeout = ReadSeconds(app, "connect_timeout_s", c.connect_timeout);
  c.robot.move_timeout = ReadSeconds(app, "move_timeout_s", c.robot.move_timeout);
  c.robot.sweep_timeout = ReadSeconds(app, "sweep_timeout_s", c.robot.sweep_timeout);
  c.robot.reply_timeout = ReadSeconds(app, "reply_timeout_s", c.robot.reply_timeout);
  c.reconnect_for = FromSeconds(app.Get<double>("reconnect_for_s", ToSeconds(c.reconnect_for),
                                                FiniteBetween(0.0, true, kMaxAppSeconds, true)));
  c.memory_limit_mb =
      app.Get<int>("memory_limit_mb", c.memory_limit_mb, InRange<int>(1, kMaxMemoryLimitMb));
  c.sim = sim::ReadSimOptions(reader.Section(sim::kSimSection));
  return c;
}

AppConfig LoadAppConfigFile(const std::string& path) {
  return ReadAppConfig(LoadYamlFile(path), path);
}

AppConfig ParseAppConfigText(const std::string& text, const std::string& source_name) {
  return ReadAppConfig(ParseYamlText(text, source_name), source_name);
}

std::string AppConfigToYaml(const AppConfig& c) {
  return SessionOptionsToYaml(c.session) +
         "app:\n  connect_timeout_s: " + Seconds(c.connect_timeout) +
         "\n  move_timeout_s: " + Seconds(c.robot.move_timeout) +
         "\n  sweep_timeout_s: " + Seconds(c.robot.sweep_timeout) +
         "\n  reply_timeout_s: " + Seconds(c.robot.reply_timeout) +
         "\n  reconnect_for_s: " + Seconds(c.reconnect_for) +
         "\n  memory_limit_mb: " + std::to_string(c.memory_limit_mb) + "\n" +
         sim::SimOptionsToYaml(c.sim);
}

Status CheckMemory(const AppConfig& config) {
  const MemoryEstimate e = EstimateSessionMemory(config.session);
  const std::uint64_t limit = static_cast<std::uint64_t>(config.memory_limit_mb) * 1024 * 1024;
  if (e.total_bytes <= limit) return Status::Ok();
  return MakeError(
      ErrorCode::kInvalidArgument,
      "mapping.maps x mapping.grid: needs about " + BytesText(e.total_bytes) + " for " +
          std::to_string(e.maps) + " maps of " + std::to_string(e.width_cells) + " x " +
          std::to_string(e.height_cells) + " cells (" + BytesText(e.per_map_bytes) +
          " a map); the limit is " + BytesText(limit) +
          " (app.memory_limit_mb: " + std::to_string(config.memory_limit_mb) +
          "). Use fewer maps (--particles, mapping.maps), a coarser or smaller grid "
          "(mapping.grid), or raise the limit (app.memory_limit_mb, --memory-limit-mb)");
}

Status ApplyRunOverrides(AppConfig& config, std::optional<int> particles, std::optional<std::uint64_t> seed) {
  if (seed) config.session.seed = *seed;
  if (particles) {
    if (*particles <= 0) {
      return MakeError(ErrorCode::kInvalidArgument, "--particles: must be > 0, got " + std::to_string(*particles));
    }
    config.session.mapping.map_count = *particles;
  }
  return Status::Ok();
}

}  // namespace nxtmap::app
