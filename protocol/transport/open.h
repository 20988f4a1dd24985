#pragma once
// The front door of nxtmap_transport: turns an EndpointUri into a connected ByteStream
// (client side) or a TcpListener (robot side).

#include <memory>

#include "common/byte_stream.h"
#include "common/result.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/tcp_listener.h"

namespace nxtmap::transport {

// Connects a client endpoint within `timeout`: tcp:// (ConnectTcp), serial:// (OpenSerial;
// opening does not wait), rfcomm:// (ConnectRfcomm). A tcp-listen:// URI is refused
// (kInvalidArgument: use Listen), as is sim: (kInvalidArgument: the simulated robot is
// wired in process by the server, not opened as a transport).
Result<std::unique_ptr<ByteStream>> Open(const EndpointUri& uri, Duration timeout);

// Binds a listening endpoint: tcp-listen://HOST:PORT (port 0 allowed) or tcp://HOST:PORT
// taken as the address to bind. Other kinds are kInvalidArgument.
Result<std::unique_ptr<TcpListener>> Listen(const EndpointUri& uri);

}  // namespace nxtmap::transport
