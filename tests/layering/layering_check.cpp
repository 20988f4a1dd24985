#include "tests/layering/layering_check.h"

#include <algorithm>
#include <iterator>
#include <utility>

#include "tests/layering/rules_match.h"

namespace nxtmap::layering {
namespace fs = std::filesystem;
namespace {

// docs/layering.md lets every test source use GoogleTest, whatever its room's row says.
constexpr std::string_view kTestFamily = "gtest";

bool AllowsEverything(const std::vector<std::string>& names) {
  return names.size() == 1 && names.front() == kEverything;
}

bool MayIncludeRoom(const Room& room, bool test, std::string_view target) {
  return Allows(room.may_include, target) || (test && Allows(room.tests_may_include, target));
}

bool MayIncludeFamily(const Room& room, bool test, std::string_view family) {
  return Allows(room.external, family) || (test && family == kTestFamily);
}

// The rule an angle include breaks, or nullopt; a header of no family is the standard library
// or the operating system, open to all.
std::optional<std::string> AngleRule(const Rules& rules, const Room& room, bool test,
                                     const Include& include) {
  const Family* family = FamilyOf(rules, include.header);
  if (family == nullptr || MayIncludeFamily(room, test, family->name)) return std::nullopt;
  return "room " + room.name + " may not include external family " + family->name;
}

// The rule a quoted include breaks, or nullopt. A header found nowhere is taken as the
// including room's own (a generated header that lives in a build tree).
std::optional<std::string> QuotedRule(const Rules& rules, const Room& room, bool test,
                                      const Include& include, const Resolver& resolve) {
  const std::optional<std::string> path = resolve(include.header);
  const Room* target = path ? RoomOf(rules, *path) : &room;
  if (target == nullptr) {
    if (AllowsEverything(room.may_include)) return std::nullopt;
    return "room " + room.name + " may not include " + *path + ", which belongs to no room";
  }
  if (MayIncludeRoom(room, test, target->name)) return std::nullopt;
  return "room " + room.name + " may not include room " + target->name;
}

}  // namespace

std::string ToString(const Violation& violation) {
  std::string text = violation.file;
  if (violation.line > 0) text += ":" + std::to_string(violation.line);
  if (!violation.include.empty()) text += ": #include " + violation.include;
  return text + ": " + violation.rule;
}

std::string Report(const std::vector<Violation>& violations) {
  std::string text;
  for (const Violation& violation : violations) text += ToString(violation) + "\n";
  return text;
}

bool IsTestSource(std::string_view path) {
  const fs::path p{std::string(path)};
  const std::string name = p.filename().string();
  if (name.ends_with("_test.cpp") || name.ends_with("_fixture.h")) return true;
  const fs::path folder = p.parent_path();
  return std::any_of(folder.begin(), folder.end(),
                     [](const fs::path& component) { return component == "testing"; });
}

std::vector<Violation> CheckFile(const Rules& rules, const std::string& file,
                                 const std::vector<Include>& includes, const Resolver& resolve) {
  const Room* room = RoomOf(rules, file);
  if (room == nullptr) return {Violation{file, 0, "", "", "file belongs to no room"}};
  const bool test = IsTestSource(file);
  std::vector<Violation> violations;
  for (const Include& include : includes) {
    std::optional<std::string> rule = include.angled
                                          ? AngleRule(rules, *room, test, include)
                                          : QuotedRule(rules, *room, test, include, resolve);
    if (rule) {
      violations.push_back(
          Violation{file, include.line, Spelled(include), room->name, std::move(*rule)});
    }
  }
  return violations;
}

Result<std::vector<Violation>> Check(const fs::path& root) {
  const fs::path doc = root / "docs" / "layering.md";
  const std::string markdown = ReadText(doc);
  if (markdown.empty()) {
    return MakeError(ErrorCode::kNotFound, "cannot read the layering table " + doc.string());
  }
  auto rules = ParseRules(markdown);
  if (!rules) return rules.error();
  std::vector<Violation> violations;
  for (const std::string& file : ListSourceFiles(root)) {
    const Resolver resolve = [&](std::string_view header) {
      return ResolveQuoted(root, file, header);
    };
    std::vector<Violation> found =
        CheckFile(*rules, file, ScanIncludes(ReadText(root / file)), resolve);
    std::move(found.begin(), found.end(), std::back_inserter(violations));
  }
  return violations;
}

}  // namespace nxtmap::layering
