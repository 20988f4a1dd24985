#include "protocol/conformance/conformance.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/angle.h"
#include "common/duration_text.h"
#include "protocol/conformance/conformance_checks.h"
#include "protocol/conformance/raw_link.h"
#include "protocol/hello_proof.h"

namespace nxtmap::conformance {

const char* ToString(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kFail:
      return "FAIL";
    case Verdict::kSkip:
      return "SKIP";
  }
  return "?";
}

std::string FormatLine(const CheckResult& r) {
  std::string line = std::string(ToString(r.verdict)) + "  " + r.id;
  if (r.needs_motion) line += " [needs motion]";
  line += ": " + r.requirement;
  if (!r.why.empty()) line += " -- " + r.why;
  return line;
}

std::string FormatSummary(const ConformanceReport& report) {
  std::string line =
      std::to_string(report.passed) + " passed, " + std::to_string(report.failed) + " failed";
  if (report.skipped > 0) line += ", " + std::to_string(report.skipped) + " skipped";
  return line;
}

namespace checks {
namespace {

// splitmix64's finaliser: spreads a clock reading over 64 bits.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Result<Pose2> AskPose(Suite& suite) {
  Result<protocol::Message> reply = suite.probe.Ask(
      protocol::GetPose{}, protocol::MessageType::kPoseReport, suite.options.reply_timeout);
  if (!reply) return reply.error();
  return std::get<protocol::PoseReport>(*reply).odom_pose;
}

protocol::Hello MakeHello(Suite& suite) {
  protocol::Hello hello = suite.hello;
  // A fresh nonce for each connection (README section 7.1), from the clock and the last.
  const auto now = suite.probe.link().clock().Now().time_since_epoch().count();
  hello.nonce = Mix(suite.hello.nonce ^ static_cast<std::uint64_t>(now));
  suite.hello.nonce = hello.nonce;
  hello.proof = suite.key ? protocol::HelloProof(*suite.key, hello.nonce, hello.session_id) : 0;
  return hello;
}

Result<SweepReply> CollectSweep(Suite& suite, protocol::CommandId number, Duration timeout) {
  SweepReply reply;
  bool first = true;
  while (first || static_cast<int>(reply.readings.size()) < reply.total) {
    Result<protocol::Message> got = suite.probe.NextReplyOf({number}, timeout, "SWEEP_READINGS");
    if (!got) {
      return MakeError(got.error().code, "after " + std::to_string(reply.readings.size()) +
                                             " readings: " + got.error().message);
    }
    const auto* part = std::get_if<protocol::SweepReadings>(&*got);
    if (!part) {
      return MakeError(ErrorCode::kProtocol, "expected SWEEP_READINGS, got " + Describe(*got));
    }
    ++reply.frames;
    if (first) reply.total = part->total;
    first = false;
    if (part->total != reply.total ||
        part->first_index != static_cast<int>(reply.readings.size())) {
      return MakeError(ErrorCode::kProtocol,
                       "SWEEP_READINGS frame " + std::to_string(reply.frames) + ": first " +
                           std::to_string(part->first_index) + ", total " +
                           std::to_string(part->total) + " (expected first " +
                           std::to_string(reply.readings.size()) + ", total " +
                           std::to_string(reply.total) + ")");
    }
    if (part->readings.empty() && reply.total != 0) {
      return MakeError(ErrorCode::kProtocol, "an empty SWEEP_READINGS frame inside a sweep");
    }
    reply.readings.insert(reply.readings.end(), part->readings.begin(), part->readings.end());
  }
  return reply;
}

bool PosesMatch(const Pose2& a, const Pose2& b, double tolerance_m, double tolerance_rad) {
  return std::abs(a.x - b.x) <= tolerance_m && std::abs(a.y - b.y) <= tolerance_m &&
         std::abs(AngleDiff(a.theta, b.theta)) <= tolerance_rad;
}

std::string Seconds(Duration d) {
  const double s = std::chrono::duration<double>(d).count();
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

}  // namespace checks

ConformanceReport RunConformance(ByteStream& stream, Clock& clock,
                                 const ConformanceOptions& options, std::ostream* out) {
  using namespace checks;
  RawLink link(stream, clock);
  Probe probe(link, options.reply_timeout);
  Suite suite{probe, options, std::nullopt, {}, std::nullopt};
  suite.hello.name = "nxtmap-conformance";
  suite.hello.session_id = options.session_id;
  while (suite.hello.session_id == 0) {
    suite.hello.session_id = static_cast<std::uint32_t>(
        Mix(static_cast<std::uint64_t>(clock.Now().time_since_epoch().count())));
  }
  suite.hello.nonce = suite.hello.session_id;
  if (!options.token.empty()) suite.key = protocol::KeyFromToken(options.token);
  ConformanceReport report;

  auto record = [&](const CheckDef& check, Outcome outcome) {
    CheckResult r{check.id, check.requirement, check.needs_motion, outcome.verdict,
                  std::move(outcome.why)};
    switch (r.verdict) {
      case Verdict::kPass:
        ++report.passed;
        break;
      case Verdict::kFail:
        ++report.failed;
        break;
      case Verdict::kSkip:
        ++report.skipped;
        break;
    }
    if (out) *out << FormatLine(r) << std::endl;
    report.results.push_back(std::move(r));
  };
  bool handshake_phase = true;
  auto run = [&](const CheckDef& check) {
    if (!suite.hello_ack && !handshake_phase) {
      record(check, Fail("not run: no handshake"));
      return;
    }
    if (check.bench_rig_only && suite.hello_ack && suite.hello_ack->capabilities.can_move) return;
    if (check.needs_motion && options.bench) {
      record(check, Skip("--bench"));
      return;
    }
    if (check.needs_motion && suite.hello_ack && !suite.hello_ack->capabilities.can_move) {
      record(check, Skip("the robot reports that it cannot move"));
      return;
    }
    Outcome outcome = check.run(suite);
    const bool failed = outcome.verdict == Verdict::kFail;
    record(check, std::move(outcome));
    // Whatever a failed check left behind is not the next check's business: a reply that
    // came late, a move it left running.
    if (failed && suite.hello_ack) {
      probe.DrainUntilQuiet(std::chrono::seconds(1), options.motion_timeout);
    } else {
      probe.Drain(std::chrono::milliseconds(20));
    }
  };
  for (const CheckDef& check : HandshakeChecks()) run(check);
  handshake_phase = false;
  for (const CheckDef& check : BenchChecks()) run(check);
  for (const CheckDef& check : MotionChecks()) run(check);
  for (const CheckDef& check : FinalChecks()) run(check);
  for (const CheckDef& check : ConnectionChecks()) run(check);
  if (out) *out << FormatSummary(report) << std::endl;
  return report;
}

}  // namespace nxtmap::conformance
