#pragma once
// nxtmap-conformance as a library: plays the server's part against a robot endpoint and
// checks each requirement of protocol/README.md (2.0) in turn (commands before HELLO,
// version refusal in the HELLO's framing, the handshake and its session, every command and
// its reply matched by command number, sequence and command numbers, retransmission and
// duplicates, a command sent again under its number, heartbeats and the watchdog, STOP
// during a move or a sweep, bad frames, errors, a second server and a takeover). One
// result per requirement; requirements that need a robot that can move are marked so and
// skipped on a bench.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "common/byte_stream.h"
#include "common/clock.h"
#include "common/result.h"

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
  // The watchdog period the robot is expected to keep (README section 6: 1.0 s).
  std::chrono::milliseconds watchdog{1000};
  // The shared token (README section 7.4) as the token file holds it; empty: none.
  std::string token;
  // The session id of the suite's HELLO; 0: one drawn from the clock, so that a robot does
  // not take a new run of the suite for a reconnect of the last.
  std::uint32_t session_id = 0;
  // Opens another connection to the robot's endpoint (TCP): the checks of a second server
  // and of a takeover need it; unset, they are skipped.
  std::function<Result<std::unique_ptr<ByteStream>>()> open_another;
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
