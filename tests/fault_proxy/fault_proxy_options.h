#pragma once
// What a FaultProxy (fault_proxy.h) is told: where to listen and forward, the seed and rates
// of its faults, its cuts and its bounds. Defaults in the initialisers; a bad value is
// refused by ValidateFaultProxyOptions naming the field (docs/style.md rule 8).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/clock.h"
#include "common/result.h"
#include "tests/fault_proxy/fault_plan.h"

namespace nxtmap::fault_proxy {

struct FaultProxyOptions {
  // Listened on at 127.0.0.1; 0 lets the OS pick (FaultProxy::port() tells which).
  std::uint16_t listen_port = 0;
  // An address or a name, resolved once, at Start.
  std::string upstream_host = "127.0.0.1";
  std::uint16_t upstream_port = 0;
  // Each direction of each connection draws from its own generator, seeded by
  // DirectionSeed(seed, direction, connection index).
  std::uint64_t seed = 1;
  FaultRates faults;  // the same rates for both directions
  // Counts of chunks forwarded client->upstream, over the proxy's life, after which the
  // connection that forwarded the last of them is closed on both sides: strictly increasing.
  std::vector<std::uint64_t> cuts;
  std::size_t max_connections = 4;  // more clients wait in the listen backlog
  // Bytes one direction holds (read, not yet written) before it stops reading; at least
  // kMaxChunkBytes so that a chunk can always complete.
  std::size_t max_buffered_bytes = 64 * 1024;
  Duration upstream_connect_timeout = std::chrono::seconds(2);
};

// kInvalidArgument naming the field and the value when one is out of range.
Status ValidateFaultProxyOptions(const FaultProxyOptions& options);

}  // namespace nxtmap::fault_proxy
