#pragma once
// The config a session log records, read as its live session read it: the config record's
// text parsed (a bad value names the log and the key), its seed checked against the
// record's, the map set checked against the config's memory limit. Shared by the replay
// (replay.h) and a continued session (continuation.h), which both must run exactly it.

#include <string>

#include "common/result.h"
#include "server/app/formats/session_log.h"
#include "server/app/run/app_config.h"

namespace nxtmap::app {

Result<AppConfig> LoggedConfig(const SessionLog& log, const std::string& log_path);

}  // namespace nxtmap::app
