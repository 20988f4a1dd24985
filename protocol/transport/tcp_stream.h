#pragma once
// A TCP client connection as a ByteStream (TCP_NODELAY set: small frames are not held back
// by Nagle's algorithm, docs/protocol.md section 2.3).

#include <cstdint>
#include <memory>
#include <string>

#include "common/byte_stream.h"
#include "common/result.h"

namespace nxtmap::transport {

// Connects to host:port (an IPv4/IPv6 address or a name) within `timeout`.
// Errors: kTimeout when no connection was made in time; kIo naming the cause when refused
// ("connection refused: nothing is listening") or unreachable; kNotFound when the name does
// not resolve. A numeric address is never looked up; a name is resolved by the system
// resolver, whose own timeout bounds that step.
Result<std::unique_ptr<ByteStream>> ConnectTcp(const std::string& host, std::uint16_t port,
                                               Duration timeout);

}  // namespace nxtmap::transport
