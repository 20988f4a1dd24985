#pragma once
// A pseudo-terminal for serving the virtual brick where a real one's Bluetooth serial port
// (/dev/rfcommN) would be: the brick owns the master side, a client opens the slave path
// as a serial device (transport::OpenSerial). The slave is set raw, and one slave
// descriptor stays open for the pty's life, so the master never sees a hang-up when a
// client closes its side and the next client can open it again.

#include <memory>
#include <string>

#include "common/byte_stream.h"
#include "common/result.h"

namespace nxtmap::nxt {

class PseudoTerminal {
 public:
  // Errors: kIo naming the cause (no ptys available).
  static Result<std::unique_ptr<PseudoTerminal>> Open();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  // The master side, described as "pty:/dev/pts/N".
  ByteStream& master() { return *master_; }
  // "/dev/pts/N".
  const std::string& slave_path() const { return slave_path_; }

 private:
  PseudoTerminal(std::unique_ptr<ByteStream> master, int slave_fd, std::string slave_path);
  std::unique_ptr<ByteStream> master_;
  int slave_fd_;
  std::string slave_path_;
};

}  // namespace nxtmap::nxt
