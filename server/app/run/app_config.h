#pragma once
// The server's config file: the session's sections (server/session/options_yaml.h:
// mapping, explore, session) plus the app's own `app` section:
//   app:
//     connect_timeout_s: 5     # opening the link and the handshake
//     move_timeout_s: 60       # one MOVE_TO until its MOVE_RESULT
//     sweep_timeout_s: 120     # one sweep until its last reading
//     reply_timeout_s: 10      # GET_POSE, SET_POSE, STOP
//     reconnect_for_s: 30      # a dropped link is reopened for this long (0: never)
// and the simulated robot's `sim` section (robot-client/sim/sim_options_yaml.h: body,
// motion noise, drive speeds, sonar), used only with --robot sim:WORLD (accepted and
// unused with a real robot).
// A bad value or unknown key throws ConfigError naming the key path.

#include <string>

#include "common/config.h"
#include "robot-client/sim/sim_options.h"
#include "server/app/robot/protocol_robot.h"
#include "server/session/session_options.h"

namespace nxtmap::app {

inline constexpr const char* kAppSection = "app";

struct AppConfig {
  SessionOptions session;
  Duration connect_timeout = std::chrono::seconds(5);
  Duration reconnect_for = std::chrono::seconds(30);
  ProtocolRobotOptions robot;
  sim::SimOptions sim;  // the in-process simulated robot's (sim:WORLD only)
};

// Reads a config document (null: every default).
AppConfig ReadAppConfig(const YAML::Node& root, const std::string& source_name);
AppConfig LoadAppConfigFile(const std::string& path);
AppConfig ParseAppConfigText(const std::string& text, const std::string& source_name);

// Every key, so that parsing it gives back the same config (the session log's record).
std::string AppConfigToYaml(const AppConfig& config);

}  // namespace nxtmap::app
