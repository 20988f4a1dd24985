#include "protocol/link_monitor.h"

#include <gtest/gtest.h>

namespace nxtmap::protocol {
namespace {

using std::chrono::milliseconds;

TimePoint At(int ms) { return TimePoint{} + milliseconds(ms); }

TEST(LinkMonitorTest, StatesFollowTheLastValidFrame) {
  LinkMonitor m(At(0), milliseconds(1000), milliseconds(2000), milliseconds(5000));
  EXPECT_EQ(m.State(At(0)), LinkState::kConnecting);
  EXPECT_EQ(m.State(At(4999)), LinkState::kConnecting);
  EXPECT_EQ(m.State(At(5000)), LinkState::kLost);
  m.OnValidFrame(At(6000));
  EXPECT_EQ(m.State(At(7999)), LinkState::kConnected);
  EXPECT_EQ(m.State(At(8000)), LinkState::kStale);
  EXPECT_EQ(m.State(At(10999)), LinkState::kStale);
  EXPECT_EQ(m.State(At(11000)), LinkState::kLost);
  m.OnValidFrame(At(11500));
  EXPECT_EQ(m.State(At(11500)), LinkState::kConnected);
  EXPECT_STREQ(ToString(LinkState::kStale), "stale");
}

TEST(LinkMonitorTest, HeartbeatDueWhenIdle) {
  LinkMonitor m(At(0), milliseconds(1000), milliseconds(2000), milliseconds(5000));
  EXPECT_FALSE(m.HeartbeatDue(At(999)));
  EXPECT_TRUE(m.HeartbeatDue(At(1000)));
  m.OnSent(At(1000));
  m.OnSent(At(1500));
  EXPECT_FALSE(m.HeartbeatDue(At(2400)));
  EXPECT_EQ(m.NextHeartbeat(), At(2500));
}

}  // namespace
}  // namespace nxtmap::protocol
