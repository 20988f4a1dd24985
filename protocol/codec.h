#pragma once
// Messages to payload bytes and back (protocol/README.md, "Messages"): the one place where
// SI units become wire integers (mm, 0.1 degree, cm, ms) and back, and where the sonar's
// 255 "no echo" becomes std::nullopt. Pure functions, no framing.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/result.h"
#include "protocol/messages.h"

namespace nxtmap::protocol {

// A reading on the wire (README "Messages"): 2.0's fields (bearing, range, pose and the
// robot's clock, 17 bytes), then 2.1's: the ping's next kMoreEchoesPerRecord echoes in cm.
inline constexpr std::size_t kReadingRecordSizeV20 = 17;
inline constexpr std::size_t kMoreEchoesPerRecord = 4;
inline constexpr std::size_t kReadingRecordSize = kReadingRecordSizeV20 + kMoreEchoesPerRecord;
// The first minor whose records carry more echoes.
inline constexpr std::uint8_t kMoreEchoesMinor = 1;
// The first minor that knows TACHO_REPORT: a sender sends none to an older peer (its
// receiver would count and drop an unknown type; README "What 2.2 adds").
inline constexpr std::uint8_t kTachoReportMinor = 2;
// Readings per SweepReadings frame: 6 + 2 x 21 = 48 payload bytes, the limit: the record
// cannot grow again while a frame carries two.
inline constexpr std::size_t kMaxReadingsPerFrame = 2;
inline constexpr std::uint8_t kNoEchoCm = 255;
// A reading whose every ping failed.
inline constexpr std::uint8_t kFailedReadingCm = 0;

// Whether Encode can represent `message`: counts and indices fit their bytes and a
// SweepReadings holds at most kMaxReadingsPerFrame consistent readings. (Out-of-range
// distances and angles are saturated, names and texts truncated: those are not errors.)
Status CheckEncodable(const Message& message);

// The payload bytes of `message` (at most kMaxPayloadSize) in the layout of minor version
// `minor` of this major (README "Growth": a sender sends what both minors know, the lower
// of the two): below kMoreEchoesMinor, readings go without their later echoes. A reading
// carries at most kMoreEchoesPerRecord later echoes, those that stay strictly ascending once
// in whole cm; the rest are left out. CheckEncodable(message) must hold (checked).
std::vector<std::uint8_t> Encode(const Message& message, std::uint8_t minor = kProtocolMinor);

// The payload of `message` in major version 1's layout, for the three types whose first
// fields every major version keeps (README "Version refusal"): HELLO (major, minor, name),
// ACK (empty) and ERROR (kind 1..6, text). A 1.x peer requires payloads of exactly these
// fields, so a 2.0 robot refuses its HELLO with an ERROR encoded so. Another type, or an
// ERROR kind 1.x does not know, is a bug (checked).
std::vector<std::uint8_t> EncodeV1(const Message& message);

// The message of `type` in `payload`; a kProtocol error naming the type when a field is
// missing, or an enum value, a flag bit or an index is not valid. Bytes after the fields
// this version knows are ignored (fields a later minor version appended). Never throws.
Result<Message> Decode(MessageType type, std::span<const std::uint8_t> payload);

// Splits a whole sweep into SweepReadings frames of at most kMaxReadingsPerFrame readings
// each, in index order (one empty frame for an empty sweep).
std::vector<SweepReadings> SplitSweep(const std::vector<SonarReading>& readings);

}  // namespace nxtmap::protocol
