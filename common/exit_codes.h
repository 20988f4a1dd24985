#pragma once
// The exit codes of every nxtmap program: one code per kind of failure, the same kind with
// the same code in every program. docs/exit_codes.md has the table and what each program
// means by each code; every program's --help lists its own (ExitCodesHelp).

#include <algorithm>
#include <initializer_list>
#include <string>
#include <utility>

namespace nxtmap::exit_code {

inline constexpr int kOk = 0;
// A bad command line, config value or input file (world, map, log, config), or an unusable
// output folder: refused before anything was done.
inline constexpr int kBadInput = 2;
// The peer could not be reached or did not complete the handshake in time: the robot (for
// the server and the conformance suite), the server (for the robot client), the brick.
inline constexpr int kUnreachable = 3;
// The link was lost for good during a session.
inline constexpr int kLinkLost = 4;
// The run failed: the robot refused a command or cannot move, an output could not be
// written, a replay diverged, a check of the run failed.
inline constexpr int kFailed = 5;
// Stopped by signal N: kSignalBase + N (SIGINT 130, SIGTERM 143).
inline constexpr int kSignalBase = 128;

// The --help paragraph: a heading naming the shared table, then one line per code this
// program uses, each {"2", "what it means here"}.
inline std::string ExitCodesHelp(std::initializer_list<std::pair<const char*, const char*>> codes) {
  std::string text =
      "Exit codes (one per kind of failure, the same in every nxtmap program; "
      "docs/exit_codes.md):";
  for (const auto& [code, meaning] : codes) {
    std::string label = code;
    label.resize(std::max<std::size_t>(label.size(), 6), ' ');
    text += "\n  " + label + " " + meaning;
  }
  return text;
}

}  // namespace nxtmap::exit_code
