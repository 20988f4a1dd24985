#pragma once
// The sender's half of stop-and-wait ARQ, sans I/O (protocol/README.md, "Reliability"):
// one reliable frame in flight, resent with the same seq until its ack arrives (or, with
// max_tries set, until that many sends have each timed out; by default there is no limit and
// the Connection gives up only when the link is lost). The timeout of the k-th send is
// min(RTO x 2^(k-1), max_rto), RTO = clamp(3 x SRTT, min_rto, max_rto) (initial_rto until
// an RTT is measured); SRTT is smoothed by 1/8 from acks of frames sent once (Karn's rule).

#include <cstdint>
#include <optional>

#include "common/clock.h"

namespace nxtmap::protocol {

struct RetransmitOptions {
  Duration initial_rto = std::chrono::milliseconds(100);
  Duration min_rto = std::chrono::milliseconds(2);
  Duration max_rto = std::chrono::milliseconds(1000);
  int max_tries = 0;  // 0: no limit
};

class ReliableSender {
 public:
  explicit ReliableSender(RetransmitOptions options = {});

  // The first send of frame `seq` happened at `now`.
  void Start(std::uint8_t seq, TimePoint now);

  // An acknowledgement of `ack` arrived at `now`: true (and idle afterwards) if it
  // acknowledges the frame in flight.
  bool OnAck(std::uint8_t ack, TimePoint now);

  enum class Action { kWait, kRetransmit, kGiveUp };
  // What to do at `now`: wait, resend (then call OnRetransmitted), or give up (after
  // which the sender is idle).
  Action Check(TimePoint now);
  void OnRetransmitted(TimePoint now);
  // Resent before its timeout: the timeout starts again without backing off. After the
  // peer said it saw a damaged frame (`peer_saw_damage`: most likely this one), the ACK
  // that follows answers the resend, which is timed as a first send; after damage seen here
  // (perhaps its ACK) no RTT is sampled from it (Karn).
  void OnResentEarly(TimePoint now, bool peer_saw_damage);
  // The frame in flight needs no acknowledgement any more (its answer arrived, which says
  // it was received): idle, no RTT sample.
  void Abandon() { in_flight_ = false; }

  bool in_flight() const { return in_flight_; }
  std::uint8_t seq() const { return seq_; }
  int tries() const { return tries_; }
  TimePoint deadline() const { return deadline_; }
  TimePoint first_sent() const { return first_sent_; }
  Duration rto() const;  // the base timeout now (before backoff)
  std::optional<Duration> smoothed_rtt() const { return srtt_; }

 private:
  Duration TimeoutOfTry(int tries) const;

  RetransmitOptions options_;
  bool in_flight_ = false;
  std::uint8_t seq_ = 0;
  int tries_ = 0;
  bool resent_ = false;
  TimePoint first_sent_{};
  TimePoint deadline_{};
  std::optional<Duration> srtt_;
};

}  // namespace nxtmap::protocol
