#include "protocol/connection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <string>
#include <utility>

#include "common/duration_text.h"
#include "protocol/codec.h"
#include "protocol/duplicate_filter.h"
#include "protocol/error_text.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/reliable_sender.h"
#include "protocol/sequence_tracker.h"

namespace nxtmap::protocol {
namespace {


constexpr std::size_t kReadChunk = 256;
// How long a send waits at most between two calls of SendOptions::while_waiting.
constexpr Duration kWhileWaitingSlice = std::chrono::milliseconds(20);
// At most one DAMAGE_SEEN report this often: a burst of noise is one report, not dozens.
constexpr Duration kDamageReportSpacing = std::chrono::milliseconds(1);

RetransmitOptions ToRetransmitOptions(const ConnectionOptions& o) {
  return {o.initial_rto, o.min_rto, o.max_rto, o.max_tries};
}

}  // namespace

struct Connection::Impl {
  Impl(ByteStream& s, Clock& c, ConnectionOptions o)
      : stream(s),
        clock(c),
        options(o),
        start(c.Now()),
        sender(ToRetransmitOptions(o)),
        monitor(start, o.heartbeat_interval, o.stale_after, o.lost_after) {}

  // Writes one frame; every frame takes the next seq except retransmissions.
  Status WriteFrame(const FrameHeader& header, std::span<const std::uint8_t> payload) {
    std::array<std::uint8_t, kMaxEncodedFrameSize> bytes{};
    const std::size_t n = EncodeFrame(header, payload, bytes);
    const std::span<const std::uint8_t> frame(bytes.data(), n);
    const TimePoint now = clock.Now();
    if (tap) tap(FrameDirection::kOutgoing, now, frame);
    Status status = stream.WriteAll(frame, options.write_timeout);
    if (!status.ok()) return status;
    ++stats.frames_sent;
    monitor.OnSent(now);
    return Status::Ok();
  }

  // HELLO, ACK and ERROR go out in the framing of the peer's last version-independent
  // frame, so a peer of another major version can read its refusal (README "Handshake").
  FrameHeader NewHeader(MessageType type, std::uint8_t flags) {
    const std::uint8_t version =
        IsVersionIndependent(static_cast<std::uint8_t>(type)) ? peer_version : kProtocolMajor;
    return {version, static_cast<std::uint8_t>(type), next_seq++, 0, flags};
  }

  Status SendAck(std::uint8_t seq) {
    FrameHeader header = NewHeader(MessageType::kAck, kFlagHasAck);
    header.ack = seq;
    return WriteFrame(header, {});
  }

  Status MaybeHeartbeat() {
    const TimePoint now = clock.Now();
    if (!monitor.HeartbeatDue(now)) return Status::Ok();
    const auto uptime = std::chrono::duration_cast<std::chrono::milliseconds>(now - start);
    const std::vector<std::uint8_t> payload =
        Encode(Heartbeat{static_cast<std::uint32_t>(uptime.count())});
    return WriteFrame(NewHeader(MessageType::kHeartbeat, 0), payload);
  }

