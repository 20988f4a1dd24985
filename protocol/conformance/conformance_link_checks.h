#pragma once
// Internal to the conformance suite: the checks of the link itself (conformance_link_checks.cpp),
// which the bench checks' table runs among the command checks (conformance_bench_checks.cpp).
// The sequence-number audit that ends a run is FinalChecks() (conformance_checks.h).

#include "protocol/conformance/conformance_checks.h"

namespace nxtmap::conformance::checks {

// A HELLO of another major version is refused with ERROR version mismatch.
Outcome VersionRefusal(Suite& s);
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
// A command whose payload does not decode is acknowledged, not executed.
Outcome BadPayload(Suite& s);
// An idle robot sends best-effort HEARTBEATs about every second.
Outcome Heartbeats(Suite& s);

}  // namespace nxtmap::conformance::checks
