#include "robot-client/app/link_sources.h"

#include <utility>

#include "protocol/transport/open.h"

namespace nxtmap::robot {

Result<std::unique_ptr<ListenSource>> ListenSource::Bind(const transport::EndpointUri& uri) {
  Result<std::unique_ptr<transport::TcpListener>> listener = transport::Listen(uri);
  if (!listener) return listener.error();
  return std::unique_ptr<ListenSource>(new ListenSource(std::move(listener).value()));
}

ListenSource::ListenSource(std::unique_ptr<transport::TcpListener> listener)
    : listener_(std::move(listener)) {}

Result<std::unique_ptr<ByteStream>> ListenSource::Next(Duration timeout) {
  Result<std::unique_ptr<ByteStream>> client = listener_->Accept(timeout);
  if (!client && client.error().code == ErrorCode::kTimeout) {
    return std::unique_ptr<ByteStream>();
  }
  return client;
}

std::string ListenSource::Describe() const { return listener_->Describe(); }

OpenSource::OpenSource(transport::EndpointUri uri, Clock& clock,
                       std::chrono::milliseconds reopen_delay)
    : uri_(std::move(uri)), clock_(clock), reopen_delay_(reopen_delay) {}

Status OpenSource::OpenFirst(Duration timeout) {
  Result<std::unique_ptr<ByteStream>> stream = transport::Open(uri_, timeout);
  if (!stream) return stream.error();
  first_ = std::move(stream).value();
  return Status::Ok();
}

Result<std::unique_ptr<ByteStream>> OpenSource::Next(Duration timeout) {
  if (first_) return std::move(first_);
  const TimePoint now = clock_.Now();
  if (now < next_attempt_) {
    clock_.SleepFor(std::min<Duration>(timeout, next_attempt_ - now));
    return std::unique_ptr<ByteStream>();
  }
  Result<std::unique_ptr<ByteStream>> stream = transport::Open(uri_, timeout);
  if (stream) return stream;
  // Not there (yet): try again later; the host keeps waiting.
  next_attempt_ = clock_.Now() + reopen_delay_;
  return std::unique_ptr<ByteStream>();
}

}  // namespace nxtmap::robot
