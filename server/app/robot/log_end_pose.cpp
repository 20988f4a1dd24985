#include "server/app/robot/log_end_pose.h"

#include <map>
#include <variant>

namespace nxtmap::app {
namespace {

// The odometry pose a reply reports, if it reports one; a sweep's last reading is where the
// robot stood at its end (no turn follows it: robot-client/app/sweep_executor.h).
std::optional<Pose2> ReportedPose(const protocol::Message& m) {
  if (const auto* p = std::get_if<protocol::PoseReport>(&m)) return p->odom_pose;
  if (const auto* r = std::get_if<protocol::MoveResult>(&m)) return r->odom_pose;
  if (const auto* s = std::get_if<protocol::SweepReadings>(&m); s != nullptr && !s->readings.empty()) {
    return s->readings.back().odom_pose;
  }
  if (const auto* r = std::get_if<protocol::Reading>(&m)) return r->reading.odom_pose;
  return std::nullopt;
}

const SweepNote* LastNoteWithTruth(const std::vector<SweepNote>& notes) {
  const SweepNote* last = nullptr;
  for (const SweepNote& n : notes) {
    if (n.truth && (last == nullptr || n.line > last->line)) last = &n;
  }
  return last;
}

}  // namespace

LogEndPose FindLogEndPose(const std::vector<ReplayRobot::Event>& events, const std::vector<SweepNote>& notes) {
  const SweepNote* note = LastNoteWithTruth(notes);
  LogEndPose end;
  std::map<protocol::CommandId, protocol::MessageType> sent;  // the latest command of each number
  const auto reach_note = [&] {
    if (note != nullptr && !end.truth) end.truth = note->truth;
  };
  for (const ReplayRobot::Event& e : events) {
    if (note != nullptr && e.line > note->line) reach_note();
    if (e.outgoing) {
      sent[protocol::CommandOf(e.message)] = protocol::TypeOf(e.message);
      continue;
    }
    const std::optional<Pose2> pose = ReportedPose(e.message);
    if (!pose) continue;
    const auto command = sent.find(protocol::CommandOf(e.message));
    const bool set_pose = command != sent.end() && command->second == protocol::MessageType::kSetPose &&
                          std::holds_alternative<protocol::PoseReport>(e.message);
    // A motion since the last report moves the truth; SET_POSE only renames the place.
    if (end.truth && end.odometry && !set_pose) end.truth = Compose(*end.truth, Between(*end.odometry, *pose));
    end.odometry = pose;
  }
  reach_note();
  return end;
}

}  // namespace nxtmap::app
