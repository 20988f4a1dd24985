#include "gui/link_label.h"

#include <gtest/gtest.h>

#include <QLabel>
#include <QTest>
#include <thread>

#include "gui/main_window.h"

namespace nxtmap::gui {
namespace {

host::LinkReport Connected() {
  host::LinkReport r;
  r.open = true;
  r.state = protocol::LinkState::kConnected;
  return r;
}

TEST(LinkLabelTest, SaysConnectingWhileTheHostOpensTheLink) {
  LinkLabel label;
  EXPECT_EQ(label.text(), "link: none");
  label.SetPhase(host::HostPhase::kConnecting);
  EXPECT_EQ(label.text(), "link: connecting");
  label.SetReport(Connected());
  EXPECT_EQ(label.text(), "link: connected");
  label.SetPhase(host::HostPhase::kIdle);
  label.SetReport({});
  EXPECT_EQ(label.text(), "link: none");
}

TEST(LinkLabelTest, CountsDownWhileALostLinkIsReopened) {
  LinkLabel label;
  label.SetPhase(host::HostPhase::kRunning);
  host::LinkReport r = Connected();
  r.state = protocol::LinkState::kLost;
  r.reconnecting = true;
  r.reconnect_left_s = 29.6;
  label.SetReport(r);
  EXPECT_EQ(label.text(), "link: reconnecting, 30 s left");
  EXPECT_TRUE(label.styleSheet().contains("red"));
  r.reconnect_left_s = 12.2;  // the link's next report, after an attempt
  label.SetReport(r);
  EXPECT_EQ(label.text(), "link: reconnecting, 13 s left");
  // Between reports the label counts down by itself (its own timer).
  EXPECT_LE(label.reconnect_seconds_left(), 13);
  label.SetReport(Connected());  // reconnected
  EXPECT_EQ(label.text(), "link: connected");
  EXPECT_EQ(label.reconnect_seconds_left(), 0);
}

TEST(LinkLabelTest, SaysLostWhenNoNewLinkCameAndStaleInBetween) {
  LinkLabel label;
  host::LinkReport r = Connected();
  r.state = protocol::LinkState::kStale;
  label.SetReport(r);
  EXPECT_EQ(label.text(), "link: stale");
  EXPECT_TRUE(label.styleSheet().contains("darkorange"));
  r.reconnecting = false;
  r.lost_for_good = true;
  label.SetReport(r);
  EXPECT_EQ(label.text(), "link: lost");
}

// The host's thread reports through the bridge; the status bar follows at once, not at the
// next read of the link.
TEST(LinkLabelTest, TheWindowShowsTheLinksOwnReportsAsTheyCome) {
  MainWindow window(app::RunOptions{});
  host::LinkReport r = Connected();
  r.state = protocol::LinkState::kLost;
  r.reconnecting = true;
  r.reconnect_left_s = 20.0;
  std::thread host_thread([&] { window.bridge().OnLink(r); });
  host_thread.join();
  auto* label = window.findChild<QLabel*>("status_link");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(QTest::qWaitFor([&] { return label->text().startsWith("link: reconnecting"); }, 5000))
      << label->text().toStdString();
}

}  // namespace
}  // namespace nxtmap::gui
