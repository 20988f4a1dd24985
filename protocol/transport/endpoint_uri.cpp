#include "protocol/transport/endpoint_uri.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

namespace nxtmap::transport {
namespace {

constexpr std::uint32_t kMaxPort = 65535;

// The rates asio's serial_port_base::baud_rate maps to termios speeds on Linux.
constexpr std::array<unsigned, 30> kStandardBauds = {
    50,     75,     110,    134,     150,     200,     300,     600,     1200,    1800,
    2400,   4800,   9600,   19200,   38400,   57600,   115200,  230400,  460800,  500000,
    576000, 921600, 1000000, 1152000, 1500000, 2000000, 2500000, 3000000, 3500000, 4000000};

std::string Lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Parses a decimal number with no sign, spaces or trailing characters.
bool ParseUnsigned(std::string_view text, std::uint32_t& value) {
  if (text.empty() || text.size() > 9) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool IsHostChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
}

class UriParser {
 public:
  explicit UriParser(std::string_view text) : text_(text) {}

  Result<EndpointUri> Parse() {
    if (text_.empty()) return Bad("empty endpoint URI");
    const std::size_t colon = text_.find(':');
    if (colon == std::string_view::npos || colon == 0) {
      return Bad("no scheme; expected " + std::string(kForms));
    }
    const std::string scheme = Lower(text_.substr(0, colon));
    std::string_view rest = text_.substr(colon + 1);
    if (scheme == "sim") return ParseSim(rest);
    if (scheme != "tcp" && scheme != "tcp-listen" && scheme != "serial" && scheme != "rfcomm") {
      return Bad("unknown scheme '" + scheme + "'; expected " + std::string(kForms));
    }
    if (rest.substr(0, 2) != "//") return Bad("expected '" + scheme + "://' after the scheme");
    rest.remove_prefix(2);
    if (scheme == "tcp") return ParseTcp(rest, EndpointKind::kTcp);
    if (scheme == "tcp-listen") return ParseTcp(rest, EndpointKind::kTcpListen);
    if (scheme == "serial") return ParseSerial(rest);
    return ParseRfcomm(rest);
  }

 private:
  static constexpr std::string_view kForms =
      "tcp://HOST:PORT, tcp-listen://HOST:PORT, serial:///dev/ttyX?baud=N, "
      "rfcomm://AA:BB:CC:DD:EE:FF/CHANNEL or sim:WORLD";

  Error Bad(const std::string& what) const {
    return MakeError(ErrorCode::kInvalidArgument,
                     "bad endpoint URI '" + std::string(text_) + "': " + what);
  }

  Result<EndpointUri> ParseTcp(std::string_view rest, EndpointKind kind) {
    const std::string form = kind == EndpointKind::kTcp ? "tcp://HOST:PORT"
                                                        : "tcp-listen://HOST:PORT";
    if (const std::size_t slash = rest.find_first_of("/?#"); slash != std::string_view::npos) {
      return Bad("unexpected '" + std::string(rest.substr(slash)) + "' after the port (expected " +
                 form + ")");
    }
    EndpointUri uri;
    uri.kind = kind;
    std::string_view port_text;
    bool has_port = false;
    if (!rest.empty() && rest.front() == '[') {  // [IPv6]:PORT
      const std::size_t close = rest.find(']');
      if (close == std::string_view::npos) return Bad("missing ']' after the IPv6 address");
      uri.host = std::string(rest.substr(1, close - 1));
      const std::string_view after = rest.substr(close + 1);
      if (!after.empty() && after.front() != ':') {
        return Bad("unexpected '" + std::string(after) + "' after the IPv6 address");
      }
      has_port = !after.empty();
      if (has_port) port_text = after.substr(1);
      const bool ipv6_chars = std::all_of(uri.host.begin(), uri.host.end(), [](char c) {
        return std::isxdigit(static_cast<unsigned char>(c)) || c == ':' || c == '.';
      });
      if (uri.host.empty() || !ipv6_chars) return Bad("bad IPv6 address '" + uri.host + "'");
    } else {
      const std::size_t colon = rest.rfind(':');
      has_port = colon != std::string_view::npos;
      uri.host = std::string(has_port ? rest.substr(0, colon) : rest);
      if (has_port) port_text = rest.substr(colon + 1);
      if (uri.host.empty()) return Bad("missing host (expected " + form + ")");
      if (uri.host.find(':') != std::string::npos) {
        return Bad("bad host '" + uri.host + "' (write an IPv6 address in brackets: [::1]:PORT)");
      }
      if (!std::all_of(uri.host.begin(), uri.host.end(), IsHostChar)) {
        return Bad("bad host '" + uri.host + "'");
      }
    }
    if (!has_port || port_text.empty()) return Bad("missing port (expected " + form + ")");
    std::uint32_t port = 0;
    if (!ParseUnsigned(port_text, port)) {
      return Bad("port '" + std::string(port_text) + "' is not a number");
    }
    const std::uint32_t min_port = kind == EndpointKind::kTcp ? 1 : 0;
    if (port < min_port || port > kMaxPort) {
      return Bad("port " + std::to_string(port) + " out of range (" + std::to_string(min_port) +
                 "..65535)");
    }
    uri.port = static_cast<std::uint16_t>(port);
    return uri;
  }

