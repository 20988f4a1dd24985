#include "protocol/transport/endpoint_uri.h"

#include <gtest/gtest.h>

#include <string>

namespace nxtmap::transport {
namespace {

EndpointUri ParseOk(const std::string& text) {
  auto uri = ParseEndpointUri(text);
  EXPECT_TRUE(uri.ok()) << text << ": " << (uri.ok() ? "" : uri.error().ToString());
  return uri.ok() ? *uri : EndpointUri{};
}

// The error for `text`, which must be a kInvalidArgument quoting the URI.
std::string ParseError(const std::string& text) {
  auto uri = ParseEndpointUri(text);
  EXPECT_FALSE(uri.ok()) << text << " parsed as " << (uri.ok() ? uri->ToString() : "");
  if (uri.ok()) return "";
  EXPECT_EQ(uri.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(uri.error().message.find("'" + text + "'"), std::string::npos) << uri.error().message;
  return uri.error().message;
}

TEST(EndpointUriTest, ParsesTcpClient) {
  const EndpointUri uri = ParseOk("tcp://127.0.0.1:4711");
  EXPECT_EQ(uri.kind, EndpointKind::kTcp);
  EXPECT_EQ(uri.host, "127.0.0.1");
  EXPECT_EQ(uri.port, 4711);
  EXPECT_EQ(uri.ToString(), "tcp://127.0.0.1:4711");
  EXPECT_EQ(ParseOk("tcp://robot-sim.local:65535").host, "robot-sim.local");
  EXPECT_EQ(ParseOk("TCP://localhost:1").port, 1);
}

TEST(EndpointUriTest, ParsesBracketedIpv6) {
  const EndpointUri uri = ParseOk("tcp://[::1]:80");
  EXPECT_EQ(uri.host, "::1");
  EXPECT_EQ(uri.port, 80);
  EXPECT_EQ(uri.ToString(), "tcp://[::1]:80");
}

TEST(EndpointUriTest, ParsesTcpListenWithPortZero) {
  const EndpointUri uri = ParseOk("tcp-listen://0.0.0.0:0");
  EXPECT_EQ(uri.kind, EndpointKind::kTcpListen);
  EXPECT_EQ(uri.host, "0.0.0.0");
  EXPECT_EQ(uri.port, 0);
  EXPECT_EQ(uri.ToString(), "tcp-listen://0.0.0.0:0");
}

TEST(EndpointUriTest, ParsesSerialWithDefaultAndExplicitBaud) {
  const EndpointUri plain = ParseOk("serial:///dev/rfcomm0");
  EXPECT_EQ(plain.kind, EndpointKind::kSerial);
  EXPECT_EQ(plain.device, "/dev/rfcomm0");
  EXPECT_EQ(plain.baud, 115200u);
  EXPECT_EQ(plain.ToString(), "serial:///dev/rfcomm0?baud=115200");
  const EndpointUri slow = ParseOk("serial:///dev/ttyUSB0?baud=9600");
  EXPECT_EQ(slow.device, "/dev/ttyUSB0");
  EXPECT_EQ(slow.baud, 9600u);
  EXPECT_EQ(ParseOk("serial:///dev/ttyS1?baud=4000000").baud, 4000000u);
}

TEST(EndpointUriTest, ParsesRfcommWithDefaultAndExplicitChannel) {
  const EndpointUri uri = ParseOk("rfcomm://00:16:53:0a:0B:0c/3");
  EXPECT_EQ(uri.kind, EndpointKind::kRfcomm);
  EXPECT_EQ(uri.bluetooth.ToString(), "00:16:53:0A:0B:0C");
  EXPECT_EQ(uri.channel, 3u);
  EXPECT_EQ(uri.ToString(), "rfcomm://00:16:53:0A:0B:0C/3");
  EXPECT_EQ(ParseOk("rfcomm://00:16:53:0A:0B:0C").channel, 1u);
  EXPECT_EQ(ParseOk("rfcomm://00:16:53:0A:0B:0C/30").channel, 30u);
}

TEST(EndpointUriTest, ParsesSimWorld) {
  const EndpointUri named = ParseOk("sim:office");
  EXPECT_EQ(named.kind, EndpointKind::kSim);
  EXPECT_EQ(named.world, "office");
  EXPECT_EQ(named.ToString(), "sim:office");
  EXPECT_EQ(ParseOk("sim:worlds/two_rooms.yaml").world, "worlds/two_rooms.yaml");
}

TEST(EndpointUriTest, ToStringRoundTrips) {
  for (const char* text :
       {"tcp://10.0.0.2:4711", "tcp://[fe80::1]:9", "tcp-listen://127.0.0.1:0",
        "serial:///dev/pts/7?baud=57600", "rfcomm://AA:BB:CC:DD:EE:FF/1", "sim:maze"}) {
    const EndpointUri uri = ParseOk(text);
    EXPECT_EQ(uri.ToString(), text);
    EXPECT_EQ(ParseOk(uri.ToString()), uri);
  }
}

TEST(EndpointUriTest, RejectsUnknownOrMissingScheme) {
  EXPECT_NE(ParseError("udp://1.2.3.4:5").find("unknown scheme 'udp'"), std::string::npos);
  EXPECT_NE(ParseError("/dev/ttyUSB0").find("no scheme"), std::string::npos);
  EXPECT_NE(ParseError(":4711").find("no scheme"), std::string::npos);
  EXPECT_EQ(ParseEndpointUri("").error().message, "bad endpoint URI '': empty endpoint URI");
  EXPECT_NE(ParseError("tcp:127.0.0.1:80").find("expected 'tcp://'"), std::string::npos);
}

TEST(EndpointUriTest, RejectsBadTcpAuthority) {
  EXPECT_NE(ParseError("tcp://localhost").find("missing port"), std::string::npos);
  EXPECT_NE(ParseError("tcp://localhost:").find("missing port"), std::string::npos);
  EXPECT_NE(ParseError("tcp://:4711").find("missing host"), std::string::npos);
  EXPECT_NE(ParseError("tcp://host:http").find("port 'http' is not a number"), std::string::npos);
  EXPECT_NE(ParseError("tcp://host:-1").find("port '-1' is not a number"), std::string::npos);
  EXPECT_NE(ParseError("tcp://host:65536").find("port 65536 out of range (1..65535)"),
            std::string::npos);
  EXPECT_NE(ParseError("tcp://host:0").find("port 0 out of range (1..65535)"), std::string::npos);
  EXPECT_NE(ParseError("tcp-listen://host:70000").find("port 70000 out of range (0..65535)"),
            std::string::npos);
  EXPECT_NE(ParseError("tcp://host:80/path").find("unexpected '/path'"), std::string::npos);
  EXPECT_NE(ParseError("tcp://ho st:80").find("bad host 'ho st'"), std::string::npos);
  EXPECT_NE(ParseError("tcp://::1:80").find("IPv6 address in brackets"), std::string::npos);
  EXPECT_NE(ParseError("tcp://[::1:80").find("missing ']'"), std::string::npos);
  EXPECT_NE(ParseError("tcp://[::1]").find("missing port"), std::string::npos);
  EXPECT_NE(ParseError("tcp://[xyz]:80").find("bad IPv6 address 'xyz'"), std::string::npos);
}

TEST(EndpointUriTest, RejectsBadSerial) {
  EXPECT_NE(ParseError("serial://").find("missing device path"), std::string::npos);
  EXPECT_NE(ParseError("serial://ttyUSB0").find("'ttyUSB0' is not absolute"), std::string::npos);
  EXPECT_NE(ParseError("serial:///dev/ttyS0?baud=12345")
                .find("baud 12345 is not a standard rate"),
            std::string::npos);
  EXPECT_NE(ParseError("serial:///dev/ttyS0?baud=fast").find("baud 'fast' is not a number"),
            std::string::npos);
  EXPECT_NE(ParseError("serial:///dev/ttyS0?baud=").find("baud '' is not a number"),
            std::string::npos);
  EXPECT_NE(ParseError("serial:///dev/ttyS0?parity=even")
                .find("unknown serial parameter 'parity'"),
            std::string::npos);
  EXPECT_NE(ParseError("serial:///dev/ttyS0?baud=9600&x=1").find("unknown serial parameter 'x'"),
            std::string::npos);
}

TEST(EndpointUriTest, RejectsBadRfcomm) {
  EXPECT_NE(ParseError("rfcomm://").find("missing Bluetooth address"), std::string::npos);
  EXPECT_NE(ParseError("rfcomm://00:16:53:0A:0B/1").find("bad Bluetooth address '00:16:53:0A:0B'"),
            std::string::npos);
  EXPECT_NE(ParseError("rfcomm://00:16:53:0A:0B:0G/1").find("bad Bluetooth address"),
            std::string::npos);
  EXPECT_NE(ParseError("rfcomm://00:16:53:0A:0B:0C/0").find("RFCOMM channel 0 out of range (1..30)"),
            std::string::npos);
  EXPECT_NE(ParseError("rfcomm://00:16:53:0A:0B:0C/31").find("RFCOMM channel 31 out of range"),
            std::string::npos);
  EXPECT_NE(ParseError("rfcomm://00:16:53:0A:0B:0C/").find("missing RFCOMM channel"),
            std::string::npos);
  EXPECT_NE(ParseError("rfcomm://00:16:53:0A:0B:0C/one").find("channel 'one' is not a number"),
            std::string::npos);
}

TEST(EndpointUriTest, RejectsSimWithoutWorld) {
  EXPECT_NE(ParseError("sim:").find("missing world"), std::string::npos);
}

TEST(EndpointUriTest, StandardBaudsOnly) {
  EXPECT_TRUE(IsStandardBaud(9600));
  EXPECT_TRUE(IsStandardBaud(115200));
  EXPECT_TRUE(IsStandardBaud(921600));
  EXPECT_FALSE(IsStandardBaud(0));
  EXPECT_FALSE(IsStandardBaud(12345));
  EXPECT_FALSE(IsStandardBaud(4000001));
}

}  // namespace
}  // namespace nxtmap::transport
