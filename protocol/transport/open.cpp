#include "protocol/transport/open.h"

#include "protocol/transport/rfcomm_stream.h"
#include "protocol/transport/serial_stream.h"
#include "protocol/transport/tcp_stream.h"

namespace nxtmap::transport {

Result<std::unique_ptr<ByteStream>> Open(const EndpointUri& uri, Duration timeout) {
  switch (uri.kind) {
    case EndpointKind::kTcp: return ConnectTcp(uri.host, uri.port, timeout);
    case EndpointKind::kSerial: return OpenSerial(uri.device, uri.baud);
    case EndpointKind::kRfcomm: return ConnectRfcomm(uri.bluetooth, uri.channel, timeout);
    case EndpointKind::kTcpListen:
      return MakeError(ErrorCode::kInvalidArgument,
                       uri.ToString() + " is a listening endpoint: use Listen(), not Open()");
    case EndpointKind::kSim:
      return MakeError(ErrorCode::kInvalidArgument,
                       uri.ToString() +
                           ": the simulated robot is wired in process by the server, "
                           "not opened as a transport");
  }
  return MakeError(ErrorCode::kInternal, "unknown endpoint kind");
}

Result<std::unique_ptr<TcpListener>> Listen(const EndpointUri& uri) {
  if (uri.kind != EndpointKind::kTcpListen && uri.kind != EndpointKind::kTcp) {
    return MakeError(ErrorCode::kInvalidArgument,
                     uri.ToString() + " cannot listen: only tcp-listen://HOST:PORT can");
  }
  return TcpListener::Bind(uri.host, uri.port);
}

}  // namespace nxtmap::transport
