#include "robot-client/virtual_nxt/loopback_brick_stream.h"

#include <algorithm>

namespace nxtmap::nxt {

Result<std::size_t> LoopbackBrickStream::ReadSome(std::span<std::uint8_t> out, Duration) {
  const std::size_t n = std::min(out.size(), replies_.size());
  std::copy_n(replies_.begin(), n, out.begin());
  replies_.erase(replies_.begin(), replies_.begin() + static_cast<std::ptrdiff_t>(n));
  return n;
}

Status LoopbackBrickStream::WriteAll(std::span<const std::uint8_t> bytes, Duration) {
  parser_.Feed(bytes);
  while (auto telegram = parser_.Next()) {
    if (telegram->size() >= 2) ++by_opcode_[(*telegram)[1]];
    ++total_;
    if (auto reply = brick_.Handle(*telegram)) {
      const std::vector<std::uint8_t> frame = FrameBluetooth(*reply);
      replies_.insert(replies_.end(), frame.begin(), frame.end());
    }
  }
  return Status::Ok();
}

}  // namespace nxtmap::nxt
