#include "server/app/run/logged_config.h"

namespace nxtmap::app {

Result<AppConfig> LoggedConfig(const SessionLog& log, const std::string& log_path) {
  if (!log.seed || log.config_yaml.empty()) {
    return MakeError(ErrorCode::kInvalidArgument, log_path + ": no config record");
  }
  AppConfig config;
  try {
    config = ParseAppConfigText(log.config_yaml, log_path + " (config record)");
  } catch (const ConfigError& e) {
    return MakeError(ErrorCode::kInvalidArgument, e.what());
  }
  if (config.session.seed != *log.seed) {
    return MakeError(ErrorCode::kInvalidArgument, log_path + ": the config's seed and the log's differ");
  }
  if (Status s = CheckMemory(config); !s.ok()) {
    return MakeError(s.error().code, log_path + " (config record): " + s.error().message);
  }
  return config;
}

}  // namespace nxtmap::app
