#pragma once
// A live link recorded into a session log, for the replay tests: a FakeRobotEnd answering on
// its own thread, the server's Connection tapped into `log` after a connect record, the
// handshake done, and a ProtocolRobot to send the session's requests.

#include <gtest/gtest.h>

#include <memory>

#include "protocol/connection.h"
#include "server/app/formats/session_log.h"
#include "server/app/robot/protocol_robot.h"
#include "server/app/robot/testing/fake_robot_end.h"

namespace nxtmap::app::testing {

class RecordedLink {
 public:
  RecordedLink(SessionLogWriter& log, FakeRobotEnd::Answer answer, ProtocolRobotOptions options = {})
      : robot_end_(*link_.robot, std::move(answer)), connection_(*link_.server, clock_) {
    connection_.SetFrameTap(log.Tap());
    log.WriteConnect("memory");
    EXPECT_TRUE(protocol::Handshake(connection_, protocol::Hello{}, 2s).ok());
    robot_ = std::make_unique<ProtocolRobot>(connection_, options);
  }

  ProtocolRobot& robot() { return *robot_; }

 private:
  SteadyClock clock_;
  Link link_;
  FakeRobotEnd robot_end_;
  protocol::Connection connection_;
  std::unique_ptr<ProtocolRobot> robot_;
};

// AnswerEverything, except that GET_POSE is never answered (a link lost at that command).
inline bool AnswerAllButGetPose(protocol::Connection& c, const protocol::Message& m) {
  if (std::holds_alternative<protocol::GetPose>(m)) return true;
  return AnswerEverything(c, m);
}

}  // namespace nxtmap::app::testing
