#pragma once
// An in-memory, thread-safe ByteStream pair: what one end writes the other reads.
// For tests and in-process wiring where a socket is not wanted. Timeouts are real time.

#include <memory>
#include <utility>

#include "common/byte_stream.h"

namespace nxtmap {

std::pair<std::unique_ptr<ByteStream>, std::unique_ptr<ByteStream>> MakeMemoryStreamPair(
    std::string name = "memory");

}  // namespace nxtmap
