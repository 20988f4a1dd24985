#pragma once
// One end of the nxtmap link over a ByteStream: framing, acknowledgement, retransmission,
// duplicate suppression, heartbeats and link statistics (protocol/README.md, "Reliability").
// Used by the server, the robot client and the conformance tool alike. Blocking calls
// never wait longer than their timeout. Not thread-safe: one thread owns a Connection.
// Waiting is done in ByteStream::ReadSome; when a read returns nothing sooner than asked,
// the Connection sleeps the rest on its Clock, so with a FakeClock and a stream whose
// reads return at once, time advances without real waiting (see connection_test.cpp).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/byte_stream.h"
#include "common/clock.h"
#include "common/result.h"
#include "protocol/link_monitor.h"
#include "protocol/messages.h"

namespace nxtmap::protocol {

struct ConnectionOptions {
  std::chrono::milliseconds initial_rto{100};  // first retransmission timeout, before an RTT
  std::chrono::milliseconds min_rto{2};        // RTO = clamp(3 x smoothed RTT, min, max)
  std::chrono::milliseconds max_rto{1000};
  // Sends of one reliable frame before giving up; 0 (the default): no limit, a frame is
  // given up only when the link is lost (nothing valid from the peer for lost_after) or its
  // deadline passes (README "Reliability").
  int max_tries = 0;
  // Sent when the link is idle, four times within the robot's 1 s watchdog, so that three
  // heartbeats in a row can be lost without the robot stopping.
  std::chrono::milliseconds heartbeat_interval{250};
  std::chrono::milliseconds stale_after{2000};  // no valid frame for this long: stale
  std::chrono::milliseconds lost_after{5000};   // ...and for this long: lost
  std::chrono::milliseconds write_timeout{1000};  // for each frame written
};

// LinkState {kConnecting, kConnected, kStale, kLost} and its ToString are in
// protocol/link_monitor.h.

struct LinkStats {
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_received = 0;  // valid frames
  std::uint64_t retransmits = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t framing_errors = 0;
  std::uint64_t overlong = 0;
  std::uint64_t seq_gaps = 0;         // frames the peer sent that never arrived
  std::uint64_t duplicates = 0;       // retransmitted frames received again (not delivered)
  std::uint64_t unknown_types = 0;
  std::uint64_t version_errors = 0;
  std::uint64_t bad_payloads = 0;     // valid frames whose payload did not decode
  double smoothed_rtt_s = 0.0;        // 0 until measured
};

// The first timeout for a new connection to the same peer (a reconnect): three times the
// last connection's smoothed RTT, within the RTO's bounds, so that the first frames lost on
// the new link are not waited for the 300 ms a stranger gets; the default without an RTT.
std::chrono::milliseconds InitialRtoAfter(const LinkStats& last, const ConnectionOptions& options);

// The counters of two connections summed (a session's reconnects); the smoothed RTT is
// `more`'s when it has one.
LinkStats& operator+=(LinkStats& sum, const LinkStats& more);

enum class FrameDirection { kIncoming, kOutgoing };

// How one reliable send ends besides its acknowledgement.
struct SendOptions {
  // Given up at this time (kTimeout), however alive the link (a handshake retried over a
  // very noisy link); none: given up when the link is lost.
  std::optional<TimePoint> deadline;
  // A delivered message for which this returns true acknowledges the frame implicitly: the
  // peer answered it, so it was received (its ACK may have been lost). The message stays
  // queued for Receive.
  std::function<bool(const Message&)> answered;
  // Called once each time the send waits (between reads), for a caller that must keep
  // other work going while a send is retried (the robot's motion). It must not send.
  std::function<void()> while_waiting;
};

class Connection {
 public:
  Connection(ByteStream& stream, Clock& clock, ConnectionOptions options = {});
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Sends `message` reliably: waits for its acknowledgement (or an answer, `options`),
  // retransmitting with the same sequence number, until the link is lost, the deadline
  // passes or max_tries sends went unanswered (a kTimeout error naming the message).
  // Messages that arrive meanwhile are queued for Receive.
  Status SendReliable(const Message& message, const SendOptions& options = {});

  // Sends once; no acknowledgement is expected.
  Status SendBestEffort(const Message& message);

  // Sends reliably when IsReliable(TypeOf(message)), else best-effort.
  Status Send(const Message& message);

  // The next delivered message (acks, duplicates and heartbeats are handled inside;
  // heartbeats are delivered too, so a caller can see them). nullopt when `timeout`
  // passes with nothing. Sends heartbeats when due while waiting.
  Result<std::optional<Message>> Receive(Duration timeout);

  // Processes whatever input is ready without waiting; sends a heartbeat if due.
  Status Poll();

