#include "server/session/robot_time.h"

namespace nxtmap {

const char* ToString(RequestKind kind) {
  switch (kind) {
    case RequestKind::kNone: return "none";
    case RequestKind::kPose: return "pose";
    case RequestKind::kSweep: return "sweep";
    case RequestKind::kRevisitSweep: return "revisit_sweep";
    case RequestKind::kMove: return "move";
    case RequestKind::kBlockedMove: return "blocked_move";
    case RequestKind::kBackOff: return "back_off";
  }
  return "none";
}

void RobotTimeByKind::Add(RequestKind kind, double seconds) {
  switch (kind) {
    case RequestKind::kNone: return;
    case RequestKind::kPose: pose_s += seconds; return;
    case RequestKind::kSweep: sweeps_s += seconds; return;
    case RequestKind::kRevisitSweep: revisit_sweeps_s += seconds; return;
    case RequestKind::kMove: moves_s += seconds; return;
    case RequestKind::kBlockedMove: blocked_moves_s += seconds; return;
    case RequestKind::kBackOff: back_offs_s += seconds; return;
  }
}

}  // namespace nxtmap
