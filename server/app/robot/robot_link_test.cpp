#include "server/app/robot/robot_link.h"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/memory_stream.h"
#include "server/app/robot/testing/fake_robot_end.h"
#include "server/app/formats/session_log.h"

namespace nxtmap::app {
namespace {

using namespace std::chrono_literals;
using testing::AnswerEverything;
using testing::FakeRobotEnd;
using testing::Link;

// Robot ends over fresh in-memory links, one a connection: on the first `dropping` links
// the robot closes the link when a MOVE_TO arrives (mid-command); the others answer all.
struct DroppingRobots {
  explicit DroppingRobots(std::size_t dropping) : dropping_links(dropping) {}
  RobotLink::Opener Opener() {
    return [this](Duration) -> Result<std::unique_ptr<ByteStream>> {
      links.push_back(std::make_unique<Link>());
      ByteStream* robot_stream = links.back()->robot.get();
      const bool drops = links.size() <= dropping_links;
      ends.push_back(std::make_unique<FakeRobotEnd>(
          *robot_stream, [drops, robot_stream](protocol::Connection& c, const protocol::Message& m) {
            if (drops && std::holds_alternative<protocol::MoveTo>(m)) {
              robot_stream->Close();
              return false;
            }
            return AnswerEverything(c, m);
          }));
      return std::move(links.back()->server);
    };
  }
  std::size_t dropping_links;
  std::vector<std::unique_ptr<Link>> links;
  std::vector<std::unique_ptr<FakeRobotEnd>> ends;  // after links: the ends stop first
};

// The first link drops when the first MOVE_TO arrives; RobotLink opens a second one,
// handshakes and sends the MOVE_TO again, which the second robot end answers.
TEST(RobotLinkTest, ReconnectsAfterADropAndSendsTheCommandAgain) {
  SteadyClock clock;
  auto log = SessionLogWriter::Open(::testing::TempDir() + "/robot_link_test.log", clock);
  ASSERT_TRUE(log.ok());
  DroppingRobots robots(1);
  std::vector<std::string> info;
  RobotLinkOptions options;
  options.connect_timeout = 2s;
  options.reconnect_for = 5s;
  options.robot.move_timeout = 2s;
  Result<std::unique_ptr<RobotLink>> link =
      RobotLink::Connect(robots.Opener(), options, **log, clock, nullptr,
                         [&](const std::string& s) { info.push_back(s); });
  ASSERT_TRUE(link.ok()) << link.error().ToString();
  Result<RobotMoveResult> moved = (*link)->MoveTo({0.3, 0.0, 0.0});
  ASSERT_TRUE(moved.ok()) << moved.error().ToString();
  EXPECT_EQ(moved->outcome, MoveOutcome::kArrived);
  EXPECT_EQ((*link)->reconnects(), 1);
  EXPECT_EQ(robots.links.size(), 2u);
  ASSERT_FALSE(info.empty());
}

// A front end hears of the reconnect from the link itself: reopening with the time left,
// then up again.
TEST(RobotLinkTest, TellsItsChangesAsTheyHappen) {
  SteadyClock clock;
  auto log = SessionLogWriter::Open(::testing::TempDir() + "/robot_link_test3.log", clock);
  ASSERT_TRUE(log.ok());
  DroppingRobots robots(1);
  std::vector<LinkChange> changes;  // the reconnect's
  std::vector<protocol::LinkState> states;  // each connection's own
  RobotLinkOptions options;
  options.connect_timeout = 2s;
  options.reconnect_for = 5s;
  options.robot.move_timeout = 2s;
  options.on_change = [&](const LinkChange& c) {
    if (c.kind == LinkChange::Kind::kState) {
      states.push_back(c.state);
    } else {
      changes.push_back(c);
    }
  };
  Result<std::unique_ptr<RobotLink>> link =
      RobotLink::Connect(robots.Opener(), options, **log, clock, nullptr, {});
  ASSERT_TRUE(link.ok()) << link.error().ToString();
  EXPECT_TRUE(changes.empty());
  // The first connection told its own states: connecting, then connected by the handshake.
  ASSERT_EQ(states, (std::vector<protocol::LinkState>{protocol::LinkState::kConnecting,
                                                      protocol::LinkState::kConnected}));
  ASSERT_TRUE((*link)->MoveTo({0.3, 0.0, 0.0}).ok());
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].kind, LinkChange::Kind::kReconnecting);
  EXPECT_GT(changes[0].left, 4s);
  EXPECT_LE(changes[0].left, 5s);
  EXPECT_EQ(changes[1].kind, LinkChange::Kind::kReconnected);
  // The new connection told its own from connecting to connected.
  ASSERT_GE(states.size(), 4u);
  EXPECT_EQ(states[states.size() - 2], protocol::LinkState::kConnecting);
  EXPECT_EQ(states.back(), protocol::LinkState::kConnected);
}

