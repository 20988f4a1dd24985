#include "robot-client/app/robot_config.h"

#include "common/config.h"
#include "robot-client/sim/sim_options_yaml.h"

namespace nxtmap::robot {

sim::SimOptions ReadRobotConfig(const YAML::Node& root, const std::string& source_name) {
  const ConfigReader reader(root, "", source_name);
  // The server's sections (server/session/options_yaml.h, server/app/run/app_config.h) by
  // name: robot-client does not depend on the server.
  reader.RejectUnknownKeys({sim::kSimSection, "mapping", "explore", "session", "app"});
  return sim::ReadSimOptions(reader.Section(sim::kSimSection));
}

sim::SimOptions LoadRobotConfigFile(const std::string& path) {
  return ReadRobotConfig(LoadYamlFile(path), path);
}

}  // namespace nxtmap::robot
