#pragma once
// Internal to the conformance suite: the checks of the link itself (conformance_link_checks.cpp),
// which the bench checks' table runs among the command checks (conformance_bench_checks.cpp).
// The audits of the robot's sequence and command numbers that end a run are FinalChecks()
// (conformance_checks.h).

#include "protocol/conformance/conformance_checks.h"

namespace nxtmap::conformance::checks {

// A reliable command is acknowledged at once by one well-formed ACK.
Outcome Acknowledgement(Suite& s);
// A reply left unacknowledged is sent again (same seq, IS_RETRANSMIT) until acknowledged.
Outcome RobotRetransmits(Suite& s);
// A command sent twice with the same seq is acknowledged twice and executed once.
Outcome Duplicates(Suite& s);
// Garbage and malformed frames are dropped without losing the next good frame.
Outcome BadFrames(Suite& s);
// A reliable frame of an unknown type is acknowledged, and the link goes on.
Outcome UnknownType(Suite& s);
// A command whose payload does not decode is acknowledged, not executed, not answered.
Outcome BadPayload(Suite& s);
// An idle robot sends best-effort HEARTBEATs every 250 ms.
Outcome Heartbeats(Suite& s);

}  // namespace nxtmap::conformance::checks
