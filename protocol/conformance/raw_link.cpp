#include "protocol/conformance/raw_link.h"

#include <chrono>

#include "protocol/codec.h"

namespace nxtmap::conformance {
namespace {

using protocol::FrameHeader;

constexpr Duration kWriteTimeout = std::chrono::seconds(1);

}  // namespace

RawLink::RawLink(ByteStream& stream, Clock& clock)
    : stream_(stream), clock_(clock), start_(clock.Now()), last_sent_(start_) {}

Status RawLink::SendBytes(std::span<const std::uint8_t> bytes) {
  last_sent_ = clock_.Now();
  return stream_.WriteAll(bytes, kWriteTimeout);
}

Status RawLink::SendFrame(const FrameHeader& header, std::span<const std::uint8_t> payload) {
  const std::vector<std::uint8_t> frame = protocol::EncodeFrame(header, payload);
  return SendBytes(frame);
}

Result<std::uint8_t> RawLink::Send(const protocol::Message& message) {
  const protocol::MessageType type = protocol::TypeOf(message);
  const FrameHeader header{
      protocol::kProtocolMajor, static_cast<std::uint8_t>(type), TakeSeq(), 0,
      protocol::IsReliable(type) ? protocol::kFlagAckRequested : std::uint8_t{0}};
  if (Status s = SendFrame(header, protocol::Encode(message)); !s) return s.error();
  return header.seq;
}

Status RawLink::Resend(const protocol::Message& message, std::uint8_t seq) {
  const protocol::MessageType type = protocol::TypeOf(message);
  const FrameHeader header{protocol::kProtocolMajor, static_cast<std::uint8_t>(type), seq, 0,
                           protocol::kFlagAckRequested | protocol::kFlagRetransmit};
  return SendFrame(header, protocol::Encode(message));
}

Status RawLink::SendAck(std::uint8_t seq, std::uint8_t version) {
  const FrameHeader header{version, static_cast<std::uint8_t>(protocol::MessageType::kAck),
                           TakeSeq(), seq, protocol::kFlagHasAck};
  return SendFrame(header, {});
}

// README section 4: every new frame takes the next seq; only a retransmission reuses one.
void RawLink::Audit(const FrameHeader& h) {
  ++audit_.frames;
  auto violation = [&](const std::string& what) {
    if (audit_.violations++ == 0) audit_.first_violation = what;
  };
  if (!have_seq_) {
    if (h.seq != 0 && !h.retransmit()) {
      violation("the robot's first frame had seq " + std::to_string(h.seq) + ", not 0");
    }
  } else {
    const auto step = static_cast<std::int8_t>(static_cast<std::uint8_t>(h.seq - newest_seq_));
    if (h.retransmit()) {
      if (!(have_reliable_ && h.seq == last_reliable_seq_) && step > 0) {
        violation("a retransmission (seq " + std::to_string(h.seq) + ") of a frame never sent");
      }
    } else if (step != 1) {
      violation("a new frame with seq " + std::to_string(h.seq) + " after seq " +
                std::to_string(newest_seq_) + " (expected " +
                std::to_string(static_cast<std::uint8_t>(newest_seq_ + 1)) + ")");
    }
    if (step <= 0) return;
  }
  have_seq_ = true;
  newest_seq_ = h.seq;
}

Result<std::optional<RawFrame>> RawLink::Read(Duration timeout) {
  const TimePoint deadline = clock_.Now() + timeout;
  for (;;) {
    if (!ready_.empty()) {
      RawFrame frame = std::move(ready_.front());
      ready_.pop_front();
      return std::optional<RawFrame>(std::move(frame));
    }
    Duration wait = std::max(Duration::zero(), deadline - clock_.Now());
    if (heartbeats_) {
      const TimePoint due = last_sent_ + kHeartbeatInterval;
      if (clock_.Now() >= due) {
        const auto uptime =
            std::chrono::duration_cast<std::chrono::milliseconds>(clock_.Now() - start_);
        Result<std::uint8_t> sent =
            Send(protocol::Heartbeat{static_cast<std::uint32_t>(uptime.count())});
        if (!sent) return sent.error();
        continue;
      }
      wait = std::min(wait, due - clock_.Now());
    }
    Result<std::size_t> n = stream_.ReadSome(buffer_, wait);
    if (!n) return n.error();
    if (*n == 0) {
      if (clock_.Now() >= deadline) return std::optional<RawFrame>();
      continue;
    }
    parser_.Feed({buffer_.data(), *n});
    while (std::optional<protocol::Frame> frame = parser_.Next()) {
      RawFrame raw;
      raw.at = clock_.Now();
      raw.header = frame->header;
      raw.payload.assign(frame->payload().begin(), frame->payload().end());
      if (std::optional<protocol::MessageType> type = protocol::ToMessageType(frame->header.type)) {
        if (Result<protocol::Message> m = protocol::Decode(*type, frame->payload())) {
          raw.message = std::move(m).value();
        }
      }
      Audit(raw.header);
      if (raw.header.ack_requested()) {
        raw.repeat =
            raw.header.retransmit() && have_reliable_ && raw.header.seq == last_reliable_seq_;
        have_reliable_ = true;
        last_reliable_seq_ = raw.header.seq;
        if (auto_ack_) {
          if (Status s = SendAck(raw.header.seq, raw.header.version); !s) return s.error();
        }
      }
      ready_.push_back(std::move(raw));
    }
  }
}

}  // namespace nxtmap::conformance
