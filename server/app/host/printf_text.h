#pragma once
// printf-style formatting of the host's short log lines ("sweep at node 3: N_eff 41.2 of 100
// maps"), which std::format (GCC 13) is not yet here for.

#include <cstdio>
#include <string>

namespace nxtmap::host {

// `format` with `args`, cut at 255 characters (log lines are short).
template <typename... Args>
std::string PrintfText(const char* format, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

}  // namespace nxtmap::host
