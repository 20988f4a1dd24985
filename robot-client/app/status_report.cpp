#include "robot-client/app/status_report.h"

#include "common/check.h"

namespace nxtmap::robot {

Result<bool> SendStatusReport(protocol::Connection& connection, const protocol::Message& report) {
  NXTMAP_CHECK(protocol::IsStatusReport(protocol::TypeOf(report)), "not a status report");
  const Status sent = connection.SendBestEffort(report);
  if (sent) return true;
  if (sent.error().code == ErrorCode::kDisconnected) return sent.error();
  return false;
}

}  // namespace nxtmap::robot
