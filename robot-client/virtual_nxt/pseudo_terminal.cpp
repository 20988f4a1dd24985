#include "robot-client/virtual_nxt/pseudo_terminal.h"

#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "protocol/transport/descriptor_stream.h"

namespace nxtmap::nxt {

Result<std::unique_ptr<PseudoTerminal>> PseudoTerminal::Open() {
  int master_fd = -1;
  int slave_fd = -1;
  char name[256] = {};
  termios raw{};
  cfmakeraw(&raw);
  if (::openpty(&master_fd, &slave_fd, name, &raw, nullptr) != 0) {
    return MakeError(ErrorCode::kIo, std::string("cannot open a pseudo-terminal: ") +
                                         std::strerror(errno));
  }
  const std::string slave_path = name;
  auto master = transport::AdoptDescriptor(master_fd, "pty:" + slave_path);
  if (!master) {
    ::close(slave_fd);
    return master.error();
  }
  return std::unique_ptr<PseudoTerminal>(
      new PseudoTerminal(std::move(*master), slave_fd, slave_path));
}

PseudoTerminal::PseudoTerminal(std::unique_ptr<ByteStream> master, int slave_fd,
                               std::string slave_path)
    : master_(std::move(master)), slave_fd_(slave_fd), slave_path_(std::move(slave_path)) {}

PseudoTerminal::~PseudoTerminal() {
  master_->Close();
  if (slave_fd_ >= 0) ::close(slave_fd_);
}

}  // namespace nxtmap::nxt