  Result<EndpointUri> ParseSerial(std::string_view rest) {
    EndpointUri uri;
    uri.kind = EndpointKind::kSerial;
    const std::size_t question = rest.find('?');
    const std::string_view path = rest.substr(0, question);
    if (path.empty()) return Bad("missing device path (expected serial:///dev/ttyX?baud=N)");
    if (path.front() != '/') {
      return Bad("device path '" + std::string(path) +
                 "' is not absolute (expected serial:///dev/ttyX?baud=N)");
    }
    uri.device = std::string(path);
    if (question == std::string_view::npos) return uri;
    std::string_view query = rest.substr(question + 1);
    while (true) {
      const std::size_t amp = query.find('&');
      const std::string_view param = query.substr(0, amp);
      const std::size_t eq = param.find('=');
      const std::string_view key = param.substr(0, eq);
      if (key != "baud") {
        return Bad("unknown serial parameter '" + std::string(key) + "' (only baud is supported)");
      }
      const std::string_view value =
          eq == std::string_view::npos ? std::string_view() : param.substr(eq + 1);
      std::uint32_t baud = 0;
      if (!ParseUnsigned(value, baud)) {
        return Bad("baud '" + std::string(value) + "' is not a number");
      }
      if (!IsStandardBaud(baud)) {
        return Bad("baud " + std::to_string(baud) +
                   " is not a standard rate (e.g. 9600, 57600, 115200, 230400)");
      }
      uri.baud = baud;
      if (amp == std::string_view::npos) break;
      query.remove_prefix(amp + 1);
    }
    return uri;
  }

  Result<EndpointUri> ParseRfcomm(std::string_view rest) {
    EndpointUri uri;
    uri.kind = EndpointKind::kRfcomm;
    const std::size_t slash = rest.find('/');
    if (rest.substr(0, slash).empty()) {
      return Bad("missing Bluetooth address (expected rfcomm://AA:BB:CC:DD:EE:FF/CHANNEL)");
    }
    auto address = ParseBluetoothAddress(rest.substr(0, slash));
    if (!address) return Bad(address.error().message);
    uri.bluetooth = *address;
    if (slash == std::string_view::npos) return uri;
    const std::string_view channel_text = rest.substr(slash + 1);
    if (channel_text.empty()) return Bad("missing RFCOMM channel after '/'");
    std::uint32_t channel = 0;
    if (!ParseUnsigned(channel_text, channel)) {
      return Bad("RFCOMM channel '" + std::string(channel_text) + "' is not a number");
    }
    if (channel < 1 || channel > kMaxRfcommChannel) {
      return Bad("RFCOMM channel " + std::to_string(channel) + " out of range (1..30)");
    }
    uri.channel = channel;
    return uri;
  }

  Result<EndpointUri> ParseSim(std::string_view rest) {
    if (rest.empty()) {
      return Bad("missing world (expected sim:WORLD, a world name or file path)");
    }
    EndpointUri uri;
    uri.kind = EndpointKind::kSim;
    uri.world = std::string(rest);
    return uri;
  }

  std::string_view text_;
};

std::string HostPort(const EndpointUri& uri) {
  const bool ipv6 = uri.host.find(':') != std::string::npos;
  return (ipv6 ? "[" + uri.host + "]" : uri.host) + ":" + std::to_string(uri.port);
}

}  // namespace

const char* ToString(EndpointKind kind) {
  switch (kind) {
    case EndpointKind::kTcp: return "tcp";
    case EndpointKind::kTcpListen: return "tcp-listen";
    case EndpointKind::kSerial: return "serial";
    case EndpointKind::kRfcomm: return "rfcomm";
    case EndpointKind::kSim: return "sim";
  }
  return "unknown";
}

bool IsStandardBaud(unsigned baud) {
  return std::find(kStandardBauds.begin(), kStandardBauds.end(), baud) != kStandardBauds.end();
}

std::string EndpointUri::ToString() const {
  switch (kind) {
    case EndpointKind::kTcp: return "tcp://" + HostPort(*this);
    case EndpointKind::kTcpListen: return "tcp-listen://" + HostPort(*this);
    case EndpointKind::kSerial: return "serial://" + device + "?baud=" + std::to_string(baud);
    case EndpointKind::kRfcomm:
      return "rfcomm://" + bluetooth.ToString() + "/" + std::to_string(channel);
    case EndpointKind::kSim: return "sim:" + world;
  }
  return "unknown:";
}

Result<EndpointUri> ParseEndpointUri(std::string_view text) { return UriParser(text).Parse(); }

}  // namespace nxtmap::transport
