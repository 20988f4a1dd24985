#include "server/session/session_snapshot.h"

namespace nxtmap {

const char* ToString(SessionPhase phase) {
  switch (phase) {
    case SessionPhase::kSetStartPose: return "set-start-pose";
    case SessionPhase::kFirstSweep: return "first-sweep";
    case SessionPhase::kPoseAfterSweep: return "pose-after-sweep";
    case SessionPhase::kSynchronise: return "synchronise";
    case SessionPhase::kMoveToNode: return "move-to-node";
    case SessionPhase::kBackOff: return "back-off";
    case SessionPhase::kSweep: return "sweep";
    case SessionPhase::kFinished: return "finished";
    case SessionPhase::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace nxtmap
