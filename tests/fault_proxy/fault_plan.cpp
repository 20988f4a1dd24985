#include "tests/fault_proxy/fault_plan.h"

namespace nxtmap::fault_proxy {
namespace {

// splitmix64's finaliser (Steele, Lea and Flood 2014): a bijection of 64-bit values that
// spreads every input bit over the output.
std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr double kTwoPowMinus32 = 0x1.0p-32;
constexpr double kTwoPowMinus53 = 0x1.0p-53;
constexpr std::uint64_t kNonZeroByteValues = 255;

}  // namespace

const char* ToString(Direction direction) {
  return direction == Direction::kClientToUpstream ? "client->upstream" : "upstream->client";
}

std::uint64_t DirectionSeed(std::uint64_t seed, Direction direction,
                            std::uint64_t connection_index) {
  const std::uint64_t stream = (connection_index << 1) | static_cast<std::uint64_t>(direction);
  return SplitMix64(SplitMix64(seed) ^ stream);
}

FaultPlan::FaultPlan(const FaultRates& rates, std::uint64_t seed) : rates_(rates), rng_(seed) {}

double FaultPlan::Uniform() { return static_cast<double>(rng_() >> 11) * kTwoPowMinus53; }

ChunkFate FaultPlan::Apply(std::span<std::uint8_t> chunk) {
  ChunkFate fate;
  fate.dropped = Uniform() < rates_.drop_frame_probability;
  fate.delay =
      Duration(static_cast<Duration::rep>(Uniform() * static_cast<double>(rates_.jitter.count())));
  for (std::uint8_t& byte : chunk) {
    // One draw a byte: its high 32 bits decide, its low 32 bits pick the mask (1..255).
    const std::uint64_t draw = rng_();
    const bool corrupt =
        static_cast<double>(draw >> 32) * kTwoPowMinus32 < rates_.corrupt_byte_probability;
    if (!corrupt || fate.dropped) continue;
    byte ^= static_cast<std::uint8_t>(1 + (draw & 0xFFFFFFFFULL) % kNonZeroByteValues);
    ++fate.corrupted_bytes;
  }
  return fate;
}

}  // namespace nxtmap::fault_proxy
