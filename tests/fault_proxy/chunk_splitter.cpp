#include "tests/fault_proxy/chunk_splitter.h"

#include <utility>

namespace nxtmap::fault_proxy {

void ChunkSplitter::Feed(std::span<const std::uint8_t> bytes,
                         std::vector<std::vector<std::uint8_t>>& chunks) {
  for (const std::uint8_t byte : bytes) {
    held_.push_back(byte);
    const bool closes = byte == kFrameDelimiter && has_body_;
    has_body_ = has_body_ || byte != kFrameDelimiter;
    if (closes || held_.size() == kMaxChunkBytes) {
      chunks.push_back(std::exchange(held_, {}));
      has_body_ = false;
    }
  }
}

std::optional<std::vector<std::uint8_t>> ChunkSplitter::Flush() {
  if (held_.empty()) return std::nullopt;
  has_body_ = false;
  return std::exchange(held_, {});
}

}  // namespace nxtmap::fault_proxy
