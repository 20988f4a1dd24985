#pragma once
// The receiver's half of stop-and-wait (protocol/README.md, "Reliability"): every reliable
// frame is acknowledged, but a retransmission of the reliable frame delivered last is not
// delivered again. A frame counts as that duplicate only if it has the same seq, carries
// IS_RETRANSMIT, and is not ahead of the newest frame seen (SeqOrder::kNew), so a new
// command whose seq happens to equal the last one after 256 frames is still delivered.

#include <cstdint>

#include "protocol/sequence_tracker.h"

namespace nxtmap::protocol {

class DuplicateFilter {
 public:
  // Whether to deliver the reliable frame `seq`; remembers it when delivered.
  bool ShouldDeliver(std::uint8_t seq, bool retransmit, SeqOrder order);

  std::uint64_t duplicates() const { return duplicates_; }

 private:
  bool have_last_ = false;
  std::uint8_t last_delivered_ = 0;
  std::uint64_t duplicates_ = 0;
};

}  // namespace nxtmap::protocol
