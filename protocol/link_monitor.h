#pragma once
// Link liveness, sans I/O (protocol/README.md, "Heartbeats and liveness"): any valid frame
// from the peer proves the link; nothing for stale_after makes it stale, for lost_after
// lost (also when no frame has come since the start). A heartbeat is due when this end
// has sent nothing for heartbeat_interval.

#include "common/clock.h"

namespace nxtmap::protocol {

enum class LinkState { kConnecting, kConnected, kStale, kLost };
const char* ToString(LinkState state);

class LinkMonitor {
 public:
  LinkMonitor(TimePoint start, Duration heartbeat_interval, Duration stale_after,
              Duration lost_after);

  void OnValidFrame(TimePoint now);
  void OnSent(TimePoint now);

  LinkState State(TimePoint now) const;
  // When State will next change if no frame comes (stale, then lost); TimePoint::max() once
  // lost.
  TimePoint NextChange(TimePoint now) const;
  TimePoint NextHeartbeat() const { return last_sent_ + heartbeat_interval_; }
  bool HeartbeatDue(TimePoint now) const { return now >= NextHeartbeat(); }

 private:
  TimePoint start_;
  TimePoint last_sent_;
  TimePoint last_received_{};
  bool received_ = false;
  Duration heartbeat_interval_, stale_after_, lost_after_;
};

}  // namespace nxtmap::protocol
