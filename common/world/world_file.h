#pragma once
// The world file (YAML; the format: common/world/README.md). Loading is an edge: a
// malformed file becomes an Error naming the source, the line and what is wrong; nothing
// is silently defaulted.

#include <string>

#include "common/result.h"
#include "common/world/world.h"

namespace nxtmap::world {

// Parses a world from YAML text; `source_name` names it in errors ("arena 'default'",
// a path). Errors: kInvalidArgument "two-boxes.yaml: obstacles[2].circle: expected 3
// numbers [x, y, radius], got a list of 2 (line 7)".
Result<World> ParseWorld(const std::string& text, const std::string& source_name);
// Loads a world file. Errors: kNotFound when unreadable, kInvalidArgument when malformed.
Result<World> LoadWorldFile(const std::string& path);

}  // namespace nxtmap::world
