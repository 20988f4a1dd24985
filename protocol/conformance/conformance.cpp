#include "protocol/conformance/conformance.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/angle.h"
#include "common/duration_text.h"
#include "protocol/conformance/conformance_checks.h"
#include "protocol/conformance/raw_link.h"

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

Result<Pose2> AskPose(Suite& suite) {
  Result<protocol::Message> reply = suite.probe.Ask(
      protocol::GetPose{}, protocol::MessageType::kPoseReport, suite.options.reply_timeout);
  if (!reply) return reply.error();
  return std::get<protocol::PoseReport>(*reply).odom_pose;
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
  Suite suite{probe, options, std::nullopt};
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
  auto run = [&](const CheckDef& check) {
    const std::string id = check.id;
    if (!suite.hello_ack && id != "version-refusal" && id != "handshake") {
      record(check, Fail("not run: no handshake"));
      return;
    }
    if (check.bench_rig_only && suite.hello_ack && suite.hello_ack->capabilities.can_move) return;
    if (check.needs_motion && options.bench) {
      record(check, Skip("--bench"));
      return;
    }
    if (check.needs_motion && !suite.hello_ack->capabilities.can_move) {
      record(check, Skip("the robot reports that it cannot move"));
      return;
    }
    record(check, check.run(suite));
    // Whatever a failed check left behind is not the next check's business.
    probe.Drain(std::chrono::milliseconds(20));
  };
  for (const CheckDef& check : BenchChecks()) run(check);
  for (const CheckDef& check : MotionChecks()) run(check);
  for (const CheckDef& check : FinalChecks()) run(check);
  if (out) *out << FormatSummary(report) << std::endl;
  return report;
}

}  // namespace nxtmap::conformance