  // README "Reliability", order of handling: liveness, acks, loss accounting, the ack of
  // a reliable frame (duplicates included), then delivery of what is new.
  Status HandleFrame(const Frame& frame) {
    const TimePoint now = clock.Now();
    if (tap) {
      std::array<std::uint8_t, kMaxEncodedFrameSize> bytes{};
      const std::span<const std::uint8_t> stuffed = parser.last_stuffed();
      std::copy(stuffed.begin(), stuffed.end(), bytes.begin() + 1);
      tap(FrameDirection::kIncoming, now, {bytes.data(), stuffed.size() + 2});
    }
    ++stats.frames_received;
    monitor.OnValidFrame(now);
    const FrameHeader& h = frame.header;
    peer_version = h.version;
    if ((h.flags & kFlagDamageSeen) != 0 && sender.in_flight()) {
      resend_now = true;
      peer_saw_damage = true;
    }
    // A version-1 ACK acknowledges only a frame sent in version-1 framing (a refusal).
    if (h.has_ack() && (h.version != 1 || in_flight_version == 1)) sender.OnAck(h.ack, now);
    const SeqOrder order = tracker.Observe(h.seq);

    const std::optional<MessageType> type = ToMessageType(h.type);
    std::optional<Message> message;
    if (!type) {
      ++stats.unknown_types;
    } else if (Result<Message> decoded = Decode(*type, frame.payload()); decoded.ok()) {
      message = std::move(decoded).value();
    } else {
      ++stats.bad_payloads;
    }

    if (h.ack_requested()) {
      Status acked = SendAck(h.seq);
      if (!acked.ok()) return acked;
      if (!filter.ShouldDeliver(h.seq, h.retransmit(), order)) return Status::Ok();
    } else if (order == SeqOrder::kRepeat && h.retransmit()) {
      return Status::Ok();  // a best-effort frame sent twice: nothing new in it
    }
    if (!message || *type == MessageType::kAck) return Status::Ok();
    if (status_handler && IsStatusReport(*type)) {
      status_handler(*message);
    } else {
      inbox.push_back(std::move(*message));
    }
    return Status::Ok();
  }

  std::uint64_t Damaged() const {
    return parser.counters().crc_errors + parser.counters().framing_errors;
  }

  void SyncStats() {
    const FrameParserCounters& c = parser.counters();
    stats.crc_errors = c.crc_errors;
    stats.framing_errors = c.framing_errors;
    stats.overlong = c.overlong;
    stats.version_errors = c.version_errors;
    stats.seq_gaps = tracker.gaps();
    stats.duplicates = filter.duplicates();
    if (const auto srtt = sender.smoothed_rtt()) stats.smoothed_rtt_s = ToSeconds(*srtt);
  }

  // Reads what arrives within `wait` (at most one read) and handles every frame in it.
  // If the stream returns early with nothing, the clock is advanced by the rest of
  // `wait`, so a fake clock moves on as a real one would.
  Status Pump(Duration wait) {
    Status s = PumpOnce(wait);
    NoteState();
    return s;
  }

  Status PumpOnce(Duration wait) {
    wait = std::max(wait, Duration::zero());
    const TimePoint before = clock.Now();
    Result<std::size_t> n = stream.ReadSome(read_buffer, wait);
    if (!n.ok()) return n.error();
    if (*n == 0) {
      const Duration elapsed = clock.Now() - before;
      if (elapsed < wait) clock.SleepFor(wait - elapsed);
      return Status::Ok();
    }
    Status first_error;
    const std::uint64_t damaged_before = Damaged();
    parser.Feed({read_buffer.data(), *n});
    while (std::optional<Frame> frame = parser.Next()) {
      Status s = HandleFrame(*frame);
      if (!s.ok() && first_error.ok()) first_error = s;
    }
    if (Damaged() != damaged_before) {
      // It may have been the ACK of our frame in flight: resend it; and tell the peer, whose
      // frame it may have been (README "Flags", DAMAGE_SEEN).
      if (sender.in_flight()) resend_now = true;
      const TimePoint now = clock.Now();
      if (now - last_damage_report >= kDamageReportSpacing) {
        last_damage_report = now;
        const auto uptime = std::chrono::duration_cast<std::chrono::milliseconds>(now - start);
        const Status s = WriteFrame(NewHeader(MessageType::kHeartbeat, kFlagDamageSeen),
                                    Encode(Heartbeat{static_cast<std::uint32_t>(uptime.count())}));
        if (!s.ok() && first_error.ok()) first_error = s;
      }
    }
    SyncStats();
    return first_error;
  }

  // Until the next heartbeat is due or the link's state changes by silence, whichever is
  // first.
  Duration UntilHeartbeat() const {
    const TimePoint now = clock.Now();
    const TimePoint change = monitor.NextChange(now);
    const TimePoint next = state_handler && change < monitor.NextHeartbeat() ? change : monitor.NextHeartbeat();
    return next - now;
  }

  void NoteState() {
    if (!state_handler) return;
    const LinkState s = monitor.State(clock.Now());
    if (reported_state && *reported_state == s) return;
    reported_state = s;
    state_handler(s);
  }

