#include "protocol/link_monitor.h"

namespace nxtmap::protocol {

const char* ToString(LinkState state) {
  switch (state) {
    case LinkState::kConnecting: return "connecting";
    case LinkState::kConnected: return "connected";
    case LinkState::kStale: return "stale";
    case LinkState::kLost: return "lost";
  }
  return "unknown";
}

LinkMonitor::LinkMonitor(TimePoint start, Duration heartbeat_interval, Duration stale_after,
                         Duration lost_after)
    : start_(start),
      last_sent_(start),
      heartbeat_interval_(heartbeat_interval),
      stale_after_(stale_after),
      lost_after_(lost_after) {}

void LinkMonitor::OnValidFrame(TimePoint now) {
  received_ = true;
  last_received_ = now;
}

void LinkMonitor::OnSent(TimePoint now) { last_sent_ = now; }

LinkState LinkMonitor::State(TimePoint now) const {
  if (!received_) return now - start_ >= lost_after_ ? LinkState::kLost : LinkState::kConnecting;
  const Duration silent = now - last_received_;
  if (silent >= lost_after_) return LinkState::kLost;
  if (silent >= stale_after_) return LinkState::kStale;
  return LinkState::kConnected;
}

TimePoint LinkMonitor::NextChange(TimePoint now) const {
  if (!received_) return now - start_ >= lost_after_ ? TimePoint::max() : start_ + lost_after_;
  if (now - last_received_ < stale_after_) return last_received_ + stale_after_;
  if (now - last_received_ < lost_after_) return last_received_ + lost_after_;
  return TimePoint::max();
}

}  // namespace nxtmap::protocol
