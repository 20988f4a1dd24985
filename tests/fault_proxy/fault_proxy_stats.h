#pragma once
// What a FaultProxy has done so far (FaultProxy::stats()), per direction where it applies.

#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fault_proxy/fault_plan.h"

namespace nxtmap::fault_proxy {

struct DirectionStats {
  std::uint64_t chunks_forwarded = 0;  // written whole to the other side
  std::uint64_t chunks_dropped = 0;
  std::uint64_t bytes_forwarded = 0;
  std::uint64_t bytes_corrupted = 0;  // in forwarded chunks
  // The most bytes one connection's direction held at once (<= max_buffered_bytes).
  std::size_t peak_buffered_bytes = 0;
  friend bool operator==(const DirectionStats&, const DirectionStats&) = default;
};

struct FaultProxyStats {
  std::uint64_t connections_accepted = 0;
  std::uint64_t upstream_failures = 0;  // accepted clients closed: the upstream did not answer
  std::uint64_t cuts_done = 0;
  std::size_t connections_open = 0;
  DirectionStats client_to_upstream;
  DirectionStats upstream_to_client;

  DirectionStats& of(Direction direction) {
    return direction == Direction::kClientToUpstream ? client_to_upstream : upstream_to_client;
  }
  const DirectionStats& of(Direction direction) const {
    return direction == Direction::kClientToUpstream ? client_to_upstream : upstream_to_client;
  }
  friend bool operator==(const FaultProxyStats&, const FaultProxyStats&) = default;
};

// Three lines, e.g. "connections: 3 accepted, 0 open, 0 upstream failures; cuts: 1", then
// one a direction: "client->upstream: 120 chunks (3456 bytes) forwarded, 12 dropped,
// 40 bytes corrupted, at most 512 bytes buffered".
std::string StatsText(const FaultProxyStats& stats);

}  // namespace nxtmap::fault_proxy
