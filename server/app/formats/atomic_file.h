#pragma once
// Whole-file outputs (maps, pictures, metrics) are rewritten as a session goes on; each is
// written to a temporary file beside its target and renamed over it, so a crash at any
// moment leaves the previous complete version (rename is atomic on POSIX).

#include <cstdio>
#include <functional>
#include <string>

#include "common/result.h"

namespace nxtmap::app {

// Opens `path`.tmp, calls `write` with it, flushes, closes and renames it to `path`.
Status WriteFileAtomically(const std::string& path, const std::function<Status(std::FILE*)>& write);

// The same for a text or binary string.
Status WriteStringAtomically(const std::string& path, const std::string& contents);

}  // namespace nxtmap::app
