// libFuzzer target: raw bytes into the frame parser and the decoder (protocol/README.md
// sections 1, 2 and 8), for a 2.0 receiver (which also reads version-1 HELLO, ACK and ERROR
// frames by their CRC-16). The first byte picks the chunk size the rest is fed in. Traps
// when an accepted frame does not re-encode to the bytes it was read from, or a decoded
// message does not re-encode to the payload's known fields
// (protocol/testing/payload_property.h).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/codec.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/testing/payload_property.h"

using namespace nxtmap::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0];
  const std::span<const std::uint8_t> input(data + 1, size - 1);
  FrameParser parser;
  for (std::size_t pos = 0; pos < input.size(); pos += chunk) {
    parser.Feed(input.subspan(pos, std::min(chunk, input.size() - pos)));
    while (std::optional<Frame> frame = parser.Next()) {
      const std::vector<std::uint8_t> again = EncodeFrame(frame->header, frame->payload());
      const std::span<const std::uint8_t> stuffed = parser.last_stuffed();
      if (again.size() != stuffed.size() + 2 ||
          !std::equal(stuffed.begin(), stuffed.end(), again.begin() + 1)) {
        __builtin_trap();
      }
      if (const std::optional<MessageType> type = ToMessageType(frame->header.type)) {
        if (!testing::DecodedPayloadReencodes(*type, frame->payload())) __builtin_trap();
      }
    }
  }
  return 0;
}
