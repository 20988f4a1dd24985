#pragma once
// protocol/README.md as the tests read it (test use only): the spec's vectors and its schema
// block are checked against the code from the file itself, so the two cannot drift apart.

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace nxtmap::protocol::testing {

// The README's text, from NXTMAP_SOURCE_DIR (set by ctest) or the build's source directory;
// empty when it cannot be read.
inline std::string ReadProtocolReadme() {
  const char* dir = std::getenv("NXTMAP_SOURCE_DIR");
  const std::string root = dir ? dir : NXTMAP_SOURCE_DIR_FALLBACK;
  std::ifstream in(root + "/protocol/README.md", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines between the fence line "```<info>" and the next "```" line, each with its LF;
// nullopt when there is no such block or it is not closed.
inline std::optional<std::string> FencedBlock(const std::string& text, const std::string& info) {
  const std::string open = "```" + info + "\n";
  std::size_t start = 0;
  if (text.compare(0, open.size(), open) == 0) {
    start = open.size();
  } else {
    const std::size_t at = text.find("\n" + open);
    if (at == std::string::npos) return std::nullopt;
    start = at + 1 + open.size();
  }
  const std::size_t end = text.find("\n```\n", start - 1);
  if (end == std::string::npos || end + 1 < start) return std::nullopt;
  return text.substr(start, end + 1 - start);
}

}  // namespace nxtmap::protocol::testing