  bool Answered(const SendOptions& o) const {
    if (!o.answered) return false;
    return std::any_of(inbox.begin(), inbox.end(), o.answered);
  }

  Status SendReliable(const Message& message, const SendOptions& o) {
    if (Status s = CheckEncodable(message); !s.ok()) return s;
    const MessageType type = TypeOf(message);
    const FrameHeader header = NewHeader(type, kFlagAckRequested);
    const std::vector<std::uint8_t> payload = PayloadFor(header, message);
    if (Status s = WriteFrame(header, payload); !s.ok()) return s;
    in_flight_version = header.version;
    resend_now = false;
    peer_saw_damage = false;
    sender.Start(header.seq, clock.Now());
    const auto give_up = [&](TimePoint now, const std::string& why) {
      sender.Abandon();
      return MakeError(ErrorCode::kTimeout,
                       std::string("no acknowledgement of ") + ToString(type) + " (seq " +
                           std::to_string(header.seq) + ") from " + stream.Describe() +
                           " after " + std::to_string(sender.tries()) + " tries in " +
                           MillisText(now - sender.first_sent()) + ": " + why);
    };
    for (;;) {
      if (!sender.in_flight()) return Status::Ok();
      if (Answered(o)) {
        sender.Abandon();
        return Status::Ok();
      }
      const TimePoint now = clock.Now();
      if (!o.deadline && monitor.State(now) == LinkState::kLost) {
        return give_up(now, "nothing heard for " + MillisText(options.lost_after) +
                                " (link lost)");
      }
      if (o.deadline && now >= *o.deadline) return give_up(now, "its time ran out");
      if (resend_now) {
        resend_now = false;
        FrameHeader again = header;
        again.flags |= kFlagRetransmit;
        if (Status s = WriteFrame(again, payload); !s.ok()) return s;
        ++stats.retransmits;
        sender.OnResentEarly(now, peer_saw_damage);
        peer_saw_damage = false;
      }
      switch (sender.Check(now)) {
        case ReliableSender::Action::kGiveUp:
          return give_up(now, "the most tries allowed");
        case ReliableSender::Action::kRetransmit: {
          FrameHeader again = header;
          again.flags |= kFlagRetransmit;
          if (Status s = WriteFrame(again, payload); !s.ok()) return s;
          ++stats.retransmits;
          sender.OnRetransmitted(now);
          break;
        }
        case ReliableSender::Action::kWait:
          break;
      }
      if (Status s = MaybeHeartbeat(); !s.ok()) return s;
      Duration wait = std::min(sender.deadline() - clock.Now(), UntilHeartbeat());
      if (o.deadline) wait = std::min(wait, *o.deadline - clock.Now());
      if (o.while_waiting) {
        wait = std::min<Duration>(wait, kWhileWaitingSlice);
        o.while_waiting();
      }
      if (Status s = Pump(wait); !s.ok()) return s;
    }
  }

  Status SendBestEffort(const Message& message) {
    if (Status s = CheckEncodable(message); !s.ok()) return s;
    const FrameHeader header = NewHeader(TypeOf(message), 0);
    return WriteFrame(header, PayloadFor(header, message));
  }

  // A refusal to a version-1 peer in the layout it can read (codec.h EncodeV1); else the
  // layout of the minor both sides know.
  std::vector<std::uint8_t> PayloadFor(const FrameHeader& header, const Message& message) const {
    return header.version == 1 ? EncodeV1(message) : Encode(message, encode_minor);
  }
  std::uint8_t encode_minor = kProtocolMinor;

  Result<std::optional<Message>> Receive(Duration timeout) {
    const TimePoint deadline = clock.Now() + timeout;
    for (;;) {
      if (!inbox.empty()) {
        Message m = std::move(inbox.front());
        inbox.pop_front();
        return std::optional<Message>(std::move(m));
      }
      if (Status s = MaybeHeartbeat(); !s.ok()) return s.error();
      const Duration wait = std::min(deadline - clock.Now(), UntilHeartbeat());
      if (Status s = Pump(wait); !s.ok()) return s.error();
      if (inbox.empty() && clock.Now() >= deadline) return std::optional<Message>();
    }
  }

