#pragma once
// Internal to the conformance suite: the checks, one function per requirement of
// protocol/README.md, and the state they share (what the handshake told us).

#include <optional>
#include <span>
#include <string>

#include "protocol/hello_proof.h"
#include "protocol/messages.h"
#include "protocol/conformance/conformance.h"
#include "protocol/conformance/conformance_probe.h"

namespace nxtmap::conformance::checks {

struct Suite {
  Probe& probe;
  const ConformanceOptions& options;
  std::optional<protocol::HelloAck> hello_ack;  // set by the handshake check
  protocol::Hello hello;                        // the suite's HELLO (session id, nonce, proof)
  std::optional<protocol::TokenKey> key;        // with options.token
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

// In the order they run: the checks before and of the handshake first, the bench checks,
// the motion checks, the audits of the robot's sequence and command numbers, and last the
// checks that open other connections (the takeover ends the first one).
std::span<const CheckDef> HandshakeChecks();
std::span<const CheckDef> BenchChecks();
std::span<const CheckDef> MotionChecks();
std::span<const CheckDef> FinalChecks();
std::span<const CheckDef> ConnectionChecks();

// Shared helpers.
Result<Pose2> AskPose(Suite& suite);
// The suite's HELLO on this connection, with a fresh nonce and its proof.
protocol::Hello MakeHello(Suite& suite);
// Collects a sweep's SWEEP_READINGS frames for command `number` until `total` readings
// (the first frame's total) have come; an error names the frame that was wrong.
struct SweepReply {
  int total = 0;
  int frames = 0;
  std::vector<SonarReading> readings;
};
Result<SweepReply> CollectSweep(Suite& suite, protocol::CommandId number, Duration timeout);
bool PosesMatch(const Pose2& a, const Pose2& b, double tolerance_m, double tolerance_rad);
// "27.4 s"
std::string Seconds(Duration d);

}  // namespace nxtmap::conformance::checks
