#include "protocol/reliable_sender.h"

#include <algorithm>

namespace nxtmap::protocol {

ReliableSender::ReliableSender(RetransmitOptions options) : options_(options) {}

Duration ReliableSender::rto() const {
  if (!srtt_) return std::clamp(options_.initial_rto, options_.min_rto, options_.max_rto);
  return std::clamp(3 * *srtt_, options_.min_rto, options_.max_rto);
}

Duration ReliableSender::TimeoutOfTry(int tries) const {
  Duration timeout = rto();
  for (int k = 1; k < tries && timeout < options_.max_rto; ++k) timeout *= 2;
  return std::min(timeout, options_.max_rto);
}

void ReliableSender::Start(std::uint8_t seq, TimePoint now) {
  in_flight_ = true;
  seq_ = seq;
  tries_ = 1;
  resent_ = false;
  first_sent_ = now;
  deadline_ = now + TimeoutOfTry(tries_);
}

bool ReliableSender::OnAck(std::uint8_t ack, TimePoint now) {
  if (!in_flight_ || ack != seq_) return false;
  in_flight_ = false;
  if (tries_ == 1 && !resent_) {  // Karn: an ack of a resent frame says nothing about the RTT
    const Duration sample = now - first_sent_;
    srtt_ = srtt_ ? (7 * *srtt_ + sample) / 8 : sample;
  }
  return true;
}

ReliableSender::Action ReliableSender::Check(TimePoint now) {
  if (!in_flight_ || now < deadline_) return Action::kWait;
  if (options_.max_tries > 0 && tries_ >= options_.max_tries) {
    in_flight_ = false;
    return Action::kGiveUp;
  }
  return Action::kRetransmit;
}

void ReliableSender::OnResentEarly(TimePoint now, bool peer_saw_damage) {
  if (peer_saw_damage && tries_ == 1 && !resent_) {
    first_sent_ = now;  // the copy the peer will acknowledge
  } else {
    resent_ = true;
  }
  deadline_ = now + TimeoutOfTry(tries_);
}

void ReliableSender::OnRetransmitted(TimePoint now) {
  ++tries_;
  deadline_ = now + TimeoutOfTry(tries_);
}

}  // namespace nxtmap::protocol
