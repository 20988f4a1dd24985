#pragma once
// Internal to nxtmap_transport: how TCP streams and listeners name themselves.

#include <cstdint>
#include <string>

namespace nxtmap::transport::detail {

// "tcp://127.0.0.1:4711", "tcp-listen://[::1]:0" (IPv6 hosts in brackets).
inline std::string TcpName(const std::string& scheme, const std::string& host,
                           std::uint16_t port) {
  const bool ipv6 = host.find(':') != std::string::npos;
  return scheme + "://" + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

}  // namespace nxtmap::transport::detail
