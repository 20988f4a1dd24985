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
  std::chrono::milliseconds initial_rto{300};  // first retransmission timeout
  std::chrono::milliseconds min_rto{150};      // RTO = clamp(3 x smoothed RTT, min, max)
  std::chrono::milliseconds max_rto{1000};
  int max_tries = 5;                           // sends of one reliable frame before giving up
  std::chrono::milliseconds heartbeat_interval{1000};  // sent when the link is idle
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

enum class FrameDirection { kIncoming, kOutgoing };

class Connection {
 public:
  Connection(ByteStream& stream, Clock& clock, ConnectionOptions options = {});
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Sends `message` reliably: waits for its acknowledgement, retransmitting with the same
  // sequence number, up to max_tries sends (kTimeout naming the message after that).
  // Messages that arrive meanwhile are queued for Receive.
  Status SendReliable(const Message& message);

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

  // Where status reports (IsStatusReport: BATTERY_REPORT) go as they arrive, instead of to
  // Receive: they answer no command, so a caller waiting for a reply never sees them.
  // Without a handler they are delivered to Receive like any message.
  void SetStatusHandler(std::function<void(const Message&)> handler);

  LinkState state() const;
  const LinkStats& stats() const;

  // Called with every encoded frame written or read (before COBS decoding, delimiters
  // included), for session logs.
  using FrameTap = std::function<void(FrameDirection, TimePoint, std::span<const std::uint8_t>)>;
  void SetFrameTap(FrameTap tap);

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

// The next delivered message that is not a heartbeat, before `deadline`; else a kTimeout
// error "no <awaited>" (or kCancelled, above).
Result<Message> NextReply(Connection& connection, TimePoint deadline, const std::string& awaited,
                          const std::atomic<bool>* cancel = nullptr);

// Sends `command` reliably and waits up to `timeout` for a reply of type `reply`.
// Heartbeats meanwhile are skipped; an ErrorMessage reply becomes a kDevice error naming
// its text; any other message is a kProtocol error naming what came instead.
Result<Message> Request(Connection& connection, const Message& command, MessageType reply,
                        Duration timeout, const std::atomic<bool>* cancel = nullptr);

// A whole sweep: sends `request`, gathers SweepReadings frames until `total` readings are
// in (in index order), or fails on timeout / error / inconsistent frames.
Result<std::vector<SonarReading>> RequestSweep(Connection& connection,
                                               const SweepRequest& request, Duration timeout,
                                               const std::atomic<bool>* cancel = nullptr);

// Robot side of a sweep: sends `readings` reliably as SweepReadings frames (SplitSweep).
Status SendSweep(Connection& connection, const std::vector<SonarReading>& readings);

// Server side of the handshake: sends Hello, returns the robot's HelloAck; a major-version
// mismatch is a kProtocol error naming both versions.
Result<HelloAck> Handshake(Connection& connection, const Hello& hello, Duration timeout);

// Robot side: waits for Hello; answers HelloAck when the major versions match, else sends
// ErrorMessage{kVersionMismatch} and returns a kProtocol error naming both versions.
Result<Hello> AcceptHandshake(Connection& connection, const HelloAck& ack, Duration timeout);

}  // namespace nxtmap::protocol
