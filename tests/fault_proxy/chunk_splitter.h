#pragma once
// Cuts a byte stream into chunks at its 0x00 frame delimiters (protocol/README.md section 1),
// so that the proxy's faults fall on frames whatever way TCP split the reads. A chunk is any
// delimiters that open it, the bytes after them and the 0x00 that closes them: an nxtmap
// frame (0x00 | COBS | 0x00) is one chunk, and the empty frames between frames belong to the
// next one. A run of kMaxChunkBytes bytes without a closing delimiter is a chunk too, so the
// bytes held stay bounded. The chunks depend only on the bytes, never on how they were fed.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace nxtmap::fault_proxy {

inline constexpr std::size_t kMaxChunkBytes = 256;
inline constexpr std::uint8_t kFrameDelimiter = 0x00;

class ChunkSplitter {
 public:
  // Appends to `chunks` every chunk that `bytes` completes; the rest is held.
  void Feed(std::span<const std::uint8_t> bytes, std::vector<std::vector<std::uint8_t>>& chunks);

  // The bytes held (a chunk without its closing delimiter yet) as a last chunk, at the end
  // of the stream; nullopt when nothing is held.
  std::optional<std::vector<std::uint8_t>> Flush();

  // Bytes held for the next chunk (at most kMaxChunkBytes - 1).
  std::size_t held() const { return held_.size(); }

 private:
  std::vector<std::uint8_t> held_;
  bool has_body_ = false;  // held_ has a non-zero byte, so the next 0x00 closes the chunk
};

}  // namespace nxtmap::fault_proxy
