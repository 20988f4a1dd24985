#pragma once
// The conformance suite's server side, one level above RawLink: numbers its commands as a
// 2.0 server does (protocol/README.md section 9.1: from 1, wrapping to 1), sends a command
// and waits for its acknowledgement, then for its reply, matched by command number, keeping
// what arrives meanwhile, and counts the acknowledgements of each of its frames. Errors say
// what was awaited and what came.
//
// Matching: a reply whose number is the one awaited answers; one with another non-zero
// number is ignored and counted (a late reply, as a server ignores it); one without a
// number (0) is taken as the answer, so that the other checks can still say something
// about a robot that does not number its replies, and noted in the audit that the
// "command-numbers" check reports.

#include <array>
#include <deque>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "protocol/messages.h"
#include "protocol/conformance/raw_link.h"

namespace nxtmap::conformance {

// A command as it went out: the frame's seq and the command's number.
struct SentCommand {
  std::uint8_t seq = 0;
  protocol::CommandId number = 0;
};

// Findings about the robot's command numbers (README section 9.1).
struct NumberAudit {
  int replies = 0;     // replies to numbered commands that were taken
  int unnumbered = 0;  // of those, without a number
  int ignored = 0;     // replies with another command's number, passed over
  std::string first_violation;
};

class Probe {
 public:
  // `reply_timeout` bounds each wait for an acknowledgement or a quick reply.
  Probe(RawLink& link, Duration reply_timeout);

  RawLink& link() { return link_; }
  Duration reply_timeout() const { return reply_timeout_; }

  // The number the next new command takes.
  protocol::CommandId TakeNumber();

  // Sends a reliable `command` and waits for its ACK (resending with IS_RETRANSMIT like a
  // server, up to 3 sends). A command without a number (0) gets the next one; one with a
  // number keeps it (a command sent again under its number). The replies awaited from now
  // on are those of this number.
  Result<SentCommand> Command(const protocol::Message& command);

  // Waits up to `timeout` for an ACK of our frame `seq` (counted by AcksOf).
  Status AwaitAck(std::uint8_t seq, Duration timeout);

  // The next message the robot delivered that is not an ACK, a HEARTBEAT, a status report
  // or a repeat of the last reliable frame, and answers the command awaited, within
  // `timeout` (kTimeout naming `awaited` otherwise).
  Result<protocol::Message> NextReply(Duration timeout, const std::string& awaited);
  // The same for replies to any of `numbers` (a STOP and the command it interrupted).
  Result<protocol::Message> NextReplyOf(std::initializer_list<protocol::CommandId> numbers,
                                        Duration timeout, const std::string& awaited);

  // NextReply that must be of type `type`; an ERROR or another type is an error naming it.
  Result<protocol::Message> Expect(protocol::MessageType type, Duration timeout);

  // Command, then Expect(reply).
  Result<protocol::Message> Ask(const protocol::Message& command, protocol::MessageType reply,
                                Duration timeout);

  // Reads (and acknowledges) everything for `duration`; returns every frame read. Replies
  // among them are also kept for NextReply.
  Result<std::vector<RawFrame>> Listen(Duration duration);

  // Forgets pending replies after reading for `duration` (between checks).
  void Drain(Duration duration);
  // Reads until nothing but ACKs and HEARTBEATs came for `quiet`, or `limit` passed, and
  // forgets the replies (after a failed check: a move it left running ends first).
  void DrainUntilQuiet(Duration quiet, Duration limit);

  // How many ACKs of our frame `seq` arrived since it was last sent with Send/Command.
  int AcksOf(std::uint8_t seq) const { return acks_[seq]; }
  // Starts counting the ACKs of `seq` from zero (before sending it by hand).
  void ResetAcks(std::uint8_t seq) { acks_[seq] = 0; }
  // Every valid ACK frame seen had an empty payload, no ACK_REQUESTED, and HAS_ACK.
  const std::string& ack_format_violation() const { return ack_violation_; }
  // The status reports (BATTERY_REPORT) the robot sent so far, in order.
  const std::vector<protocol::Message>& status_reports() const { return status_reports_; }
  const NumberAudit& number_audit() const { return numbers_; }
  // The number replies are awaited for (the last command's).
  protocol::CommandId awaited() const { return awaited_; }

 private:
  // Reads one frame into the inbox / ack counts; false on timeout.
  Result<bool> Pump(Duration timeout);
  void Note(const RawFrame& frame);

  RawLink& link_;
  Duration reply_timeout_;
  std::deque<protocol::Message> inbox_;
  std::vector<protocol::Message> status_reports_;
  std::array<int, 256> acks_{};
  std::string ack_violation_;
  protocol::CommandId next_number_ = 1;
  protocol::CommandId awaited_ = 0;
  NumberAudit numbers_;
};

// "POSE_REPORT #7", "ERROR #3 (busy: moving)" for messages in failure texts.
std::string Describe(const protocol::Message& message);
// "(0.250, 0.125, -45.0 deg)"
std::string Describe(const Pose2& pose);

}  // namespace nxtmap::conformance
