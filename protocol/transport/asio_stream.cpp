#include "protocol/transport/asio_stream.h"

#include <cerrno>

namespace nxtmap::transport::detail {

bool IsDisconnect(const boost::system::error_code& ec) {
  namespace error = asio::error;
  if (ec == error::eof || ec == error::connection_reset || ec == error::broken_pipe ||
      ec == error::connection_aborted || ec == error::not_connected || ec == error::shut_down) {
    return true;
  }
  return ec.category() == boost::system::system_category() &&
         (ec.value() == EIO || ec.value() == EHOSTDOWN || ec.value() == ENXIO);
}

Error IoError(const std::string& name, const char* what, const boost::system::error_code& ec) {
  if (IsDisconnect(ec)) {
    const std::string why = ec == asio::error::eof ? "peer closed the connection" : ec.message();
    return MakeError(ErrorCode::kDisconnected, name + ": " + what + ": " + why);
  }
  return MakeError(ErrorCode::kIo, name + ": " + what + " failed: " + ec.message());
}

std::string FormatDuration(Duration d) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
}

}  // namespace nxtmap::transport::detail
