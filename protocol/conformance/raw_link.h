#pragma once
// The server's end of the nxtmap link at the frame level, for the conformance suite: it
// builds frames itself (any seq, flags, version byte, payload; garbage and corrupted frames
// too) with the protocol library's encoder, parses the robot's with its FrameParser, and
// audits the robot's sequence numbers (protocol/README.md sections 1 to 5). Unlike
// Connection it hides nothing: every frame read is returned, acknowledgements included.

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/byte_stream.h"
#include "common/clock.h"
#include "common/result.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/messages.h"

namespace nxtmap::conformance {

// One valid frame from the robot.
struct RawFrame {
  TimePoint at;
  protocol::FrameHeader header;
  std::vector<std::uint8_t> payload;
  // The decoded message; nullopt for an unknown type or a payload that does not decode.
  std::optional<protocol::Message> message;
  // A retransmission of the reliable frame received last (same seq, IS_RETRANSMIT).
  bool repeat = false;
};

// Findings of the audit of the robot's sequence numbers.
struct SeqAudit {
  int frames = 0;
  int violations = 0;
  std::string first_violation;  // what the first violation was
};

class RawLink {
 public:
  // `stream` and `clock` must outlive the link.
  RawLink(ByteStream& stream, Clock& clock);

  // The seq the next new frame takes.
  std::uint8_t next_seq() const { return next_seq_; }

  // Writes `bytes` as they are (garbage, hand-made frames).
  Status SendBytes(std::span<const std::uint8_t> bytes);
  // Writes one frame with exactly this header.
  Status SendFrame(const protocol::FrameHeader& header, std::span<const std::uint8_t> payload);
  // Sends `message` as a new frame (reliable when IsReliable) and returns its seq.
  Result<std::uint8_t> Send(const protocol::Message& message);
  // Sends `message` again with the same `seq` and IS_RETRANSMIT.
  Status Resend(const protocol::Message& message, std::uint8_t seq);
  // Acknowledges the robot's frame `seq` in the framing of `version` (README section 7.2:
  // a version-1 frame is acknowledged by a version-1 ACK).
  Status SendAck(std::uint8_t seq, std::uint8_t version = protocol::kProtocolMajor);
  // Takes a new seq without sending (so a dropped frame's seq is not reused).
  std::uint8_t TakeSeq() { return next_seq_++; }

  // The next valid frame within `timeout`, nullopt when none came. With auto_ack, every
  // reliable frame read is acknowledged at once (as a server must), in its own framing.
  Result<std::optional<RawFrame>> Read(Duration timeout);

  void set_auto_ack(bool on) { auto_ack_ = on; }
  // While on (the default), Read sends a HEARTBEAT when nothing was sent for
  // kHeartbeatInterval, as a server's link does; off to play a silent server.
  void set_heartbeats(bool on) { heartbeats_ = on; }
  static constexpr Duration kHeartbeatInterval = std::chrono::milliseconds(250);
  const SeqAudit& audit() const { return audit_; }
  const protocol::FrameParserCounters& parser_counters() const { return parser_.counters(); }
  Clock& clock() { return clock_; }
  std::string Describe() const { return stream_.Describe(); }

 private:
  void Audit(const protocol::FrameHeader& header);

  ByteStream& stream_;
  Clock& clock_;
  protocol::FrameParser parser_;
  std::deque<RawFrame> ready_;
  std::array<std::uint8_t, 256> buffer_{};
  std::uint8_t next_seq_ = 0;
  bool auto_ack_ = true;
  bool heartbeats_ = true;
  TimePoint start_;
  TimePoint last_sent_;
  bool have_seq_ = false;
  std::uint8_t newest_seq_ = 0;
  bool have_reliable_ = false;
  std::uint8_t last_reliable_seq_ = 0;
  SeqAudit audit_;
};

}  // namespace nxtmap::conformance
