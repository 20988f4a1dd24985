#include "protocol/transport/tcp_listener.h"

#include "protocol/transport/asio_stream.h"
#include "protocol/transport/tcp_name.h"

namespace nxtmap::transport {

using detail::asio::ip::tcp;

struct TcpListener::Impl {
  detail::asio::io_context io;
  tcp::acceptor acceptor{io};
  std::string name;
  std::uint16_t port = 0;
};

TcpListener::TcpListener(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TcpListener::~TcpListener() { Close(); }

Result<std::unique_ptr<TcpListener>> TcpListener::Bind(const std::string& host,
                                                       std::uint16_t port) {
  namespace asio = detail::asio;
  auto impl = std::make_unique<Impl>();
  const std::string asked = detail::TcpName("tcp-listen", host, port);

  boost::system::error_code ec;
  tcp::endpoint endpoint;
  const asio::ip::address address = asio::ip::make_address(host, ec);
  if (!ec) {
    endpoint = tcp::endpoint(address, port);
  } else {
    // A local name ("localhost"): resolved from the hosts file, so a blocking lookup is fine.
    tcp::resolver resolver(impl->io);
    const auto results = resolver.resolve(host, std::to_string(port),
                                          tcp::resolver::passive | tcp::resolver::numeric_service,
                                          ec);
    if (ec || results.empty()) {
      return MakeError(ErrorCode::kNotFound,
                       asked + ": cannot resolve host '" + host + "': " + ec.message());
    }
    endpoint = results.begin()->endpoint();
  }

  tcp::acceptor& acceptor = impl->acceptor;
  const auto fail = [&](const char* step) {
    return MakeError(ErrorCode::kIo, asked + ": " + step + " failed: " + ec.message());
  };
  if (acceptor.open(endpoint.protocol(), ec); ec) return fail("socket");
  if (acceptor.set_option(tcp::acceptor::reuse_address(true), ec); ec) return fail("SO_REUSEADDR");
  if (acceptor.bind(endpoint, ec); ec) return fail("bind");
  if (acceptor.listen(asio::socket_base::max_listen_connections, ec); ec) return fail("listen");
  impl->port = acceptor.local_endpoint(ec).port();
  if (ec) return fail("getsockname");
  impl->name = detail::TcpName("tcp-listen", endpoint.address().to_string(), impl->port);
  return std::unique_ptr<TcpListener>(new TcpListener(std::move(impl)));
}

std::uint16_t TcpListener::LocalPort() const { return impl_->port; }

Result<std::unique_ptr<ByteStream>> TcpListener::Accept(Duration timeout) {
  namespace asio = detail::asio;
  if (!impl_->acceptor.is_open()) {
    return MakeError(ErrorCode::kDisconnected, impl_->name + ": listener closed");
  }
  // The client's stream gets its own io_context; the acceptor may accept into it.
  auto stream = std::make_unique<detail::AsioStream<tcp::socket>>(impl_->name);
  boost::system::error_code ec;
  bool done = false;
  impl_->acceptor.async_accept(stream->stream(), [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  const bool in_time = detail::RunWithDeadline(impl_->io, done, timeout, [this] {
    boost::system::error_code ignored;
    impl_->acceptor.cancel(ignored);
  });
  if (ec == asio::error::operation_aborted && !in_time) {
    return MakeError(ErrorCode::kTimeout, impl_->name + ": no client within " +
                                              detail::FormatDuration(timeout));
  }
  if (ec) return MakeError(ErrorCode::kIo, impl_->name + ": accept failed: " + ec.message());

  tcp::socket& socket = stream->stream();
  const tcp::endpoint peer = socket.remote_endpoint(ec);
  if (ec) {
    return MakeError(ErrorCode::kDisconnected,
                     impl_->name + ": client left before it was accepted: " + ec.message());
  }
  stream->set_name(detail::TcpName("tcp", peer.address().to_string(), peer.port()));
  socket.set_option(tcp::no_delay(true), ec);
  if (ec) return MakeError(ErrorCode::kIo, impl_->name + ": cannot set TCP_NODELAY: " + ec.message());
  return std::unique_ptr<ByteStream>(std::move(stream));
}

void TcpListener::Close() {
  boost::system::error_code ignored;
  impl_->acceptor.close(ignored);
}

bool TcpListener::IsOpen() const { return impl_->acceptor.is_open(); }

std::string TcpListener::Describe() const { return impl_->name; }

}  // namespace nxtmap::transport
