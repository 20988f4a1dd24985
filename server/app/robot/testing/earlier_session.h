#pragma once
// An earlier session's log for the continuing tests (replay_then_live_robot.h, replay_robot.h):
// SET_POSE(start), a sweep, a move to `target`; then, as asked, a GET_POSE whose reply never
// came (the link was lost at it) and the run's STOP after it.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "server/app/formats/session_log.h"
#include "server/app/robot/testing/recorded_link.h"
#include "server/session/robot.h"

namespace nxtmap::app::testing {

struct EarlierSession {
  Pose2 start{0.8, 0.8, 0.0};
  Pose2 target{0.5, 0.8, 0.0};
  bool lost_at_get_pose = true;
  bool stopped = false;  // the run's STOP after the lost GET_POSE
};

// Asks `robot` (a replay of the earlier session) the requests the earlier session answered:
// SET_POSE, the sweep and the move; each must succeed.
inline void AskAnsweredRequests(Robot& robot, const EarlierSession& e = {}) {
  EXPECT_TRUE(robot.SetPose(e.start).ok());
  EXPECT_TRUE(robot.Sweep({6, 0.26}).ok());
  EXPECT_TRUE(robot.MoveTo(e.target).ok());
}

inline SessionLog RecordEarlierSession(const std::string& path, const EarlierSession& e) {
  using namespace std::chrono_literals;
  SteadyClock clock;
  {
    auto log = SessionLogWriter::Open(path, clock);
    EXPECT_TRUE(log.ok());
    (*log)->WriteHeader({"test", "memory", "now"});
    (*log)->WriteConfig(1, "");
    ProtocolRobotOptions options;
    options.reply_timeout = 100ms;
    RecordedLink link(**log, AnswerAllButGetPose, options);
    AskAnsweredRequests(link.robot(), e);
    if (e.lost_at_get_pose) {
      EXPECT_FALSE(link.robot().GetPose().ok());
      if (e.stopped) {
        EXPECT_TRUE(link.robot().Stop().ok());
      }
    }
  }
  Result<SessionLog> log = ReadSessionLog(path);
  EXPECT_TRUE(log.ok());
  return log.ok() ? *log : SessionLog{};
}

// RecordEarlierSession into a temporary file `name`.log, read back; the file is removed.
inline SessionLog EarlierSessionLog(const std::string& name, const EarlierSession& e = {}) {
  const std::string path = ::testing::TempDir() + "/" + name + ".log";
  SessionLog log = RecordEarlierSession(path, e);
  std::filesystem::remove(path);
  return log;
}

}  // namespace nxtmap::app::testing
