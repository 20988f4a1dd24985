#pragma once
// The robot's TACHO_REPORT (protocol/README.md "What 2.2 adds"): the drive's wheel rotation
// counts, sent best-effort right after each handshake and after every move and sweep ends.
// Only to a server whose minor knows the type (kTachoReportMinor): an older one is sent
// none. A drive that cannot count its wheels is asked once; its answer is kept for the log
// and nothing more is sent.

#include <optional>

#include "common/result.h"
#include "protocol/connection.h"
#include "robot-client/hardware/drive.h"

namespace nxtmap::robot {

class TachoReporter {
 public:
  explicit TachoReporter(Drive& drive) : drive_(drive) {}

  // A report is owed (a handshake, the end of a move or a sweep).
  void Due() { due_ = true; }

  // Sends the owed report on `connection`, if any and if its peer knows the type. A failed
  // read of the counts is no link error: this report is dropped (the next one reads them
  // again), unless the drive cannot count at all (kUnsupported): then none is sent again.
  // Errors: only a link that is over (kDisconnected).
  Status MaybeSend(protocol::Connection& connection);

  // Why the drive will never give counts (kUnsupported), once it said so; for the log.
  const std::optional<Error>& unavailable() const { return unavailable_; }
  int sent() const { return sent_; }

 private:
  Drive& drive_;
  bool due_ = false;
  std::optional<Error> unavailable_;
  int sent_ = 0;
};

}  // namespace nxtmap::robot
