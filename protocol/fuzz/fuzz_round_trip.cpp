// libFuzzer target: round trips. The input is a header (5 bytes) and a payload: COBS must
// round-trip any bytes; a frame built from any header and payload must parse back to the
// same header and payload (a reserved flag bit aside) through a parser of the header's
// version, with the check that version calls for; a payload that decodes must re-encode to
// its known fields, and its message must survive a second round trip
// (protocol/testing/payload_property.h).

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "protocol/cobs.h"
#include "protocol/codec.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/testing/payload_property.h"

using namespace nxtmap::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);

  std::vector<std::uint8_t> stuffed(CobsMaxEncodedSize(size));
  stuffed.resize(CobsEncode(input, stuffed));
  if (std::find(stuffed.begin(), stuffed.end(), 0) != stuffed.end()) __builtin_trap();
  std::vector<std::uint8_t> back(size);
  const std::optional<std::size_t> n = CobsDecode(stuffed, back);
  if (!n || *n != size || !std::equal(back.begin(), back.end(), input.begin())) __builtin_trap();

  if (size < kHeaderSize) return 0;
  FrameHeader header{data[0], data[1], data[2], data[3], data[4]};
  const std::span<const std::uint8_t> payload =
      input.subspan(kHeaderSize, std::min(size - kHeaderSize, kMaxPayloadSize));
  const std::vector<std::uint8_t> frame = EncodeFrame(header, payload);
  FrameParser parser(header.version);
  parser.Feed(frame);
  const std::optional<Frame> parsed = parser.Next();
  const bool droppable = (header.flags & kFlagReservedMask) != 0;
  if (parsed.has_value() == droppable) __builtin_trap();
  if (parsed && (!(parsed->header == header) ||
                 !std::equal(payload.begin(), payload.end(), parsed->payload().begin(),
                             parsed->payload().end()))) {
    __builtin_trap();
  }

  if (const std::optional<MessageType> type = ToMessageType(header.type)) {
    if (!testing::DecodedPayloadReencodes(*type, payload)) __builtin_trap();
  }
  return 0;
}
