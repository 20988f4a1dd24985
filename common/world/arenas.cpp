#include "common/world/arenas.h"

#include <string>

#include "common/world/arenas_embedded.h"
#include "common/world/world_file.h"

namespace nxtmap::world {
namespace {

constexpr std::string_view kSimPrefix = "sim:";

std::string NameList() {
  std::string list;
  for (const auto& a : internal::EmbeddedArenas()) {
    list += (list.empty() ? "" : ", ") + std::string(a.name);
  }
  return list;
}

}  // namespace

std::vector<std::string> BuiltInArenaNames() {
  std::vector<std::string> names;
  for (const auto& a : internal::EmbeddedArenas()) names.emplace_back(a.name);
  return names;
}

Result<std::string> BuiltInArenaText(std::string_view name) {
  for (const auto& a : internal::EmbeddedArenas()) {
    if (a.name == name) return std::string(a.text);
  }
  return MakeError(ErrorCode::kNotFound, "no built-in arena '" + std::string(name) +
                                             "'; built-in arenas: " + NameList());
}

Result<World> BuiltInArena(std::string_view name) {
  auto text = BuiltInArenaText(name);
  if (!text.ok()) return text.error();
  return ParseWorld(*text, "arena '" + std::string(name) + "'");
}

Result<World> LoadWorld(std::string_view spec) {
  std::string_view rest = spec;
  if (rest.substr(0, kSimPrefix.size()) == kSimPrefix) rest.remove_prefix(kSimPrefix.size());
  if (BuiltInArenaText(rest).ok()) return BuiltInArena(rest);
  auto world = LoadWorldFile(std::string(rest));
  if (!world.ok() && world.error().code == ErrorCode::kNotFound) {
    return MakeError(ErrorCode::kNotFound, "'" + std::string(rest) +
                                               "' is neither a built-in arena (" + NameList() +
                                               ") nor a readable world file");
  }
  return world;
}

}  // namespace nxtmap::world
