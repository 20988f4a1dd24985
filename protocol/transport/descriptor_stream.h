#pragma once
// An already-open POSIX file descriptor (a pty master, a pipe-like character device, a
// socket made elsewhere) as a ByteStream. Tests use it for the master side of a pty pair.

#include <memory>
#include <string>

#include "common/byte_stream.h"
#include "common/result.h"

namespace nxtmap::transport {

// Takes ownership of `fd` (closed with the stream, or at once on failure) and names the
// stream `name`. Errors: kIo when the descriptor cannot be used. A read that fails with
// EIO (a pty master whose slave closed) or EOF is kDisconnected.
Result<std::unique_ptr<ByteStream>> AdoptDescriptor(int fd, std::string name);

}  // namespace nxtmap::transport
