#include "robot-client/app/tacho_reporter.h"

#include "protocol/codec.h"
#include "robot-client/app/status_report.h"

namespace nxtmap::robot {

Status TachoReporter::MaybeSend(protocol::Connection& connection) {
  if (!due_) return Status::Ok();
  due_ = false;
  if (connection.encode_minor() < protocol::kTachoReportMinor) return Status::Ok();
  if (unavailable_) return Status::Ok();
  Result<WheelCounts> counts = drive_.WheelRotationCounts();
  if (!counts) {
    // A failed read (an I2C or link error) drops only this report.
    if (counts.error().code == ErrorCode::kUnsupported) unavailable_ = counts.error();
    return Status::Ok();
  }
  // A lost report is replaced after the next motion.
  const Result<bool> sent =
      SendStatusReport(connection, protocol::TachoReport{counts->left_deg, counts->right_deg});
  if (!sent) return sent.error();
  if (*sent) ++sent_;
  return Status::Ok();
}

}  // namespace nxtmap::robot
