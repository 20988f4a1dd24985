#include "protocol/sequence_tracker.h"

namespace nxtmap::protocol {

SeqOrder SequenceTracker::Observe(std::uint8_t seq) {
  if (!started_) {
    started_ = true;
    newest_ = seq;
    return SeqOrder::kNew;
  }
  const auto step = static_cast<std::int8_t>(static_cast<std::uint8_t>(seq - newest_));
  if (step == 0) return SeqOrder::kRepeat;
  if (step < 0) return SeqOrder::kOld;
  gaps_ += static_cast<std::uint64_t>(step - 1);
  newest_ = seq;
  return SeqOrder::kNew;
}

}  // namespace nxtmap::protocol
