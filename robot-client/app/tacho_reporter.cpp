#include "robot-client/app/tacho_reporter.h"

#include "protocol/codec.h"

namespace nxtmap::robot {

Status TachoReporter::MaybeSend(protocol::Connection& connection) {
  if (!due_) return Status::Ok();
  due_ = false;
  if (connection.encode_minor() < protocol::kTachoReportMinor) return Status::Ok();
  if (unavailable_ && unavailable_->code == ErrorCode::kUnsupported) return Status::Ok();
  Result<WheelCounts> counts = drive_.WheelRotationCounts();
  if (!counts) {
    unavailable_ = counts.error();
    return Status::Ok();
  }
  // Best-effort, never queued: a lost report is replaced after the next motion.
  const Status sent =
      connection.SendBestEffort(protocol::TachoReport{counts->left_deg, counts->right_deg});
  if (!sent) return sent.error().code == ErrorCode::kDisconnected ? sent : Status::Ok();
  ++sent_;
  return Status::Ok();
}

}  // namespace nxtmap::robot
