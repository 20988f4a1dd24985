#pragma once
// The measured integrity of the frame check (protocol/README.md section 2): random valid
// frames are sent through a channel that replaces each byte (delimiters included) by another
// with probability p, the stream is fed to a FrameParser, and every frame it delivers that
// is not byte for byte a frame that was sent is a false accept. Run for version-2 framing
// (CRC-32C) and version-1 framing (CRC-16), so the spec's figures come from the code.

#include <cstdint>

#include "protocol/frame_parser.h"
#include "protocol/messages.h"

namespace nxtmap::integrity {

struct IntegrityOptions {
  std::uint8_t version = protocol::kProtocolMajor;  // of the frames and the parser: 1 is CRC-16
  std::uint64_t frames = 1'000'000;
  double byte_error_rate = 0.05;  // the probability that a byte on the wire is replaced
  std::uint64_t seed = 1;
  int threads = 1;  // each draws its own share of the frames from its own generator
};

struct IntegrityCounts {
  std::uint64_t frames = 0;     // sent
  std::uint64_t damaged = 0;    // with at least one byte replaced (its delimiters included)
  std::uint64_t delivered = 0;  // frames the parser returned
  std::uint64_t genuine = 0;    // delivered and identical to a frame sent
  std::uint64_t false_accepts = 0;  // delivered and not identical to any frame sent
  std::uint64_t false_decoded = 0;  // false accepts of a known type whose payload decodes
  // False accepts whose version byte is 1 while version-2 frames were sent: damaged into a
  // version-1 HELLO, ACK or ERROR and so checked by CRC-16 only (README section 2).
  std::uint64_t false_version1 = 0;
  protocol::FrameParserCounters parser;  // summed over the threads
  double seconds = 0;                    // wall-clock time of the whole run
};

// Runs the measurement; the result depends on options.seed and options.threads only.
IntegrityCounts MeasureIntegrity(const IntegrityOptions& options);

}  // namespace nxtmap::integrity
