#pragma once
// The headless program's progress on stderr: one line updated in place ("\r") when stderr
// is a terminal, plain lines (one per sweep) otherwise, e.g.
//   nodes 4/9  sweeps 5  blocked 1  robot time 83.2 s  [sweep]
// and, at the end, a summary saying how the session ended and where the map is.

#include <cstdio>
#include <string>

#include "server/app/run/session_runner.h"

namespace nxtmap::app {

class ProgressPrinter final : public RunObserver {
 public:
  // `interactive`: the updating line (isatty(stderr)).
  ProgressPrinter(std::FILE* out, bool interactive) : out_(out), interactive_(interactive) {}

  void OnInfo(const std::string& line) override;
  void OnProgress(const RunProgress& progress) override;
  // The closing lines: how it ended, the counts, the times, and the paths.
  void PrintSummary(const RunSummary& summary);

  static std::string FormatProgress(const RunProgress& progress);

 private:
  void EndLine();

  std::FILE* out_;
  bool interactive_;
  bool line_open_ = false;
  int last_sweeps_ = -1;
};

}  // namespace nxtmap::app
