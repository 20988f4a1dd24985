#include "gui/snapshot_bridge.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTest>
#include <QThread>
#include <thread>

#include "gui/gui_test_support.h"

namespace nxtmap::gui {
namespace {

TEST(SnapshotBridgeTest, AFloodOfSnapshotsIsCoalescedAndTheLatestWins) {
  SnapshotBridge bridge;
  std::vector<std::shared_ptr<const host::ViewSnapshot>> received;
  std::vector<LogLine> lines;
  QObject::connect(&bridge, &SnapshotBridge::SnapshotReady,
                   [&](std::shared_ptr<const host::ViewSnapshot> s) { received.push_back(std::move(s)); });
  QObject::connect(&bridge, &SnapshotBridge::LogLines,
                   [&](const std::vector<LogLine>& l) { lines.insert(lines.end(), l.begin(), l.end()); });
  constexpr int kPosted = 2000;
  std::vector<std::shared_ptr<const host::ViewSnapshot>> posted;
  for (int i = 0; i < kPosted; ++i) posted.push_back(testing::MakeTestSnapshot());

  QElapsedTimer clock;
  clock.start();
  std::atomic<bool> done{false};
  std::thread worker([&] {
    for (int i = 0; i < kPosted; ++i) {
      bridge.OnSnapshot(posted[i]);
      bridge.OnLog("line " + std::to_string(i), false);
    }
    done = true;
  });
  ASSERT_TRUE(QTest::qWaitFor([&] { return done.load() && !received.empty() && received.back() == posted.back(); },
                              10'000));
  worker.join();
  const double elapsed_s = static_cast<double>(clock.elapsed()) / 1000.0;
  // Never more deliveries than the rate allows (one at once, then one per 1/30 s).
  EXPECT_LE(bridge.deliveries(), 1 + static_cast<int>(elapsed_s * kMaxDeliveriesPerSecond) + 1);
  EXPECT_LT(received.size(), static_cast<std::size_t>(kPosted));
  // Log lines are not coalesced: all of them arrive, in order (the queue holds 2000).
  ASSERT_TRUE(QTest::qWaitFor([&] { return lines.size() >= static_cast<std::size_t>(kPosted); }, 10'000));
  EXPECT_EQ(lines.front().text, "line 0");
  EXPECT_EQ(lines.back().text, QString("line %1").arg(kPosted - 1));
}

TEST(SnapshotBridgeTest, PhaseAndLinkReportsArriveOnTheGuiThread) {
  SnapshotBridge bridge;
  std::optional<host::HostPhase> phase;
  std::optional<host::LinkReport> link;
  Qt::HANDLE thread = nullptr;
  QObject::connect(&bridge, &SnapshotBridge::PhaseChanged, [&](host::HostPhase p) {
    phase = p;
    thread = QThread::currentThreadId();
  });
  QObject::connect(&bridge, &SnapshotBridge::LinkChanged, [&](const host::LinkReport& r) { link = r; });
  std::thread worker([&] {
    bridge.OnPhase(host::HostPhase::kConnecting);
    bridge.OnPhase(host::HostPhase::kConnected);
    host::LinkReport r;
    r.open = true;
    r.state = protocol::LinkState::kStale;
    r.stats.crc_errors = 3;
    bridge.OnLink(r);
  });
  worker.join();
  ASSERT_TRUE(QTest::qWaitFor([&] { return phase.has_value() && link.has_value(); }, 5'000));
  EXPECT_EQ(*phase, host::HostPhase::kConnected);  // the latest
  EXPECT_EQ(link->state, protocol::LinkState::kStale);
  EXPECT_EQ(link->stats.crc_errors, 3u);
  EXPECT_EQ(thread, QThread::currentThreadId());
}

}  // namespace
}  // namespace nxtmap::gui
