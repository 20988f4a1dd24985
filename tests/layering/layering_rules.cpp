#include "tests/layering/layering_rules.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <utility>

#include "tests/layering/markdown_table.h"
#include "tests/layering/rules_match.h"

namespace nxtmap::layering {
namespace {

using Lines = std::vector<std::string_view>;

constexpr std::string_view kBegin = "<!-- layering-table:begin -->";
constexpr std::string_view kEnd = "<!-- layering-table:end -->";

std::vector<std::string> RoomHeader() {
  return {"room", "folders", "may include", "external", "tests may also include"};
}

std::vector<std::string> FamilyHeader() { return {"family", "include paths"}; }

// Messages name the file and the line so whoever edits the doc goes straight to the typo.
Error DocError(const std::string& what) {
  return MakeError(ErrorCode::kInvalidArgument, "docs/layering.md: " + what);
}

Error DocError(std::size_t line, const std::string& what) {
  return DocError("line " + std::to_string(line) + ": " + what);
}

std::optional<std::size_t> FindLine(const Lines& lines, std::string_view text, std::size_t from) {
  for (std::size_t i = from; i < lines.size(); ++i) {
    if (Trim(lines[i]) == text) return i;
  }
  return std::nullopt;
}

bool IsName(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) ||
           std::isdigit(static_cast<unsigned char>(c)) || c == '-';
  });
}

// Root-relative and in the form paths are compared in: "server/mapping", not "/server/" or
// "server//mapping" or "../x", which would silently match nothing.
bool IsFolder(std::string_view folder) {
  if (folder.empty() || folder.front() == '/' || folder.back() == '/') return false;
  if (folder.find("//") != std::string_view::npos) return false;
  const std::string wrapped = "/" + std::string(folder) + "/";
  return wrapped.find("/./") == std::string::npos && wrapped.find("/../") == std::string::npos;
}

// One name-list cell: names, or `*` alone where `*` means something.
Result<std::vector<std::string>> ReadNames(std::string_view cell, bool everything_allowed,
                                           std::size_t line, const std::string& where) {
  std::vector<std::string> names = SplitList(cell);
  for (const std::string& name : names) {
    if (name == kEverything) {
      if (!everything_allowed) return DocError(line, where + ": `*` is not allowed here");
      if (names.size() != 1) return DocError(line, where + ": `*` must stand alone");
    } else if (name.empty()) {
      return DocError(line, where + ": an empty name between commas");
    } else if (!IsName(name)) {
      return DocError(line,
                      where + ": `" + name + "` is not a name (lowercase letters, digits, '-')");
    }
  }
  return names;
}

Result<Room> ReadRoomRow(const std::vector<std::string>& cells, std::size_t line) {
  if (cells.size() != RoomHeader().size()) {
    return DocError(line,
                    "a room row has 5 columns (room | folders | may include | external | "
                    "tests may also include), this one has " +
                        std::to_string(cells.size()));
  }
  Room room;
  room.name = cells[0];
  room.line = line;
  if (!IsName(room.name)) return DocError(line, "`" + room.name + "` is not a room name");
  const std::string where = "room `" + room.name + "`";
  room.folders = SplitList(cells[1]);
  if (room.folders.empty()) return DocError(line, where + " has no folder");
  for (const std::string& folder : room.folders) {
    if (!IsFolder(folder)) {
      return DocError(line, where + ": `" + folder + "` is not a root-relative folder like a/b");
    }
  }
  auto may_include = ReadNames(cells[2], true, line, where + ", column `may include`");
  if (!may_include) return may_include.error();
  auto external = ReadNames(cells[3], true, line, where + ", column `external`");
  if (!external) return external.error();
  auto tests = ReadNames(cells[4], false, line, where + ", column `tests may also include`");
  if (!tests) return tests.error();
  room.may_include = std::move(may_include).value();
  room.external = std::move(external).value();
  room.tests_may_include = std::move(tests).value();
  return room;
}

Result<std::vector<Room>> ReadRoomTable(const Lines& lines) {
  const auto begin = FindLine(lines, kBegin, 0);
  if (!begin) return DocError("no `" + std::string(kBegin) + "` marker");
  const auto end = FindLine(lines, kEnd, *begin + 1);
  if (!end) return DocError("no `" + std::string(kEnd) + "` marker after the begin marker");
  std::vector<Room> rooms;
  bool header_seen = false;
  for (std::size_t i = *begin + 1; i < *end; ++i) {
    const std::size_t line = i + 1;
    if (Trim(lines[i]).empty()) continue;
    const auto cells = SplitRow(lines[i]);
    if (!cells) return DocError(line, "not a table row inside the layering table markers");
    if (!header_seen) {
      if (*cells != RoomHeader()) {
        return DocError(line,
                        "the layering table's header must be `| room | folders | may "
                        "include | external | tests may also include |`");
      }
      header_seen = true;
    } else if (!IsSeparatorRow(*cells)) {
      auto room = ReadRoomRow(*cells, line);
      if (!room) return room.error();
      rooms.push_back(std::move(room).value());
    }
  }
  if (rooms.empty()) return DocError(*begin + 1, "the layering table has no room row");
  return rooms;
}

