#pragma once
// Robot time by kind of request (docs/algorithms.md "Robot time"): a real NXT's time is the
// scarcest resource of a session, so the run reports where it went. The session names the
// kind of every request it makes (SessionSnapshot::last_request); whoever can read the
// robot's clock (server/app/run) adds each request's duration here. A plain value.

namespace nxtmap {

// What a robot request was for. A sweep at a node already swept is a revisit; a move that
// an obstacle stopped is a blocked move; the move back to the node it set out from after a
// block is a back-off; GetPose and SetPose are pose requests (no motion).
enum class RequestKind { kNone, kPose, kSweep, kRevisitSweep, kMove, kBlockedMove, kBackOff };

const char* ToString(RequestKind kind);

struct RobotTimeByKind {
  double sweeps_s = 0.0;
  double revisit_sweeps_s = 0.0;
  double moves_s = 0.0;
  double blocked_moves_s = 0.0;
  double back_offs_s = 0.0;
  double pose_s = 0.0;

  // Adds `seconds` to `kind`'s total; kNone (no request) adds to nothing.
  void Add(RequestKind kind, double seconds);
  double Total() const {
    return sweeps_s + revisit_sweeps_s + moves_s + blocked_moves_s + back_offs_s + pose_s;
  }
};

}  // namespace nxtmap
