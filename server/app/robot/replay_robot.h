#pragma once
// The Robot of a replayed session (nxtmap-replay): it answers the session's requests from
// the replies recorded in a session.log, in order, decoded by the same codec as in the live
// session (protocol/frame_parser.h, protocol/codec.h), so a session built with the logged
// config and seed makes the same requests, gets the same answers and builds the same maps
// bit for bit. Each request is checked against the command the live session sent next; a
// difference means the replay diverged (another build or config) and is an error naming
// both. A request whose reply never came in the live session (the link was lost, or the
// user stopped it: a STOP was sent first) fails here the same way.

#include <optional>
#include <string>
#include <vector>

#include "protocol/messages.h"
#include "server/app/formats/session_log.h"
#include "server/session/robot.h"

namespace nxtmap::app {

class ReplayRobot final : public Robot {
 public:
  // Decodes every frame of `log`; a frame that does not decode is an error naming it.
  static Result<ReplayRobot> FromLog(const SessionLog& log);

  Result<RobotMoveResult> MoveTo(const Pose2& target) override;
  Result<Pose2> GetPose() override;
  Status SetPose(const Pose2& pose) override;
  Result<std::vector<SonarReading>> Sweep(const SweepSpec& spec) override;

  // Commands of the log the replay has not asked for yet (0 at the end of a faithful replay,
  // not counting a final STOP).
  int RemainingCommands() const;
  // The commands a session step sends, which RemainingCommands counts: every command but
  // STOP (the run's end sends that, not a step).
  static bool IsSessionStep(protocol::MessageType type);

  struct Event {
    bool outgoing = false;  // server -> robot
    protocol::Message message;
    std::size_t frame_index = 0;  // in the log's frames
    int connection = 0;           // the link it went over (session_log.h "connect")
  };

 private:
  explicit ReplayRobot(std::vector<Event> events) : events_(std::move(events)) {}
  // Finds the next outgoing command and checks it is `command`'s wire form.
  Status ExpectCommand(const protocol::Message& command);
  // The next reply before the next command; kTimeout / kCancelled as the live session saw.
  Result<protocol::Message> NextReply(const protocol::Message& command);

  std::vector<Event> events_;
  std::size_t cursor_ = 0;
  // The command being answered, and the link it was last sent over: the live server sends
  // a command again after a reconnect (robot_link.h), which the replay passes over.
  std::optional<protocol::Message> command_;
  int command_connection_ = 0;
};

}  // namespace nxtmap::app
