#include "protocol/transport/serial_stream.h"

#include <cerrno>

#include "protocol/transport/asio_stream.h"
#include "protocol/transport/endpoint_uri.h"

namespace nxtmap::transport {

Result<std::unique_ptr<ByteStream>> OpenSerial(const std::string& device, unsigned baud) {
  namespace asio = detail::asio;
  using Port = asio::serial_port;
  using Base = asio::serial_port_base;
  const std::string name = "serial://" + device + "?baud=" + std::to_string(baud);
  if (!IsStandardBaud(baud)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     name + ": baud " + std::to_string(baud) + " is not a standard rate");
  }
  auto stream = std::make_unique<detail::AsioStream<Port>>(name);
  Port& port = stream->stream();

  // asio opens with O_RDWR | O_NONBLOCK | O_NOCTTY and applies cfmakeraw.
  boost::system::error_code ec;
  port.open(device, ec);
  if (ec) {
    const bool system = ec.category() == boost::system::system_category();
    if (system && ec.value() == ENOENT) {
      return MakeError(ErrorCode::kNotFound, name + ": no such device " + device);
    }
    if (system && ec.value() == ENOTTY) {  // open() already applies termios settings
      return MakeError(ErrorCode::kIo, name + ": " + device + " is not a serial device");
    }
    if (system && ec.value() == EACCES) {
      return MakeError(ErrorCode::kIo, name + ": permission denied opening " + device +
                                           " (is the user in group 'dialout'?)");
    }
    return MakeError(ErrorCode::kIo, name + ": cannot open " + device + ": " + ec.message());
  }
  if (port.set_option(Base::baud_rate(baud), ec); ec) {
    const bool not_tty = ec.category() == boost::system::system_category() && ec.value() == ENOTTY;
    if (not_tty) return MakeError(ErrorCode::kIo, name + ": " + device + " is not a serial device");
    return MakeError(ErrorCode::kInvalidArgument, name + ": " + device + " refused baud " +
                                                      std::to_string(baud) + ": " + ec.message());
  }
  const auto fail = [&](const char* what) {
    return MakeError(ErrorCode::kIo, name + ": cannot set " + what + ": " + ec.message());
  };
  if (port.set_option(Base::character_size(8), ec); ec) return fail("8 data bits");
  if (port.set_option(Base::parity(Base::parity::none), ec); ec) return fail("no parity");
  if (port.set_option(Base::stop_bits(Base::stop_bits::one), ec); ec) return fail("1 stop bit");
  if (port.set_option(Base::flow_control(Base::flow_control::none), ec); ec) {
    return fail("no flow control");
  }
  return std::unique_ptr<ByteStream>(std::move(stream));
}

}  // namespace nxtmap::transport
