#pragma once
// The schema hash of the 2.2 message set (protocol/README.md, "Schema hash"): the CRC-32C
// (crc32c.h) of the bytes of the README's fenced `schema` block, every line of it with its
// terminating LF and nothing of the fence lines. HELLO and HELLO_ACK carry it; a peer of the
// same major.minor whose hash differs has another message set and is warned about.
// schema_test.cpp reads the block from the README and recomputes the constant, so a change
// to either shows up at once: change both together, and the minor version with them.

#include <cstdint>

namespace nxtmap::protocol {

inline constexpr std::uint32_t kSchemaHash = 0x00CBEA33u;

}  // namespace nxtmap::protocol
