#pragma once
// The few markdown pieces docs/layering.md is written in: lines, table rows split into cells,
// comma-separated name lists. Pure text functions, so the rules parser stays about rules.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nxtmap::layering {

// `text` without leading and trailing spaces and tabs.
std::string_view Trim(std::string_view text);

// The lines of `text`, without their line ends; a final line end adds no empty line.
std::vector<std::string_view> SplitLines(std::string_view text);

// The trimmed cells of a `| a | b |` row, or nullopt when the line is not a table row.
std::optional<std::vector<std::string>> SplitRow(std::string_view line);

// True for the `|---|:--:|` line under a table's header.
bool IsSeparatorRow(const std::vector<std::string>& cells);

// "a, b ,c" -> {"a", "b", "c"}; "" -> {}. An empty item ("a, , b") is kept as "" so the
// caller can refuse it with a message rather than silently dropping a name.
std::vector<std::string> SplitList(std::string_view cell);

}  // namespace nxtmap::layering
