#pragma once
// When the proxy cuts a link: after given numbers of chunks forwarded client->upstream,
// counted over the proxy's whole life (all its connections), as a radio link drops after
// so many frames whichever connection carries them.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/result.h"

namespace nxtmap::fault_proxy {

// Refuses cut counts that are not positive and strictly increasing, naming the first bad one.
Status ValidateCuts(std::span<const std::uint64_t> cuts);

class CutSchedule {
 public:
  // `cuts` must pass ValidateCuts (checked).
  explicit CutSchedule(std::vector<std::uint64_t> cuts);

  // Counts one chunk forwarded client->upstream; true when the count has reached the next
  // cut, which is then done.
  bool CountChunk();

  std::uint64_t chunks() const { return chunks_; }
  std::size_t cuts_done() const { return next_; }

 private:
  std::vector<std::uint64_t> cuts_;
  std::size_t next_ = 0;
  std::uint64_t chunks_ = 0;
};

}  // namespace nxtmap::fault_proxy
