#pragma once
// How messages and logs word a duration, the same everywhere.

#include <chrono>
#include <string>

#include "common/clock.h"

namespace nxtmap {

// "<d> ms", in whole milliseconds.
inline std::string MillisText(Duration d) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
}

}  // namespace nxtmap
