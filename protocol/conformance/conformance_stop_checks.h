#pragma once
// Internal to the conformance suite: the checks of STOP during a command and of a command
// sent again under its number (conformance_stop_checks.cpp, protocol/README.md sections
// 7.3 and 9.3), run from the motion checks' and the bench checks' tables.

#include "protocol/conformance/conformance_checks.h"

namespace nxtmap::conformance::checks {

// STOP during a MOVE_TO: MOVE_RESULT stopped (2), then STOP's POSE_REPORT, in that order.
Outcome StopDuringMove(Suite& s);
// STOP during a sweep: the SWEEP_READINGS of the readings taken (total < count), then
// STOP's POSE_REPORT, in that order.
Outcome StopDuringSweep(Suite& s);
// A MOVE_TO sent again under its number while it runs is not executed again, not refused:
// its one MOVE_RESULT follows when it ends.
Outcome RepeatWhileRunning(Suite& s);
// A command sent again as a new frame under the same number once done is not executed
// again: its reply is sent again (a sweep on a robot that moves, a READING on a bench).
Outcome SameNumber(Suite& s);

}  // namespace nxtmap::conformance::checks
