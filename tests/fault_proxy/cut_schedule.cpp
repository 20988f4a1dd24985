#include "tests/fault_proxy/cut_schedule.h"

#include <string>
#include <utility>

namespace nxtmap::fault_proxy {

Status ValidateCuts(std::span<const std::uint64_t> cuts) {
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    if (cuts[i] == 0) return InvalidArgument("cut counts must be > 0, got 0");
    if (i > 0 && cuts[i] <= cuts[i - 1]) {
      return InvalidArgument("cut counts must increase, got " + std::to_string(cuts[i]) +
                             " after " + std::to_string(cuts[i - 1]));
    }
  }
  return Status::Ok();
}

CutSchedule::CutSchedule(std::vector<std::uint64_t> cuts) : cuts_(std::move(cuts)) {
  NXTMAP_CHECK(ValidateCuts(cuts_).ok(), "cut counts not positive and increasing");
}

bool CutSchedule::CountChunk() {
  ++chunks_;
  if (next_ < cuts_.size() && chunks_ == cuts_[next_]) {
    ++next_;
    return true;
  }
  return false;
}

}  // namespace nxtmap::fault_proxy
