#pragma once
// Which room a path belongs to and which external family an angle include names, by the
// rules of docs/layering.md. Pure functions over strings: no file system.

#include <optional>
#include <string>
#include <string_view>

#include "tests/layering/layering_rules.h"

namespace nxtmap::layering {

// True when `path` is `folder` or lies under it, by whole path components:
// "protocol/transport" holds "protocol/transport/a.h" but not "protocol/transportx/a.h".
bool FolderHolds(std::string_view folder, std::string_view path);

// The room whose folder is the longest one holding `path`, or nullptr for none.
const Room* RoomOf(const Rules& rules, std::string_view path);

// The room called `name`, or nullptr.
const Room* FindRoom(const Rules& rules, std::string_view name);

// Whether the header of an angle include (`boost/asio.hpp`, without the brackets) matches an
// include-path pattern of the family table:
//   "dir/..."   a header under dir/            (boost/asio.hpp)
//   "stem*/..." a header in a folder whose name begins with stem (QtCore/qglobal.h)
//   "stem*"     a header whose first component is stem and then an uppercase letter (QWidget)
//   "name.h"    exactly that header            (png.h)
bool PatternMatches(std::string_view pattern, std::string_view header);

// Why `pattern` is none of the shapes above, or nullopt when it is one.
std::optional<std::string> PatternProblem(std::string_view pattern);

// The first family with a pattern matching `header`, or nullptr: the standard library or the
// operating system, which every room may include.
const Family* FamilyOf(const Rules& rules, std::string_view header);

}  // namespace nxtmap::layering
