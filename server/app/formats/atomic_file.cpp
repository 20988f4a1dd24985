#include "server/app/formats/atomic_file.h"

#include <cerrno>
#include <cstring>

namespace nxtmap::app {

Status WriteFileAtomically(const std::string& path,
                           const std::function<Status(std::FILE*)>& write) {
  const std::string tmp = path + ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) {
    return MakeError(ErrorCode::kIo, "cannot write " + tmp + ": " + std::strerror(errno));
  }
  Status status = write(file);
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (status.ok() && !(flushed && closed)) {
    status = MakeError(ErrorCode::kIo, "cannot write " + tmp + ": " + std::strerror(errno));
  }
  if (!status.ok()) {
    std::remove(tmp.c_str());
    return status;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return MakeError(ErrorCode::kIo,
                     "cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
  }
  return {};
}

Status WriteStringAtomically(const std::string& path, const std::string& contents) {
  return WriteFileAtomically(path, [&](std::FILE* file) -> Status {
    if (!contents.empty() &&
        std::fwrite(contents.data(), 1, contents.size(), file) != contents.size()) {
      return MakeError(ErrorCode::kIo, "cannot write " + path + ": " + std::strerror(errno));
    }
    return {};
  });
}

}  // namespace nxtmap::app
