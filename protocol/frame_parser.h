#pragma once
// The sans-I/O incremental frame parser (protocol/README.md, sections 1 and 2): Feed() it
// whatever bytes arrived, then call Next() until it returns nullopt. It never throws,
// never allocates, and holds at most one frame (kMaxStuffedFrameSize bytes): a longer run
// between delimiters is discarded up to the next 0x00 and counted as overlong. Garbage
// costs at most the frame it touches; parsing resumes at the next delimiter.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "protocol/frame.h"

namespace nxtmap::protocol {

struct FrameParserCounters {
  std::uint64_t ok = 0;              // frames returned by Next()
  std::uint64_t crc_errors = 0;      // well-stuffed frames whose CRC did not match
  std::uint64_t framing_errors = 0;  // bad COBS, or shorter than header + CRC
  std::uint64_t overlong = 0;        // runs of more than kMaxStuffedFrameSize bytes
  std::uint64_t version_errors = 0;  // another major version, or a reserved flag bit set
  friend bool operator==(const FrameParserCounters&, const FrameParserCounters&) = default;
};

class FrameParser {
 public:
  // `version`: the major version this end speaks; frames of another version are dropped
  // unless IsVersionIndependent(type).
  explicit FrameParser(std::uint8_t version = kProtocolMajor) : version_(version) {}

  // Hands the parser the next bytes. They are not copied: `bytes` must stay valid until
  // Next() has returned nullopt, and Feed must not be called before that (checked).
  void Feed(std::span<const std::uint8_t> bytes);

  // The next complete valid frame in the bytes fed so far, or nullopt when they are used
  // up (a partial frame is kept for the next Feed).
  std::optional<Frame> Next();

  // The stuffed bytes (without delimiters) of the frame Next() returned last.
  std::span<const std::uint8_t> last_stuffed() const { return {stuffed_.data(), last_size_}; }

  const FrameParserCounters& counters() const { return counters_; }

  // Forgets any partial frame (e.g. after a reconnect); the counters stay.
  void Reset();

 private:
  std::optional<Frame> Finish();

  std::uint8_t version_;
  std::span<const std::uint8_t> input_;
  std::size_t input_pos_ = 0;
  std::array<std::uint8_t, kMaxStuffedFrameSize> stuffed_{};
  std::size_t size_ = 0;       // bytes of the frame being collected
  std::size_t last_size_ = 0;  // bytes of the frame last returned
  bool discarding_ = false;    // inside an overlong run, waiting for a delimiter
  FrameParserCounters counters_;
};

}  // namespace nxtmap::protocol
