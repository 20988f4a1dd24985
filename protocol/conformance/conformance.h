#pragma once
// nxtmap-conformance as a library: plays the server's part against a robot endpoint and
// checks each requirement of protocol/README.md in turn (handshake and version refusal,
// every command and its reply, sequence numbers, retransmission and duplicates, heartbeats
// and the watchdog, bad frames, errors). One result per requirement; requirements that
// need a robot that can move are marked so and skipped on a bench.

#include <chrono>
#include <ostream>
#include <string>
#include <vector>

#include "common/byte_stream.h"
#include "common/clock.h"

namespace nxtmap::conformance {

enum class Verdict { kPass, kFail, kSkip };
const char* ToString(Verdict verdict);

struct CheckResult {
  std::string id;           // "duplicates"
  std::string requirement;  // what the spec asks, in one line
  bool needs_motion = false;
  Verdict verdict = Verdict::kFail;
  std::string why;  // what was seen
};

struct ConformanceOptions {
  bool bench = false;  // skip the requirements that need a robot that can move
  // Each wait for an acknowledgement or a quick reply.
  std::chrono::milliseconds reply_timeout{5000};
  // Each wait for the end of a move or a sweep.
  std::chrono::milliseconds motion_timeout{60000};
  // The watchdog period the robot is expected to keep (README section 6: about 1.5 s).
  std::chrono::milliseconds watchdog{1500};
};

struct ConformanceReport {
  std::vector<CheckResult> results;
  int passed = 0;
  int failed = 0;
  int skipped = 0;
  bool ok() const { return failed == 0 && passed > 0; }
};

// "PASS  duplicates: a command sent twice ... -- acknowledged twice, answered once".
std::string FormatLine(const CheckResult& result);
// "21 passed, 0 failed" (", 6 skipped" when some were).
std::string FormatSummary(const ConformanceReport& report);

// Runs the suite over `stream`, a fresh connection to the robot (nothing sent on it yet).
// Each result is written to `out` (when not null) as soon as it is known.
ConformanceReport RunConformance(ByteStream& stream, Clock& clock,
                                 const ConformanceOptions& options, std::ostream* out);

}  // namespace nxtmap::conformance
