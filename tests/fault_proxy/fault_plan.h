#pragma once
// The proxy's fault decisions for one direction of one connection, pure and seeded
// (docs/style.md rule 3): given the same seed and the same chunks, the same chunks are
// dropped, the same bytes corrupted and the same delays drawn, however the bytes reached
// the proxy. The generator is a std::mt19937_64, whose output the C++ standard fixes; no
// <random> distribution is used, since their results differ between standard libraries.

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>

#include "common/clock.h"

namespace nxtmap::fault_proxy {

enum class Direction : std::uint8_t { kClientToUpstream = 0, kUpstreamToClient = 1 };

// "client->upstream", "upstream->client".
const char* ToString(Direction direction);

// What happens to the chunks (chunk_splitter.h) of each direction.
struct FaultRates {
  double corrupt_byte_probability = 0.0;  // each byte XORed with a random non-zero byte
  double drop_frame_probability = 0.0;    // each chunk dropped whole
  Duration jitter = Duration::zero();     // each chunk delayed by a uniform time in [0, jitter)
};

// The seed of the generator of `direction` of the connection accepted `connection_index`-th
// (from 0) by a proxy seeded `seed`: distinct for every direction and connection.
std::uint64_t DirectionSeed(std::uint64_t seed, Direction direction,
                            std::uint64_t connection_index);

struct ChunkFate {
  bool dropped = false;
  std::size_t corrupted_bytes = 0;  // bytes changed in place (0 when dropped)
  Duration delay = Duration::zero();
};

class FaultPlan {
 public:
  FaultPlan(const FaultRates& rates, std::uint64_t seed);

  // Decides the fate of the next chunk and corrupts its bytes in place unless it is dropped.
  // Every chunk costs the same draws (drop, delay, one per byte) whatever the rates and
  // decisions, so the fate of chunk k depends only on the seed and the sizes of the chunks
  // before it, and a dropped chunk does not shift the corruption of the next.
  ChunkFate Apply(std::span<std::uint8_t> chunk);

 private:
  // Uniform in [0, 1), 53 bits.
  double Uniform();

  FaultRates rates_;
  std::mt19937_64 rng_;
};

}  // namespace nxtmap::fault_proxy