  // Where status reports (IsStatusReport: BATTERY_REPORT, TACHO_REPORT) go as they arrive,
  // instead of to Receive: they answer no command, so a caller waiting for a reply never
  // sees them. Without a handler they are delivered to Receive like any message.
  void SetStatusHandler(std::function<void(const Message&)> handler);

  LinkState state() const;
  const LinkStats& stats() const;

  // Called with the link's state each time it changes (connecting, connected, stale, lost:
  // link_monitor.h), as Receive, Poll and the sends notice it; a wait ends at the moment a
  // silence makes the link stale or lost, so the change is told when it happens, not at the
  // caller's next look. SetStateHandler itself calls it at once with the state now. It runs
  // inside the Connection's own calls (a Receive, a send), so it must not call back into
  // the Connection.
  void SetStateHandler(std::function<void(LinkState)> handler);

  // Called with every encoded frame written or read (before COBS decoding, delimiters
  // included), for session logs.
  using FrameTap = std::function<void(FrameDirection, TimePoint, std::span<const std::uint8_t>)>;
  void SetFrameTap(FrameTap tap);

  // The minor version frames are encoded for (codec.h Encode): this side's until the
  // handshake sets the lower of the two sides' (README "Growth").
  void set_peer_minor(std::uint8_t minor);
  std::uint8_t encode_minor() const;

  // The connection's clock's time (for callers that keep deadlines across calls).
  TimePoint now() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Request, RequestSweep and NextReply take an optional `cancel` flag (null: none; it must
// outlive the call). While one is given, the wait is cut into kCancelPollInterval slices
// and the flag is looked at before each: once it is raised, the call ends at once with a
// kCancelled error "stopped on request while waiting for <what was awaited>" (a Ctrl-C
// need not wait for a whole move or sweep). The command itself is sent, and its
// acknowledgement awaited, either way: the caller stops the robot next.
inline constexpr Duration kCancelPollInterval = std::chrono::milliseconds(50);

// The next delivered message that is not a heartbeat or a status report (and that `accept`
// takes, if given: others are dropped), before `deadline`; else a kTimeout error
// "no <awaited>" (or kCancelled, above).
Result<Message> NextReply(Connection& connection, TimePoint deadline, const std::string& awaited,
                          const std::atomic<bool>* cancel = nullptr,
                          const std::function<bool(const Message&)>& accept = nullptr);

// Sends `command` (its command number set by the caller) reliably and waits up to
// `timeout` for its reply of type `reply`. Its answer acknowledges it too, should every
// ACK be lost. Heartbeats and answers to other command numbers (late replies of earlier
// commands) are skipped; an ErrorMessage reply becomes a kDevice error naming its text;
// a reply of another type is a kProtocol error naming what came instead.
Result<Message> Request(Connection& connection, const Message& command, MessageType reply,
                        Duration timeout, const std::atomic<bool>* cancel = nullptr);

// A whole sweep: sends `request`, gathers the SweepReadings frames of its command number
// until `total` readings are in (in index order), or fails on timeout / error /
// inconsistent frames. `total` is request.count for a whole sweep; an interrupted sweep (a
// STOP, the robot's watchdog) returns fewer readings. Frames sent twice count once.
Result<std::vector<SonarReading>> RequestSweep(Connection& connection,
                                               const SweepRequest& request, Duration timeout,
                                               const std::atomic<bool>* cancel = nullptr);

// Robot side of a sweep: sends `readings` reliably as SweepReadings frames (SplitSweep),
// answering the SWEEP_REQUEST numbered `command`.
Status SendSweep(Connection& connection, const std::vector<SonarReading>& readings,
                 CommandId command = 0);

// Server side of the handshake: sends Hello, resent until `timeout` runs out however
// noisy the link, and returns the robot's HelloAck; a major-version mismatch, a refusal
// (ERROR) or a HelloAck of another session is an error naming both sides.
Result<HelloAck> Handshake(Connection& connection, const Hello& hello, Duration timeout);

// The robot's answer to a Hello of its own major version: a HelloAck, or an ErrorMessage
// refusing it (busy with another server, a wrong token).
using HelloAnswer = std::function<Message(const Hello&)>;

// Robot side: waits up to `timeout` for Hello and sends `answer`'s reply. A Hello of
// another major version is refused with ErrorMessage{kVersionMismatch} in that version's
// framing (a kProtocol error naming both versions); a refusal by `answer` is a kDevice
// error naming it. Anything else before the Hello is ignored.
Result<Hello> AcceptHandshake(Connection& connection, const HelloAnswer& answer,
                              Duration timeout);
// The same, answering every Hello with `ack` (its session id set to the Hello's).
Result<Hello> AcceptHandshake(Connection& connection, const HelloAck& ack, Duration timeout);

}  // namespace nxtmap::protocol
