#include "protocol/transport/socket_pair.h"

#include "protocol/transport/asio_stream.h"

namespace nxtmap::transport {

Result<StreamPair> MakeSocketStreamPair(const std::string& name) {
  namespace asio = detail::asio;
  using Socket = asio::local::stream_protocol::socket;
  auto a = std::make_unique<detail::AsioStream<Socket>>(name + "[a]");
  auto b = std::make_unique<detail::AsioStream<Socket>>(name + "[b]");
  boost::system::error_code ec;
  asio::local::connect_pair(a->stream(), b->stream(), ec);
  if (ec) return MakeError(ErrorCode::kIo, name + ": socketpair failed: " + ec.message());
  return StreamPair(std::move(a), std::move(b));
}

}  // namespace nxtmap::transport
