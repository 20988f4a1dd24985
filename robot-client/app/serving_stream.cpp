#include "robot-client/app/serving_stream.h"

#include <algorithm>

namespace nxtmap::robot {

Result<std::size_t> ServingStream::ReadSome(std::span<std::uint8_t> out, Duration timeout) {
  if (hook_) hook_();
  return inner().ReadSome(out, std::min(timeout, kSlice));
}

}  // namespace nxtmap::robot
