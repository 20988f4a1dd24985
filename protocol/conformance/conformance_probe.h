#pragma once
// The conformance suite's server side, one level above RawLink: sends a command and waits
// for its acknowledgement, then for its reply, keeping what arrives meanwhile, and counts
// the acknowledgements of each of its frames. Errors say what was awaited and what came.

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "protocol/messages.h"
#include "protocol/conformance/raw_link.h"

namespace nxtmap::conformance {

class Probe {
 public:
  // `reply_timeout` bounds each wait for an acknowledgement or a quick reply.
  Probe(RawLink& link, Duration reply_timeout);

  RawLink& link() { return link_; }
  Duration reply_timeout() const { return reply_timeout_; }

  // Sends a reliable `command` and waits for its ACK (resending with IS_RETRANSMIT like a
  // server, up to 3 sends). Returns the seq it went with.
  Result<std::uint8_t> Command(const protocol::Message& command);

  // Waits up to `timeout` for an ACK of our frame `seq` (counted by AcksOf).
  Status AwaitAck(std::uint8_t seq, Duration timeout);

  // The next message the robot delivered that is not an ACK, a HEARTBEAT or a repeat of
  // the last reliable frame, within `timeout` (kTimeout naming `awaited` otherwise).
  Result<protocol::Message> NextReply(Duration timeout, const std::string& awaited);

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

  // How many ACKs of our frame `seq` arrived since it was last sent with Send/Command.
  int AcksOf(std::uint8_t seq) const { return acks_[seq]; }
  // Starts counting the ACKs of `seq` from zero (before sending it by hand).
  void ResetAcks(std::uint8_t seq) { acks_[seq] = 0; }
  // Every valid ACK frame seen had an empty payload, no ACK_REQUESTED, and HAS_ACK.
  const std::string& ack_format_violation() const { return ack_violation_; }
  // The status reports (BATTERY_REPORT) the robot sent so far, in order.
  const std::vector<protocol::Message>& status_reports() const { return status_reports_; }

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
};

// "POSE_REPORT", "ERROR (busy: moving)" for messages in failure texts.
std::string Describe(const protocol::Message& message);
// "(0.250, 0.125, -45.0 deg)"
std::string Describe(const Pose2& pose);

}  // namespace nxtmap::conformance
