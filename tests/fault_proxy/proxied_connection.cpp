#include "tests/fault_proxy/proxied_connection.h"

#include <algorithm>
#include <chrono>

namespace nxtmap::fault_proxy::detail {

ProxiedConnection::ProxiedConnection(ProxyState& state, tcp::socket client, std::uint64_t index)
    : state_(state),
      index_(index),
      client_(std::move(client)),
      upstream_(client_.get_executor()),
      connect_timer_(client_.get_executor()),
      to_upstream_(Direction::kClientToUpstream, client_, upstream_, state.options.faults,
                   DirectionSeed(state.options.seed, Direction::kClientToUpstream, index)),
      to_client_(Direction::kUpstreamToClient, upstream_, client_, state.options.faults,
                 DirectionSeed(state.options.seed, Direction::kUpstreamToClient, index)) {}

void ProxiedConnection::Start() {
  auto self = shared_from_this();
  connect_timer_.expires_after(state_.options.upstream_connect_timeout);
  connect_timer_.async_wait([this, self](const boost::system::error_code& ec) {
    if (ec || connected_ || closed_) return;
    boost::system::error_code ignored;
    upstream_.close(ignored);  // ends the connect with operation_aborted
  });
  asio::async_connect(
      upstream_, state_.upstream,
      [this, self](const boost::system::error_code& ec, const tcp::endpoint& /*endpoint*/) {
        connect_timer_.cancel();
        if (closed_) return;
        if (ec) {
          state_.Count([](FaultProxyStats& s) { ++s.upstream_failures; });
          Close();
          return;
        }
        connected_ = true;
        boost::system::error_code ignored;
        client_.set_option(tcp::no_delay(true), ignored);
        upstream_.set_option(tcp::no_delay(true), ignored);
        Read(to_upstream_);
        Read(to_client_);
      });
}

void ProxiedConnection::Close() {
  if (closed_) return;
  closed_ = true;
  boost::system::error_code ignored;
  connect_timer_.cancel();
  for (Pipe* pipe : {&to_upstream_, &to_client_}) {
    pipe->timer.cancel();
    pipe->queue.clear();
    pipe->queued_bytes = 0;
  }
  for (tcp::socket* socket : {&client_, &upstream_}) {
    socket->shutdown(tcp::socket::shutdown_both, ignored);
    socket->close(ignored);
  }
  state_.on_closed(index_);
}

void ProxiedConnection::Read(Pipe& pipe) {
  const std::size_t cap = state_.options.max_buffered_bytes;
  if (closed_ || pipe.reading || pipe.ended || Buffered(pipe) >= cap) return;
  pipe.reading = true;
  const std::size_t room = std::min(kReadBytes, cap - Buffered(pipe));
  pipe.from.async_read_some(
      asio::buffer(pipe.buffer.data(), room),
      [this, self = shared_from_this(), &pipe](const boost::system::error_code& ec, std::size_t n) {
        OnRead(pipe, ec, n);
      });
}

void ProxiedConnection::OnRead(Pipe& pipe, const boost::system::error_code& ec, std::size_t n) {
  pipe.reading = false;
  if (closed_) return;
  const TimePoint now = std::chrono::steady_clock::now();
  if (ec == asio::error::eof) {
    pipe.ended = true;
    if (auto tail = pipe.splitter.Flush()) Enqueue(pipe, std::move(*tail), now);
    Write(pipe);
    PassOnEnd(pipe);
    return;
  }
  if (ec) {
    Close();
    return;
  }
  std::vector<std::vector<std::uint8_t>> chunks;
  pipe.splitter.Feed(std::span<const std::uint8_t>(pipe.buffer.data(), n), chunks);
  for (auto& chunk : chunks) Enqueue(pipe, std::move(chunk), now);
  const std::size_t held = Buffered(pipe);
  state_.Count([&](FaultProxyStats& s) {
    std::size_t& peak = s.of(pipe.direction).peak_buffered_bytes;
    peak = std::max(peak, held);
  });
  Write(pipe);
  Read(pipe);
}

void ProxiedConnection::Enqueue(Pipe& pipe, std::vector<std::uint8_t> chunk, TimePoint arrival) {
  const ChunkFate fate = pipe.plan.Apply(chunk);
  if (fate.dropped) {
    state_.Count([&](FaultProxyStats& s) { ++s.of(pipe.direction).chunks_dropped; });
    return;
  }
  if (fate.corrupted_bytes > 0) {
    state_.Count(
        [&](FaultProxyStats& s) { s.of(pipe.direction).bytes_corrupted += fate.corrupted_bytes; });
  }
  pipe.last_due = std::max(pipe.last_due, arrival + fate.delay);
  pipe.queued_bytes += chunk.size();
  pipe.queue.push_back({pipe.last_due, std::move(chunk)});
}

void ProxiedConnection::Write(Pipe& pipe) {
  if (closed_ || pipe.writing || pipe.queue.empty()) return;
  pipe.writing = true;
  auto self = shared_from_this();
  const TimePoint due = pipe.queue.front().due;
  if (due > std::chrono::steady_clock::now()) {
    pipe.timer.expires_at(due);
    pipe.timer.async_wait([this, self, &pipe](const boost::system::error_code& ec) {
      pipe.writing = false;
      if (ec || closed_) return;
      Write(pipe);
    });
    return;
  }
  asio::async_write(pipe.to, asio::buffer(pipe.queue.front().bytes),
                    [this, self, &pipe](const boost::system::error_code& ec, std::size_t) {
                      OnWritten(pipe, ec);
                    });
}

void ProxiedConnection::OnWritten(Pipe& pipe, const boost::system::error_code& ec) {
  pipe.writing = false;
  if (closed_) return;
  if (ec) {
    Close();
    return;
  }
  const std::size_t size = pipe.queue.front().bytes.size();
  pipe.queue.pop_front();
  pipe.queued_bytes -= size;
  state_.Count([&](FaultProxyStats& s) {
    DirectionStats& d = s.of(pipe.direction);
    ++d.chunks_forwarded;
    d.bytes_forwarded += size;
  });
  if (pipe.direction == Direction::kClientToUpstream && state_.cuts.CountChunk()) {
    state_.Count([](FaultProxyStats& s) { ++s.cuts_done; });
    Close();
    return;
  }
  Write(pipe);
  Read(pipe);
  PassOnEnd(pipe);
}

void ProxiedConnection::PassOnEnd(Pipe& pipe) {
  if (closed_ || !pipe.ended || pipe.passed_on || pipe.writing || !pipe.queue.empty()) return;
  pipe.passed_on = true;
  boost::system::error_code ec;
  pipe.to.shutdown(tcp::socket::shutdown_send, ec);
  if (ec || (to_upstream_.passed_on && to_client_.passed_on)) Close();
}

}  // namespace nxtmap::fault_proxy::detail
