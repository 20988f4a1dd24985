#include "protocol/transport/descriptor_stream.h"

#include <unistd.h>

#include "protocol/transport/asio_stream.h"

namespace nxtmap::transport {

Result<std::unique_ptr<ByteStream>> AdoptDescriptor(int fd, std::string name) {
  namespace asio = detail::asio;
  auto stream = std::make_unique<detail::AsioStream<asio::posix::stream_descriptor>>(name);
  boost::system::error_code ec;
  stream->stream().assign(fd, ec);
  if (ec) {
    ::close(fd);
    return MakeError(ErrorCode::kIo, name + ": cannot use descriptor " + std::to_string(fd) +
                                         ": " + ec.message());
  }
  // Asio switches the descriptor to non-blocking mode itself before its first operation.
  return std::unique_ptr<ByteStream>(std::move(stream));
}

}  // namespace nxtmap::transport
