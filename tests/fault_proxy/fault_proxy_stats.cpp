#include "tests/fault_proxy/fault_proxy_stats.h"

namespace nxtmap::fault_proxy {
namespace {

std::string DirectionLine(Direction direction, const DirectionStats& s) {
  return std::string(ToString(direction)) + ": " + std::to_string(s.chunks_forwarded) +
         " chunks (" + std::to_string(s.bytes_forwarded) + " bytes) forwarded, " +
         std::to_string(s.chunks_dropped) + " dropped, " + std::to_string(s.bytes_corrupted) +
         " bytes corrupted, at most " + std::to_string(s.peak_buffered_bytes) + " bytes buffered\n";
}

}  // namespace

std::string StatsText(const FaultProxyStats& stats) {
  return "connections: " + std::to_string(stats.connections_accepted) + " accepted, " +
         std::to_string(stats.connections_open) + " open, " +
         std::to_string(stats.upstream_failures) +
         " upstream failures; cuts: " + std::to_string(stats.cuts_done) + "\n" +
         DirectionLine(Direction::kClientToUpstream, stats.client_to_upstream) +
         DirectionLine(Direction::kUpstreamToClient, stats.upstream_to_client);
}

}  // namespace nxtmap::fault_proxy
