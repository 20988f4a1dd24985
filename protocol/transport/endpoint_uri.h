#pragma once
// Where a link goes, written as a URI (protocol/transport/README.md lists the forms):
//   tcp://HOST:PORT                 connect to a TCP server (the simulated robot, a bridge)
//   tcp-listen://HOST:PORT          listen for one client on HOST:PORT (robot side; port 0:
//                                   the OS picks one, read it back with TcpListener::LocalPort)
//   serial:///dev/ttyX?baud=115200  a serial device, also /dev/rfcommN (baud defaults to 115200)
//   rfcomm://AA:BB:CC:DD:EE:FF/1    a Bluetooth RFCOMM socket (channel 1..30, default 1)
//   sim:WORLD                       the in-process simulated robot in world WORLD (a name or
//                                   a path); wired by the server, not opened as a transport.

#include <cstdint>
#include <string>
#include <string_view>

#include "common/result.h"
#include "protocol/transport/bluetooth_address.h"

namespace nxtmap::transport {

enum class EndpointKind { kTcp, kTcpListen, kSerial, kRfcomm, kSim };
const char* ToString(EndpointKind kind);

inline constexpr unsigned kDefaultBaud = 115200;
inline constexpr unsigned kDefaultRfcommChannel = 1;  // the NXT's serial port profile
inline constexpr unsigned kMaxRfcommChannel = 30;

// True for the rates a serial port can be set to (POSIX B50 .. Linux B4000000).
bool IsStandardBaud(unsigned baud);

// A parsed endpoint. Only the fields of its kind are meaningful; the others keep their
// defaults, so two equal URIs compare equal.
struct EndpointUri {
  EndpointKind kind = EndpointKind::kTcp;
  std::string host;                         // kTcp, kTcpListen: name or address (no brackets)
  std::uint16_t port = 0;                   // kTcp: 1..65535; kTcpListen: 0..65535
  std::string device;                       // kSerial: absolute device path
  unsigned baud = kDefaultBaud;             // kSerial
  BluetoothAddress bluetooth;               // kRfcomm
  unsigned channel = kDefaultRfcommChannel;  // kRfcomm
  std::string world;                        // kSim: world name or path

  // The canonical text; ParseEndpointUri(uri.ToString()) == uri. Serial always shows baud.
  std::string ToString() const;

  bool operator==(const EndpointUri&) const = default;
};

// Parses one of the forms above. Any other text is a kInvalidArgument whose message quotes
// the URI and names what is wrong: unknown scheme, missing host, missing port, port not a
// number or out of range, bad Bluetooth address, channel out of range, bad or non-standard
// baud, unknown parameter, missing device path or world.
Result<EndpointUri> ParseEndpointUri(std::string_view text);

}  // namespace nxtmap::transport
