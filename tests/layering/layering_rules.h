#pragma once
// The layering rules of docs/layering.md as data: the rooms (folders, which rooms and external
// families each may include) and the external include families. ParseRules reads them from
// the markdown and refuses, with a message naming the line and the problem, a table it cannot
// read unambiguously, so a typo in the doc fails the test instead of silently allowing things.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"

namespace nxtmap::layering {

// Stands for "every room" or "every family" in a row.
inline constexpr std::string_view kEverything = "*";

struct Room {
  std::string name;
  std::vector<std::string> folders;            // root-relative, e.g. "server/mapping"
  std::vector<std::string> may_include;        // room names, or {"*"}
  std::vector<std::string> external;           // family names, or {"*"}
  std::vector<std::string> tests_may_include;  // extra rooms for the room's test sources
  std::size_t line = 0;                        // of the row in docs/layering.md, for messages
};

struct Family {
  std::string name;
  std::vector<std::string> patterns;  // "boost/...", "Q*", "Qt*/...", "png.h"
  std::size_t line = 0;
};

struct Rules {
  std::vector<Room> rooms;
  std::vector<Family> families;
};

// Both tables of docs/layering.md: the room table between the layering-table markers and the
// `| family | include paths |` table.
Result<Rules> ParseRules(std::string_view markdown);

// True when `names` is {"*"} or holds `name`.
bool Allows(const std::vector<std::string>& names, std::string_view name);

}  // namespace nxtmap::layering
