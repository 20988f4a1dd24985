#pragma once
// Where a logged session left its robot, for a session continued from its log
// (replay_then_live_robot.h): the robot's odometry pose at the log's end, which the live
// robot is aligned to before it goes on, and in simulation an estimate of its true pose, where
// the continued session's simulated robot is placed.

#include <optional>
#include <vector>

#include "common/pose2.h"
#include "server/app/formats/session_log.h"
#include "server/app/robot/replay_robot.h"

namespace nxtmap::app {

struct LogEndPose {
  // The last odometry pose any reply of the log reported (a POSE_REPORT, also STOP's, a
  // MOVE_RESULT, a sweep's last reading): where the robot's own odometry stood at the end.
  std::optional<Pose2> odometry;
  // The truth of the last sweep note that has one, carried on by the odometry the log
  // reported after it (SET_POSE's re-synchronisations change the odometry's frame, not the
  // robot's place); none without a note with truth (a real robot).
  std::optional<Pose2> truth;
};

// `events` as ReplayRobot::events() gives them, `notes` as the log's sweep records (each
// with its line, which places it among the events).
LogEndPose FindLogEndPose(const std::vector<ReplayRobot::Event>& events, const std::vector<SweepNote>& notes);

}  // namespace nxtmap::app