TEST(RobotLinkTest, NoReconnectTimeMeansTheLinkIsLostForGood) {
  SteadyClock clock;
  auto log = SessionLogWriter::Open(::testing::TempDir() + "/robot_link_test2.log", clock);
  ASSERT_TRUE(log.ok());
  DroppingRobots robots(std::numeric_limits<std::size_t>::max());
  RobotLinkOptions options;
  options.connect_timeout = 2s;
  options.reconnect_for = Duration::zero();
  options.robot.move_timeout = 2s;
  Result<std::unique_ptr<RobotLink>> link =
      RobotLink::Connect(robots.Opener(), options, **log, clock, nullptr, {});
  ASSERT_TRUE(link.ok()) << link.error().ToString();
  Result<RobotMoveResult> moved = (*link)->MoveTo({0.3, 0.0, 0.0});
  ASSERT_FALSE(moved.ok());
  EXPECT_TRUE(moved.error().code == ErrorCode::kDisconnected ||
              moved.error().code == ErrorCode::kTimeout)
      << moved.error().ToString();
  EXPECT_EQ(robots.links.size(), 1u);
}

// The wheels' counts of the robot's TACHO_REPORTs: none before the first, then the latest,
// set aside as they come and never taken for a reply; a battery report leaves them.
TEST(RobotLinkTest, KeepsTheLatestTachoReport) {
  SteadyClock clock;
  auto log = SessionLogWriter::Open(::testing::TempDir() + "/robot_link_test4.log", clock);
  ASSERT_TRUE(log.ok());
  Link wire;
  int moves = 0;
  FakeRobotEnd end(*wire.robot, [&moves](protocol::Connection& c, const protocol::Message& m) {
    if (std::holds_alternative<protocol::MoveTo>(m)) {
      ++moves;
      // Before the reply, so it is in when MoveTo returns.
      (void)c.SendBestEffort(protocol::TachoReport{100 * moves, -98 * moves});
      (void)c.SendBestEffort(protocol::BatteryReport{7800});
    }
    return AnswerEverything(c, m);
  });
  RobotLinkOptions options;
  options.connect_timeout = 2s;
  options.robot.move_timeout = 2s;
  bool opened = false;
  Result<std::unique_ptr<RobotLink>> link = RobotLink::Connect(
      [&](Duration) -> Result<std::unique_ptr<ByteStream>> {
        if (opened) return MakeError(ErrorCode::kDisconnected, "one link only");
        opened = true;
        return std::move(wire.server);
      },
      options, **log, clock, nullptr, {});
  ASSERT_TRUE(link.ok()) << link.error().ToString();
  EXPECT_FALSE((*link)->tacho().has_value());
  ASSERT_TRUE((*link)->MoveTo({0.3, 0.0, 0.0}).ok());
  ASSERT_TRUE((*link)->tacho().has_value());
  EXPECT_EQ(*(*link)->tacho(), (protocol::TachoReport{100, -98}));
  Result<RobotMoveResult> moved = (*link)->MoveTo({0.5, 0.0, 0.0});
  ASSERT_TRUE(moved.ok()) << moved.error().ToString();
  EXPECT_EQ(moved->outcome, MoveOutcome::kArrived);
  EXPECT_EQ(*(*link)->tacho(), (protocol::TachoReport{200, -196}));
  EXPECT_EQ((*link)->battery_v(), 7.8);
}

}  // namespace
}  // namespace nxtmap::app
