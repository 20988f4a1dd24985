#include "protocol/duplicate_filter.h"

namespace nxtmap::protocol {

bool DuplicateFilter::ShouldDeliver(std::uint8_t seq, bool retransmit, SeqOrder order) {
  if (have_last_ && seq == last_delivered_ && retransmit && order != SeqOrder::kNew) {
    ++duplicates_;
    return false;
  }
  have_last_ = true;
  last_delivered_ = seq;
  return true;
}

}  // namespace nxtmap::protocol
