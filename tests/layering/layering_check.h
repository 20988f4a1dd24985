#pragma once
// The layering check: every #include of every source file of a tree against the rules of the
// tree's docs/layering.md. Violations are values naming the file, the line, the include and
// the rule, so a failing test can say exactly what to fix.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "tests/layering/include_scan.h"
#include "tests/layering/layering_rules.h"

namespace nxtmap::layering {

struct Violation {
  std::string file;     // root-relative
  int line = 0;         // of the include; 0 when the rule is about the whole file
  std::string include;  // as written, "protocol/codec.h" or <boost/asio.hpp>; "" for a file
  std::string room;     // the file's room; "" when it has none
  std::string rule;     // "room mapping may not include room protocol"

  bool operator==(const Violation&) const = default;
};

// server/mapping/a.cpp:2: #include "protocol/codec.h": room mapping may not include room protocol
std::string ToString(const Violation& violation);

// One line a violation, for a test's failure message.
std::string Report(const std::vector<Violation>& violations);

// Test sources (*_test.cpp, *_fixture.h, anything under a `testing` folder) may also include
// the rooms of their row's last column, and gtest.
bool IsTestSource(std::string_view path);

// The root-relative path a quoted include names, or nullopt when it names no file.
using Resolver = std::function<std::optional<std::string>(std::string_view header)>;

// The violations of one file (root-relative `file`) with these includes. Pure but for what
// `resolve` looks up.
std::vector<Violation> CheckFile(const Rules& rules, const std::string& file,
                                 const std::vector<Include>& includes, const Resolver& resolve);

// Every violation under `root` by the rules of root/docs/layering.md, file by file in path
// order; an error when that doc cannot be read or parsed.
Result<std::vector<Violation>> Check(const std::filesystem::path& root);

}  // namespace nxtmap::layering
