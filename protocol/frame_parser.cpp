#include "protocol/frame_parser.h"

#include "common/check.h"
#include "protocol/crc16.h"
#include "protocol/crc32c.h"

namespace nxtmap::protocol {

void FrameParser::Feed(std::span<const std::uint8_t> bytes) {
  NXTMAP_CHECK(input_pos_ >= input_.size(), "FrameParser::Feed before Next() returned nullopt");
  input_ = bytes;
  input_pos_ = 0;
}

std::optional<Frame> FrameParser::Next() {
  while (input_pos_ < input_.size()) {
    const std::uint8_t b = input_[input_pos_++];
    if (b == kDelimiter) {
      const bool was_discarding = discarding_;
      discarding_ = false;
      if (was_discarding || size_ == 0) {  // the end of an overlong run, or an empty frame
        size_ = 0;
        continue;
      }
      std::optional<Frame> frame = Finish();
      last_size_ = size_;
      size_ = 0;
      if (frame) return frame;
      continue;
    }
    if (discarding_) continue;
    if (size_ == stuffed_.size()) {
      ++counters_.overlong;
      discarding_ = true;
      size_ = 0;
      continue;
    }
    stuffed_[size_++] = b;
  }
  input_ = {};
  input_pos_ = 0;
  return std::nullopt;
}

std::optional<Frame> FrameParser::Finish() {
  std::array<std::uint8_t, kMaxRawFrameSize> raw{};
  const std::optional<std::size_t> n = CobsDecode({stuffed_.data(), size_}, raw);
  // The version byte says which check follows (frame.h); an unchecked byte, so a damaged
  // one only makes the check fail.
  const std::size_t check_size = n && *n > 0 ? CheckSize(raw[0]) : kCrcSize;
  if (!n || *n < kHeaderSize + check_size) {
    ++counters_.framing_errors;
    return std::nullopt;
  }
  const std::size_t body = *n - check_size;
  std::uint32_t received = 0;
  for (std::size_t i = 0; i < check_size; ++i) {
    received |= static_cast<std::uint32_t>(raw[body + i]) << (8 * i);
  }
  const std::uint32_t computed =
      raw[0] == 1 ? Crc16({raw.data(), body}) : Crc32c({raw.data(), body});
  if (computed != received) {
    ++counters_.crc_errors;
    return std::nullopt;
  }
  Frame frame;
  frame.header = {raw[0], raw[1], raw[2], raw[3], raw[4]};
  if ((frame.header.version != version_ && !IsVersionIndependent(frame.header.type)) ||
      (frame.header.flags & kFlagReservedMask) != 0) {
    ++counters_.version_errors;
    return std::nullopt;
  }
  frame.payload_size = body - kHeaderSize;
  for (std::size_t i = 0; i < frame.payload_size; ++i) frame.payload_bytes[i] = raw[kHeaderSize + i];
  ++counters_.ok;
  return frame;
}

void FrameParser::Reset() {
  size_ = 0;
  discarding_ = false;
}

}  // namespace nxtmap::protocol
