#pragma once
// nxtmap-robot's --config file: the server's config file (server/app/README.md), of which
// the robot reads the `sim` section alone (robot-client/sim/sim_options_yaml.h, the same
// reader as the server's), so that one file gives both programs the same simulated robot.
// The server's own sections (mapping, explore, session, app) are passed over unread; any
// other root key is refused naming it. A bad value throws ConfigError naming the key path
// and line, as the server does.

#include <string>

#include <yaml-cpp/yaml.h>

#include "robot-client/sim/sim_options.h"

namespace nxtmap::robot {

// Reads a config document (null: every default).
sim::SimOptions ReadRobotConfig(const YAML::Node& root, const std::string& source_name);
sim::SimOptions LoadRobotConfigFile(const std::string& path);

}  // namespace nxtmap::robot
