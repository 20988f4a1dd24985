#include "protocol/transport/rfcomm_stream.h"

#include <sys/socket.h>

#include <bluetooth/bluetooth.h>
#include <bluetooth/rfcomm.h>

#include <cerrno>
#include <cstring>

#include "protocol/transport/asio_stream.h"
#include "protocol/transport/endpoint_uri.h"

namespace nxtmap::transport {

Result<std::unique_ptr<ByteStream>> ConnectRfcomm(const BluetoothAddress& address,
                                                  unsigned channel, Duration timeout) {
  namespace asio = detail::asio;
  using Protocol = asio::generic::stream_protocol;
  const std::string name = "rfcomm://" + address.ToString() + "/" + std::to_string(channel);
  if (channel < 1 || channel > kMaxRfcommChannel) {
    return MakeError(ErrorCode::kInvalidArgument,
                     name + ": RFCOMM channel " + std::to_string(channel) + " out of range (1..30)");
  }
  auto stream = std::make_unique<detail::AsioStream<Protocol::socket>>(name);
  Protocol::socket& socket = stream->stream();

  boost::system::error_code ec;
  socket.open(Protocol(AF_BLUETOOTH, BTPROTO_RFCOMM), ec);
  if (ec == asio::error::address_family_not_supported) {
    return MakeError(ErrorCode::kUnsupported, kNoBluetoothMessage);
  }
  if (ec) {
    return MakeError(ErrorCode::kIo, name + ": cannot open an RFCOMM socket: " + ec.message());
  }

  sockaddr_rc peer{};
  peer.rc_family = AF_BLUETOOTH;
  peer.rc_channel = static_cast<std::uint8_t>(channel);
  const auto bdaddr = address.ToBdaddr();
  static_assert(sizeof peer.rc_bdaddr == bdaddr.size());
  std::memcpy(&peer.rc_bdaddr, bdaddr.data(), bdaddr.size());
  const Protocol::endpoint endpoint(&peer, sizeof peer, BTPROTO_RFCOMM);

  bool done = false;
  socket.async_connect(endpoint, [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  const bool in_time = detail::RunWithDeadline(stream->io(), done, timeout, [&] {
    boost::system::error_code ignored;
    socket.cancel(ignored);
  });
  if (ec == asio::error::operation_aborted && !in_time) {
    return MakeError(ErrorCode::kTimeout, name + ": no connection within " +
                                              detail::FormatDuration(timeout) +
                                              " (robot off, out of range or not paired?)");
  }
  const bool host_down =
      ec.category() == boost::system::system_category() && ec.value() == EHOSTDOWN;
  if (host_down || ec == asio::error::host_unreachable) {
    return MakeError(ErrorCode::kIo,
                     name + ": device not reachable (switched on, in range, paired?): " +
                         ec.message());
  }
  if (ec == asio::error::connection_refused) {
    return MakeError(ErrorCode::kIo, name + ": device refused RFCOMM channel " +
                                         std::to_string(channel));
  }
  if (ec) return MakeError(ErrorCode::kIo, name + ": connect failed: " + ec.message());
  return std::unique_ptr<ByteStream>(std::move(stream));
}

}  // namespace nxtmap::transport