// "`Q*` (a Qt class header such as `<QWidget>`), `Qt*/...`" -> {"Q*", "Qt*/..."}: remarks in
// parentheses are for readers and backticks are markdown.
Result<std::vector<std::string>> ReadPatterns(std::string_view cell, std::size_t line) {
  std::string plain;
  int depth = 0;
  for (const char c : cell) {
    if (c == '(') {
      ++depth;
    } else if (c == ')') {
      if (--depth < 0) return DocError(line, "a `)` without its `(`");
    } else if (depth == 0 && c != '`') {
      plain += c;
    }
  }
  if (depth != 0) return DocError(line, "a `(` without its `)`");
  return SplitList(plain);
}

Result<Family> ReadFamilyRow(const std::vector<std::string>& cells, std::size_t line) {
  if (cells.size() != FamilyHeader().size()) {
    return DocError(line, "a family row has 2 columns (family | include paths), this one has " +
                              std::to_string(cells.size()));
  }
  Family family;
  family.name = cells[0];
  family.line = line;
  if (!IsName(family.name)) return DocError(line, "`" + family.name + "` is not a family name");
  auto patterns = ReadPatterns(cells[1], line);
  if (!patterns) return patterns.error();
  family.patterns = std::move(patterns).value();
  if (family.patterns.empty()) {
    return DocError(line, "family `" + family.name + "` has no include path");
  }
  for (const std::string& pattern : family.patterns) {
    if (const auto problem = PatternProblem(pattern)) {
      return DocError(line, "family `" + family.name + "`: " + *problem);
    }
  }
  return family;
}

Result<std::vector<Family>> ReadFamilyTable(const Lines& lines) {
  std::size_t i = 0;
  while (i < lines.size() && SplitRow(lines[i]) != FamilyHeader()) ++i;
  if (i == lines.size()) return DocError("no external family table (`| family | include paths |`)");
  const std::size_t header_line = i + 1;
  std::vector<Family> families;
  for (++i; i < lines.size(); ++i) {
    const auto cells = SplitRow(lines[i]);
    if (!cells) break;  // the table ends at its first non-row line
    if (IsSeparatorRow(*cells)) continue;
    auto family = ReadFamilyRow(*cells, i + 1);
    if (!family) return family.error();
    families.push_back(std::move(family).value());
  }
  if (families.empty()) return DocError(header_line, "the external family table has no row");
  return families;
}

// Names the first room or family defined twice, or folder claimed twice: either would make
// "the room of a path" ambiguous.
Status CheckUnique(const Rules& rules) {
  std::set<std::string> rooms, folders, families;
  for (const Room& room : rules.rooms) {
    if (!rooms.insert(room.name).second) {
      return DocError(room.line, "room `" + room.name + "` is defined twice");
    }
    for (const std::string& folder : room.folders) {
      if (!folders.insert(folder).second) {
        return DocError(room.line, "folder `" + folder + "` belongs to two rooms");
      }
    }
  }
  for (const Family& family : rules.families) {
    if (!families.insert(family.name).second) {
      return DocError(family.line, "family `" + family.name + "` is defined twice");
    }
  }
  return Status::Ok();
}

bool IsFamily(const Rules& rules, std::string_view name) {
  return std::any_of(rules.families.begin(), rules.families.end(),
                     [&](const Family& family) { return family.name == name; });
}

// Every name a row uses must be defined, or a misspelt room would silently forbid (or a
// misspelt family silently allow nothing) without anyone noticing why.
Status CheckReferences(const Rules& rules) {
  for (const Room& room : rules.rooms) {
    const std::string where = "room `" + room.name + "`";
    for (const auto* column : {&room.may_include, &room.tests_may_include}) {
      for (const std::string& name : *column) {
        if (name != kEverything && FindRoom(rules, name) == nullptr) {
          return DocError(room.line, where + " names unknown room `" + name + "`");
        }
      }
    }
    for (const std::string& name : room.external) {
      if (name != kEverything && !IsFamily(rules, name)) {
        return DocError(room.line, where + " names unknown external family `" + name + "`");
      }
    }
  }
  return Status::Ok();
}

}  // namespace

Result<Rules> ParseRules(std::string_view markdown) {
  const Lines lines = SplitLines(markdown);
  auto rooms = ReadRoomTable(lines);
  if (!rooms) return rooms.error();
  auto families = ReadFamilyTable(lines);
  if (!families) return families.error();
  Rules rules{std::move(rooms).value(), std::move(families).value()};
  if (const Status unique = CheckUnique(rules); !unique) return unique.error();
  if (const Status known = CheckReferences(rules); !known) return known.error();
  return rules;
}

bool Allows(const std::vector<std::string>& names, std::string_view name) {
  return std::any_of(names.begin(), names.end(),
                     [&](const std::string& n) { return n == kEverything || n == name; });
}

}  // namespace nxtmap::layering
