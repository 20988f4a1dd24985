#include "tests/layering/markdown_table.h"

#include <algorithm>

namespace nxtmap::layering {

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    lines.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::optional<std::vector<std::string>> SplitRow(std::string_view line) {
  line = Trim(line);
  // A row needs its opening and closing bar; "|" alone is no row either.
  if (line.size() < 2 || line.front() != '|' || line.back() != '|') return std::nullopt;
  line = line.substr(1, line.size() - 2);
  std::vector<std::string> cells;
  while (true) {
    const auto bar = line.find('|');
    cells.emplace_back(Trim(line.substr(0, bar)));
    if (bar == std::string_view::npos) break;
    line.remove_prefix(bar + 1);
  }
  return cells;
}

bool IsSeparatorRow(const std::vector<std::string>& cells) {
  return std::all_of(cells.begin(), cells.end(), [](const std::string& cell) {
    return !cell.empty() && cell.find_first_not_of("-: ") == std::string::npos;
  });
}

std::vector<std::string> SplitList(std::string_view cell) {
  std::vector<std::string> items;
  if (Trim(cell).empty()) return items;
  while (true) {
    const auto comma = cell.find(',');
    items.emplace_back(Trim(cell.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    cell.remove_prefix(comma + 1);
  }
  return items;
}

}  // namespace nxtmap::layering