  ByteStream& stream;
  Clock& clock;
  ConnectionOptions options;
  TimePoint start;
  FrameParser parser;
  SequenceTracker tracker;
  DuplicateFilter filter;
  ReliableSender sender;
  LinkMonitor monitor;
  std::uint8_t next_seq = 0;
  std::uint8_t peer_version = kProtocolMajor;
  std::uint8_t in_flight_version = kProtocolMajor;
  // A damaged frame came, or the peer said one did: resend the frame in flight now.
  bool resend_now = false;
  bool peer_saw_damage = false;
  TimePoint last_damage_report{};
  std::function<void(LinkState)> state_handler;
  std::optional<LinkState> reported_state;  // the last state told to state_handler
  std::deque<Message> inbox;
  LinkStats stats;
  FrameTap tap;
  std::function<void(const Message&)> status_handler;
  std::array<std::uint8_t, kReadChunk> read_buffer{};
};

LinkStats& operator+=(LinkStats& sum, const LinkStats& s) {
  sum.frames_sent += s.frames_sent;
  sum.frames_received += s.frames_received;
  sum.retransmits += s.retransmits;
  sum.crc_errors += s.crc_errors;
  sum.framing_errors += s.framing_errors;
  sum.overlong += s.overlong;
  sum.seq_gaps += s.seq_gaps;
  sum.duplicates += s.duplicates;
  sum.unknown_types += s.unknown_types;
  sum.version_errors += s.version_errors;
  sum.bad_payloads += s.bad_payloads;
  if (s.smoothed_rtt_s > 0.0) sum.smoothed_rtt_s = s.smoothed_rtt_s;
  return sum;
}

std::chrono::milliseconds InitialRtoAfter(const LinkStats& last, const ConnectionOptions& options) {
  if (!(last.smoothed_rtt_s > 0.0)) return options.initial_rto;
  const auto rto = std::chrono::milliseconds(
      static_cast<std::int64_t>(std::ceil(3.0 * last.smoothed_rtt_s * 1000.0)));
  return std::clamp(rto, options.min_rto, options.max_rto);
}

Connection::Connection(ByteStream& stream, Clock& clock, ConnectionOptions options)
    : impl_(std::make_unique<Impl>(stream, clock, options)) {}

Connection::~Connection() = default;

Status Connection::SendReliable(const Message& message, const SendOptions& options) {
  return impl_->SendReliable(message, options);
}

Status Connection::SendBestEffort(const Message& message) {
  return impl_->SendBestEffort(message);
}

Status Connection::Send(const Message& message) {
  return IsReliable(TypeOf(message)) ? SendReliable(message) : SendBestEffort(message);
}

Result<std::optional<Message>> Connection::Receive(Duration timeout) {
  return impl_->Receive(timeout);
}

Status Connection::Poll() {
  if (Status s = impl_->Pump(Duration::zero()); !s.ok()) return s;
  return impl_->MaybeHeartbeat();
}

LinkState Connection::state() const { return impl_->monitor.State(impl_->clock.Now()); }

const LinkStats& Connection::stats() const { return impl_->stats; }

void Connection::SetFrameTap(FrameTap tap) { impl_->tap = std::move(tap); }

void Connection::SetStateHandler(std::function<void(LinkState)> handler) {
  impl_->state_handler = std::move(handler);
  impl_->reported_state.reset();
  impl_->NoteState();
}

void Connection::SetStatusHandler(std::function<void(const Message&)> handler) {
  impl_->status_handler = std::move(handler);
}

TimePoint Connection::now() const { return impl_->clock.Now(); }

void Connection::set_peer_minor(std::uint8_t minor) {
  impl_->encode_minor = std::min(minor, kProtocolMinor);
}
std::uint8_t Connection::encode_minor() const { return impl_->encode_minor; }

}  // namespace nxtmap::protocol
