#pragma once
// The built-in arenas' YAML texts, compiled in from common/world/arenas/*.yaml by
// embed_arenas.cmake at build time, so the library needs no source tree at run time.
// Internal to nxtmap_sim: use world.h's BuiltInArena*().

#include <string_view>
#include <vector>

namespace nxtmap::world::internal {

struct EmbeddedArena {
  std::string_view name;
  std::string_view text;
};

const std::vector<EmbeddedArena>& EmbeddedArenas();

}  // namespace nxtmap::world::internal
