#pragma once
// The built-in arenas, compiled into the library from common/world/arenas/*.yaml (the
// build embeds them, so a program needs no data files to run a simulated session), and
// worlds named the way users name them ("sim:default", "default", a world file's path).

#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "common/world/world.h"

namespace nxtmap::world {

// The names of the built-in arenas ("default" first).
std::vector<std::string> BuiltInArenaNames();
// The YAML text of a built-in arena; kNotFound (listing the names) when unknown.
Result<std::string> BuiltInArenaText(std::string_view name);
Result<World> BuiltInArena(std::string_view name);

// A world named the way users name one: "sim:NAME" or a bare built-in NAME is a built-in
// arena; anything else ("sim:path/to/file.yaml" or a path) is a world file.
Result<World> LoadWorld(std::string_view spec);

}  // namespace nxtmap::world
