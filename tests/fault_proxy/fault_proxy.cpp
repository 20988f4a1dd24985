#include "tests/fault_proxy/fault_proxy.h"

#include <chrono>
#include <map>
#include <string>
#include <thread>

#include "tests/fault_proxy/proxied_connection.h"

namespace nxtmap::fault_proxy {

using detail::ProxiedConnection;
using detail::tcp;
namespace asio = detail::asio;

namespace {

constexpr char kListenHost[] = "127.0.0.1";
// After a failed accept (e.g. out of file descriptors) the next try waits this long.
constexpr auto kAcceptRetry = std::chrono::milliseconds(100);

}  // namespace

struct FaultProxy::Impl {
  explicit Impl(FaultProxyOptions options) : state(std::move(options)) {}

  // Accepts the next client unless stopping, already accepting, or at max_connections.
  void Accept();
  // Runs on the io thread: closes the acceptor and every connection.
  void StopAll();
  void OnClosed(std::uint64_t index);

  asio::io_context io;  // first: everything below is built on it and destroyed before it
  asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};
  detail::ProxyState state;
  tcp::acceptor acceptor{io};
  asio::steady_timer retry_timer{io};
  std::map<std::uint64_t, std::shared_ptr<ProxiedConnection>> live;
  std::uint64_t next_index = 0;
  std::uint16_t port = 0;
  bool accepting = false;
  bool stopping = false;
  std::thread thread;
};

void FaultProxy::Impl::Accept() {
  if (stopping || accepting || live.size() >= state.options.max_connections) return;
  accepting = true;
  acceptor.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
    accepting = false;
    if (stopping || ec == asio::error::operation_aborted) return;
    if (ec) {
      retry_timer.expires_after(kAcceptRetry);
      retry_timer.async_wait([this](const boost::system::error_code& e) {
        if (!e) Accept();
      });
      return;
    }
    const std::uint64_t index = next_index++;
    auto connection = std::make_shared<ProxiedConnection>(state, std::move(socket), index);
    live.emplace(index, connection);
    state.Count([&](FaultProxyStats& s) {
      ++s.connections_accepted;
      s.connections_open = live.size();
    });
    connection->Start();
    Accept();
  });
}

void FaultProxy::Impl::StopAll() {
  stopping = true;
  boost::system::error_code ignored;
  acceptor.close(ignored);
  retry_timer.cancel();
  const auto connections = live;  // Close() erases from `live`
  for (const auto& [index, connection] : connections) connection->Close();
  work.reset();
}

void FaultProxy::Impl::OnClosed(std::uint64_t index) {
  live.erase(index);
  state.Count([&](FaultProxyStats& s) { s.connections_open = live.size(); });
  Accept();
}

FaultProxy::FaultProxy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

FaultProxy::~FaultProxy() {
  asio::post(impl_->io, [impl = impl_.get()] { impl->StopAll(); });
  impl_->thread.join();
}

Result<std::unique_ptr<FaultProxy>> FaultProxy::Start(FaultProxyOptions options) {
  if (Status valid = ValidateFaultProxyOptions(options); !valid) return valid.error();
  auto impl = std::make_unique<Impl>(std::move(options));
  const FaultProxyOptions& o = impl->state.options;
  const std::string upstream = o.upstream_host + ":" + std::to_string(o.upstream_port);

  boost::system::error_code ec;
  tcp::resolver resolver(impl->io);
  const auto results = resolver.resolve(o.upstream_host, std::to_string(o.upstream_port),
                                        tcp::resolver::numeric_service, ec);
  if (ec || results.empty()) {
    return MakeError(ErrorCode::kNotFound,
                     "fault proxy: cannot resolve upstream " + upstream + ": " + ec.message());
  }
  for (const auto& entry : results) impl->state.upstream.push_back(entry.endpoint());

  const std::string listen = std::string(kListenHost) + ":" + std::to_string(o.listen_port);
  const auto fail = [&](const char* step) {
    return MakeError(ErrorCode::kIo, "fault proxy: listening on " + listen + ": " + step +
                                         " failed: " + ec.message());
  };
  const tcp::endpoint endpoint(asio::ip::make_address(kListenHost), o.listen_port);
  tcp::acceptor& acceptor = impl->acceptor;
  if (acceptor.open(endpoint.protocol(), ec); ec) return fail("socket");
  if (acceptor.set_option(tcp::acceptor::reuse_address(true), ec); ec) return fail("SO_REUSEADDR");
  if (acceptor.bind(endpoint, ec); ec) return fail("bind");
  if (acceptor.listen(asio::socket_base::max_listen_connections, ec); ec) return fail("listen");
  impl->port = acceptor.local_endpoint(ec).port();
  if (ec) return fail("getsockname");

  Impl* raw = impl.get();
  raw->state.on_closed = [raw](std::uint64_t index) { raw->OnClosed(index); };
  raw->Accept();
  raw->thread = std::thread([raw] { raw->io.run(); });
  return std::unique_ptr<FaultProxy>(new FaultProxy(std::move(impl)));
}

std::uint16_t FaultProxy::port() const { return impl_->port; }

FaultProxyStats FaultProxy::stats() const {
  const std::lock_guard lock(impl_->state.stats_mutex);
  return impl_->state.stats;
}

}  // namespace nxtmap::fault_proxy
