#include "tests/layering/include_scan.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "tests/layering/markdown_table.h"

namespace nxtmap::layering {
namespace fs = std::filesystem;
namespace {

std::string_view SkipBlanks(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  return first == std::string_view::npos ? std::string_view{} : text.substr(first);
}

// The include on one line, if the line is an #include of a "..." or <...> header.
std::optional<Include> IncludeOnLine(std::string_view line, int number) {
  line = SkipBlanks(line);
  if (!line.starts_with('#')) return std::nullopt;
  line = SkipBlanks(line.substr(1));
  constexpr std::string_view kInclude = "include";
  if (!line.starts_with(kInclude)) return std::nullopt;
  line.remove_prefix(kInclude.size());
  const std::string_view rest = SkipBlanks(line);
  // "include" must end there: #include_next and #includes are other things.
  if (rest.empty() || (rest.front() != '"' && rest.front() != '<')) return std::nullopt;
  const bool angled = rest.front() == '<';
  const auto close = rest.find(angled ? '>' : '"', 1);
  if (close == std::string_view::npos || close == 1) return std::nullopt;
  return Include{number, std::string(rest.substr(1, close - 1)), angled};
}

bool IsSkippedAtRoot(const std::string& name) {
  return name == "build" || name == "out" || name == "docs" || name == ".git";
}

bool IsBuildTree(const fs::path& dir) {
  std::error_code error;
  return fs::exists(dir / "CMakeCache.txt", error);
}

// Error codes rather than exceptions throughout: another engineer may be moving files while
// the test runs, and a folder that vanished has simply no sources left in it.
void CollectSources(const fs::path& root, const fs::path& dir, std::vector<std::string>& out) {
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const fs::path& path = it->path();
    const std::string name = path.filename().string();
    // Its own error code: an entry that cannot be queried must not end the whole walk.
    std::error_code entry_error;
    if (it->is_symlink(entry_error)) continue;  // no loops, no files counted twice
    if (it->is_directory(entry_error)) {
      if ((dir == root && IsSkippedAtRoot(name)) || name == ".git" || IsBuildTree(path)) continue;
      CollectSources(root, path, out);
    } else if (IsSourceFile(name)) {
      out.push_back(path.lexically_relative(root).generic_string());
    }
  }
}

bool IsRegularFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

// "a/b/../c.h" -> "a/c.h", relative to the root and '/'-separated.
std::string RootRelative(const fs::path& path) { return path.lexically_normal().generic_string(); }

}  // namespace

std::string Spelled(const Include& include) {
  return include.angled ? "<" + include.header + ">" : "\"" + include.header + "\"";
}

std::vector<Include> ScanIncludes(std::string_view text) {
  std::vector<Include> includes;
  int number = 0;
  for (const std::string_view line : SplitLines(text)) {
    if (auto include = IncludeOnLine(line, ++number)) includes.push_back(std::move(*include));
  }
  return includes;
}

bool IsSourceFile(std::string_view path) {
  constexpr std::array<std::string_view, 5> kExtensions = {".h", ".hpp", ".cpp", ".cc", ".inc"};
  return std::any_of(kExtensions.begin(), kExtensions.end(),
                     [&](std::string_view extension) { return path.ends_with(extension); });
}

std::vector<std::string> ListSourceFiles(const fs::path& root) {
  std::vector<std::string> files;
  CollectSources(root, root, files);
  std::sort(files.begin(), files.end());
  return files;
}

std::optional<std::string> ResolveQuoted(const fs::path& root, std::string_view file,
                                         std::string_view header) {
  const fs::path from_root = fs::path(header);
  if (IsRegularFile(root / from_root)) return RootRelative(from_root);
  const fs::path beside = fs::path(file).parent_path() / header;
  if (IsRegularFile(root / beside)) return RootRelative(beside);
  return std::nullopt;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace nxtmap::layering
