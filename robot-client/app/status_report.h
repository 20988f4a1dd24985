#pragma once
// How the robot sends a status report (BATTERY_REPORT, TACHO_REPORT): best-effort, never
// queued, since a lost one is replaced by the next, and a failed send is no reason to end
// the connection unless the link is over.

#include "common/result.h"
#include "protocol/connection.h"
#include "protocol/messages.h"

namespace nxtmap::robot {

// Sends `report` once. True when it went out, false when the send failed and the report
// was dropped; the only error is a link that is over (kDisconnected), which ends the
// connection.
Result<bool> SendStatusReport(protocol::Connection& connection, const protocol::Message& report);

}  // namespace nxtmap::robot
