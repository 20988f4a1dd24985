#pragma once
// Reading a source tree for the layering check: which files are sources, the #include lines
// of one file, and where a quoted include points. The line scan is deliberately simple (no
// preprocessor): the project writes one include a line, from the project root.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nxtmap::layering {

struct Include {
  int line = 0;         // 1-based
  std::string header;   // between the delimiters: server/mapping/grid.h
  bool angled = false;  // <...> rather than "..."
};

// `#include "a.h"` or `<a.h>` as written in the source, for messages.
std::string Spelled(const Include& include);

// Every #include of `text`, in order. A directive must open its line (`#  include` is fine);
// so an include after `//` is ignored, and so are computed includes (`#include MACRO`).
std::vector<Include> ScanIncludes(std::string_view text);

// .h .hpp .cpp .cc .inc
bool IsSourceFile(std::string_view path);

// The root-relative, '/'-separated paths of every source file under `root`, sorted. Skips
// build/, out/, docs/ and .git/ at the root and any build tree (a folder with a
// CMakeCache.txt) wherever it sits, since generated and copied files are not the project's.
std::vector<std::string> ListSourceFiles(const std::filesystem::path& root);

// The root-relative path a quoted include of `file` (root-relative) names: `header` from the
// root when it is there, else from the including file's folder ("cone_row_kernels.inc"),
// else nullopt (a generated header that exists only in a build tree).
std::optional<std::string> ResolveQuoted(const std::filesystem::path& root, std::string_view file,
                                         std::string_view header);

// The whole file, or "" when it cannot be read (e.g. moved away since it was listed).
std::string ReadText(const std::filesystem::path& path);

}  // namespace nxtmap::layering
