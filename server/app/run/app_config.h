#pragma once
// The server's config file: the session's sections (server/session/options_yaml.h:
// mapping, explore, session) plus the app's own `app` section:
//   app:
//     connect_timeout_s: 5     # opening the link and the handshake
//     move_timeout_s: 60       # one MOVE_TO until its MOVE_RESULT
//     sweep_timeout_s: 120     # one sweep until its last reading
//     reply_timeout_s: 10      # GET_POSE, SET_POSE, STOP
//     reconnect_for_s: 30      # a dropped link is reopened for this long (0: never)
//     memory_limit_mb: 4096    # the most the map set may need (memory_estimate.h)
// (the times at most a day: kMaxAppSeconds)
// and the simulated robot's `sim` section (robot-client/sim/sim_options_yaml.h: body,
// motion noise, drive speeds, sonar), used only with --robot sim:WORLD (accepted and
// unused with a real robot).
// A bad value or unknown key throws ConfigError naming the key path.

#include <optional>
#include <string>

#include "common/config.h"
#include "robot-client/sim/sim_options.h"
#include "server/app/robot/protocol_robot.h"
#include "server/app/run/robot_sensor.h"
#include "server/session/presets.h"
#include "server/session/session_options.h"

namespace nxtmap::app {

inline constexpr const char* kAppSection = "app";

// app.*_s: a day is longer than any wait for a robot, and far from Duration's overflow.
inline constexpr double kMaxAppSeconds = 86'400.0;
// app.memory_limit_mb, by default 4 GiB: fixed rather than a share of this machine's RAM,
// so that a config (and a logged session's, which its replay checks again) is accepted
// or refused the same way everywhere; it leaves an 8 GB laptop room for the GUI (whose
// snapshots can hold a second copy of the tiles the session is changing), the simulator
// and the desktop. At most 16 TiB.
inline constexpr int kDefaultMemoryLimitMb = 4096;
inline constexpr int kMaxMemoryLimitMb = 16 * 1024 * 1024;

struct AppConfig {
  // Without a config file, the default preset (presets.h), as a file with no keys gives.
  SessionOptions session = PresetOptions(Preset::kDefault);
  Duration connect_timeout = std::chrono::seconds(5);
  Duration reconnect_for = std::chrono::seconds(30);
  ProtocolRobotOptions robot;
  sim::SimOptions sim;  // the in-process simulated robot's (sim:WORLD only)
  int memory_limit_mb = kDefaultMemoryLimitMb;
  // Which sonar keys the file set itself: the robot's description fills in the others
  // (robot_sensor.h). Not written by AppConfigToYaml: the effective config holds the values.
  SonarKeysSet sonar_keys;
};

// Reads a config document (null: every default).
AppConfig ReadAppConfig(const YAML::Node& root, const std::string& source_name);
AppConfig LoadAppConfigFile(const std::string& path);
AppConfig ParseAppConfigText(const std::string& text, const std::string& source_name);

// Every key, so that parsing it gives back the same config (the session log's record).
std::string AppConfigToYaml(const AppConfig& config);

// The command line's (or a window's) --particles and --seed on top of `config`: what the
// session runs with. A count that is not positive is refused, naming --particles.
Status ApplyRunOverrides(AppConfig& config, std::optional<int> particles, std::optional<std::uint64_t> seed);

// Ok when the map set's estimated memory (server/session/memory_estimate.h) is within
// memory_limit_mb; otherwise kInvalidArgument with both: "mapping.maps x mapping.grid:
// needs about 11.9 GiB for 10000000 maps of 200 x 200 cells; the limit is 4.0 GiB
// (app.memory_limit_mb: 4096) ...". Called once every override is applied.
Status CheckMemory(const AppConfig& config);

}  // namespace nxtmap::app
