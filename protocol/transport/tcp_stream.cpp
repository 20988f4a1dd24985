#include "protocol/transport/tcp_stream.h"

#include "protocol/transport/asio_stream.h"
#include "protocol/transport/tcp_name.h"

namespace nxtmap::transport {

using detail::asio::ip::tcp;

Result<std::unique_ptr<ByteStream>> ConnectTcp(const std::string& host, std::uint16_t port,
                                               Duration timeout) {
  namespace asio = detail::asio;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const std::string name = detail::TcpName("tcp", host, port);
  auto stream = std::make_unique<detail::AsioStream<tcp::socket>>(name);
  tcp::socket& socket = stream->stream();

  // Numeric addresses skip the resolver; names go through it under the same deadline.
  std::vector<tcp::endpoint> endpoints;
  boost::system::error_code ec;
  const asio::ip::address address = asio::ip::make_address(host, ec);
  if (!ec) {
    endpoints.emplace_back(address, port);
  } else {
    tcp::resolver resolver(stream->io());
    bool done = false;
    resolver.async_resolve(host, std::to_string(port), tcp::resolver::numeric_service,
                           [&](const boost::system::error_code& e,
                               const tcp::resolver::results_type& results) {
                             ec = e;
                             for (const auto& entry : results) endpoints.push_back(entry.endpoint());
                             done = true;
                           });
    const bool in_time = detail::RunWithDeadline(stream->io(), done, timeout,
                                                 [&] { resolver.cancel(); });
    if (ec == asio::error::operation_aborted && !in_time) {
      return MakeError(ErrorCode::kTimeout, name + ": name lookup of '" + host +
                                                "' not done within " +
                                                detail::FormatDuration(timeout));
    }
    if (ec || endpoints.empty()) {
      return MakeError(ErrorCode::kNotFound,
                       name + ": cannot resolve host '" + host + "': " + ec.message());
    }
  }

  bool done = false;
  asio::async_connect(socket, endpoints,
                      [&](const boost::system::error_code& e, const tcp::endpoint&) {
                        ec = e;
                        done = true;
                      });
  const Duration left = deadline - std::chrono::steady_clock::now();
  const bool in_time = detail::RunWithDeadline(stream->io(), done, left, [&] {
    boost::system::error_code ignored;
    socket.cancel(ignored);
  });
  if (ec == asio::error::operation_aborted && !in_time) {
    return MakeError(ErrorCode::kTimeout,
                     name + ": no connection within " + detail::FormatDuration(timeout));
  }
  if (ec == asio::error::connection_refused) {
    return MakeError(ErrorCode::kIo, name + ": connection refused: nothing is listening there");
  }
  if (ec) return MakeError(ErrorCode::kIo, name + ": connect failed: " + ec.message());

  socket.set_option(tcp::no_delay(true), ec);
  if (ec) return MakeError(ErrorCode::kIo, name + ": cannot set TCP_NODELAY: " + ec.message());
  return std::unique_ptr<ByteStream>(std::move(stream));
}

}  // namespace nxtmap::transport
