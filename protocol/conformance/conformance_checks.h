#pragma once
// Internal to the conformance suite: the checks, one function per requirement of
// protocol/README.md, and the state they share (what the handshake told us).

#include <optional>
#include <span>
#include <string>

#include "protocol/messages.h"
#include "protocol/conformance/conformance.h"
#include "protocol/conformance/conformance_probe.h"

namespace nxtmap::conformance::checks {

struct Suite {
  Probe& probe;
  const ConformanceOptions& options;
  std::optional<protocol::HelloAck> hello_ack;  // set by the handshake check
};

struct Outcome {
  Verdict verdict = Verdict::kFail;
  std::string why;
};
inline Outcome Pass(std::string why) { return {Verdict::kPass, std::move(why)}; }
inline Outcome Fail(std::string why) { return {Verdict::kFail, std::move(why)}; }
inline Outcome Skip(std::string why) { return {Verdict::kSkip, std::move(why)}; }

using CheckFn = Outcome (*)(Suite&);

struct CheckDef {
  const char* id;
  const char* requirement;
  bool needs_motion;
  CheckFn run;
  // Only for a robot that reports it cannot move (not listed for one that can).
  bool bench_rig_only = false;
};

// In the order they run: the handshake first, the motion checks after the bench checks,
// the sequence-number audit of the whole run last.
std::span<const CheckDef> BenchChecks();
std::span<const CheckDef> MotionChecks();
std::span<const CheckDef> FinalChecks();

// Shared helpers.
Result<Pose2> AskPose(Suite& suite);
bool PosesMatch(const Pose2& a, const Pose2& b, double tolerance_m, double tolerance_rad);
// "27.4 s"
std::string Seconds(Duration d);

}  // namespace nxtmap::conformance::checks
