#include "tests/layering/rules_match.h"

#include <cctype>

namespace nxtmap::layering {
namespace {

constexpr std::string_view kAnyBelow = "/...";

std::string_view FirstComponent(std::string_view header) {
  return header.substr(0, header.find('/'));
}

}  // namespace

bool FolderHolds(std::string_view folder, std::string_view path) {
  if (!path.starts_with(folder)) return false;
  return path.size() == folder.size() || path[folder.size()] == '/';
}

const Room* RoomOf(const Rules& rules, std::string_view path) {
  const Room* best = nullptr;
  std::size_t best_length = 0;
  for (const Room& room : rules.rooms) {
    for (const std::string& folder : room.folders) {
      if (FolderHolds(folder, path) && (best == nullptr || folder.size() > best_length)) {
        best = &room;
        best_length = folder.size();
      }
    }
  }
  return best;
}

const Room* FindRoom(const Rules& rules, std::string_view name) {
  for (const Room& room : rules.rooms) {
    if (room.name == name) return &room;
  }
  return nullptr;
}

bool PatternMatches(std::string_view pattern, std::string_view header) {
  if (pattern.ends_with(kAnyBelow)) {
    const std::string_view head = pattern.substr(0, pattern.size() - kAnyBelow.size());
    if (head.ends_with('*')) {
      const std::string_view stem = head.substr(0, head.size() - 1);
      return header.find('/') != std::string_view::npos && FirstComponent(header).starts_with(stem);
    }
    return header.size() > head.size() && header.starts_with(head) && header[head.size()] == '/';
  }
  if (pattern.ends_with('*')) {
    // The uppercase letter is what tells a Qt class header (<QWidget>) from a system header
    // that merely begins with the same letter.
    const std::string_view stem = pattern.substr(0, pattern.size() - 1);
    const std::string_view first = FirstComponent(header);
    return first.size() > stem.size() && first.starts_with(stem) &&
           std::isupper(static_cast<unsigned char>(first[stem.size()])) != 0;
  }
  return header == pattern;
}

std::optional<std::string> PatternProblem(std::string_view pattern) {
  if (pattern.empty()) return "empty include-path pattern";
  if (pattern.front() == '/')
    return "include-path pattern `" + std::string(pattern) + "` starts with '/'";
  std::string_view head = pattern;
  if (head.ends_with(kAnyBelow)) head.remove_suffix(kAnyBelow.size());
  if (head.empty()) return "include-path pattern `" + std::string(pattern) + "` names no folder";
  if (head.find("...") != std::string_view::npos) {
    return "include-path pattern `" + std::string(pattern) + "`: `...` may only end it as `/...`";
  }
  const auto star = head.find('*');
  const bool star_ends_first_component =
      star == head.size() - 1 && head.find('/') == std::string_view::npos;
  if (star != std::string_view::npos && (!star_ends_first_component || star == 0)) {
    return "include-path pattern `" + std::string(pattern) +
           "`: `*` may only end a non-empty first component, as in `Q*` or `Qt*/...`";
  }
  return std::nullopt;
}

const Family* FamilyOf(const Rules& rules, std::string_view header) {
  for (const Family& family : rules.families) {
    for (const std::string& pattern : family.patterns) {
      if (PatternMatches(pattern, header)) return &family;
    }
  }
  return nullptr;
}

}  // namespace nxtmap::layering
