#pragma once
// The Robot of a replayed session (nxtmap-replay): it answers the session's requests from
// the replies recorded in a session.log, in order, decoded by the same codec as in the live
// session (protocol/frame_parser.h, protocol/codec.h), so a session built with the logged
// config and seed makes the same requests, gets the same answers and builds the same maps
// bit for bit. Each request is checked against the command the live session sent next
// under a new command number; a difference means the replay diverged (another build or
// config) and is an error naming both and the log's line. Commands sent again under the
// same number (after a reconnect) are passed over, and the reply taken is the one the live
// session took: the first answer of that number (for a sweep, the first copy of each
// reading), so a log with reconnects, retransmissions and re-delivered replies replays
// exactly. A move or sweep the robot's watchdog ended is asked for again as the live
// ProtocolRobot did (AskAgainAfter*). A request whose reply never came in the live session
// (the link was lost, or the user stopped it: a STOP was sent first) fails here the same way.
//
// A continued session's log (session_log.h ContinueRecord) is replayed segment by segment:
// where the earlier session's records can answer no more (the conditions of AtEnd), the
// replay moves on to the records after the next continue record, as the continued session
// moved on to its live robot: the command numbers start again, the alignment SET_POSE it
// sent first is passed over (failing as it failed live), and the request is looked for
// there, its move or sweep attempts counted from the first again.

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
  // True once a request failed because the log has nothing more to answer with: no command
  // is left, the live session was stopped there (a STOP), or the command never got its reply
  // (the link was lost). A continued session goes on with a live robot from there
  // (replay_then_live_robot.h); a divergence or a logged refusal is no end.
  bool AtEnd() const { return at_end_; }

  struct Event {
    bool outgoing = false;  // server -> robot
    protocol::Message message;
    int line = 0;  // in session.log
  };
  // Every command and reply of the log, in order (link housekeeping and duplicates left out).
  const std::vector<Event>& events() const { return events_; }

 private:
  // The events of one session's link: the first segment, then one after every continue
  // record, with the alignment its continued session sent first (if any).
  struct Segment {
    std::size_t first = 0;  // in events_
    std::optional<Pose2> alignment;
  };
  ReplayRobot(std::vector<Event> events, std::vector<Segment> segments)
      : events_(std::move(events)), segments_(std::move(segments)) {}
  std::size_t SegmentEnd() const;
  // Moves on to the next segment, past its alignment; false when there is none (the log's
  // end: AtEnd from then on). An error is the alignment's, which the continued session met
  // instead of its request's answer.
  Result<bool> EnterNextSegment();
  // Finds the next command of a new number and checks it is `command`'s wire form (the
  // number aside). Returns the index of its event.
  Result<std::size_t> ExpectCommand(const protocol::Message& command);
  // The answers of the command at event `at`, up to the live session's next command.
  std::vector<protocol::Message> AnswersOf(std::size_t at) const;
  // What the live session met when the answers ran out: the log's end, or a STOP.
  Error NoReply(std::size_t at, const protocol::Message& command) const;
  // The one reply of a command (not a sweep), or the error the live session had.
  Result<protocol::Message> Exchange(const protocol::Message& command);

  std::vector<Event> events_;
  std::vector<Segment> segments_;  // never empty
  std::size_t segment_ = 0;        // the one cursor_ is in
  std::size_t cursor_ = 0;  // the next event to look at for a command
  protocol::CommandId last_number_ = 0;  // 0: none yet in this segment
  bool at_end_ = false;
};

}  // namespace nxtmap::app
