#pragma once
// Two connected ByteStreams over an AF_UNIX socketpair: in-process wiring with a real
// kernel byte stream between the ends (the simulated robot "behind a real stream").
// Each end owns its own io_context, so the two ends may be used from two threads.

#include <memory>
#include <string>
#include <utility>

#include "common/byte_stream.h"
#include "common/result.h"

namespace nxtmap::transport {

using StreamPair = std::pair<std::unique_ptr<ByteStream>, std::unique_ptr<ByteStream>>;

// The ends are described as NAME[a] and NAME[b]. kIo if the OS refuses a socketpair.
Result<StreamPair> MakeSocketStreamPair(const std::string& name = "socketpair");

}  // namespace nxtmap::transport
