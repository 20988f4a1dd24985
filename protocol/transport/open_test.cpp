#include "protocol/transport/open.h"

#include <gtest/gtest.h>

#include "protocol/transport/testing/stream_test_support.h"

namespace nxtmap::transport {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kLong{5000};

EndpointUri Uri(const std::string& text) {
  auto uri = ParseEndpointUri(text);
  EXPECT_TRUE(uri.ok()) << uri.error().ToString();
  return uri.ok() ? *uri : EndpointUri{};
}

TEST(OpenTest, ListenAndOpenTcpUris) {
  auto listener = Listen(Uri("tcp-listen://127.0.0.1:0"));
  ASSERT_TRUE(listener.ok()) << listener.error().ToString();
  const std::string port = std::to_string((*listener)->LocalPort());
  auto client = Open(Uri("tcp://127.0.0.1:" + port), kLong);
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  auto server = (*listener)->Accept(kLong);
  ASSERT_TRUE(server.ok());
  ASSERT_TRUE((*server)->WriteAll(testing::Pattern(300), kLong).ok());
  EXPECT_EQ(testing::ReadExactly(**client, 300, kLong), testing::Pattern(300));
}

TEST(OpenTest, ListenTakesATcpUriAsTheAddressToBind) {
  std::uint16_t port = 0;
  {
    auto probe = TcpListener::Bind("127.0.0.1", 0);
    ASSERT_TRUE(probe.ok());
    port = (*probe)->LocalPort();
  }
  auto listener = Listen(Uri("tcp://127.0.0.1:" + std::to_string(port)));
  ASSERT_TRUE(listener.ok()) << listener.error().ToString();
  EXPECT_EQ((*listener)->LocalPort(), port);
}

TEST(OpenTest, OpensSerialUrisAndReportsMissingDevices) {
  auto stream = Open(Uri("serial:///dev/nxtmap-no-such-tty?baud=9600"), kLong);
  ASSERT_FALSE(stream.ok());
  EXPECT_EQ(stream.error().code, ErrorCode::kNotFound);
  EXPECT_NE(stream.error().message.find("no such device /dev/nxtmap-no-such-tty"),
            std::string::npos);
}

TEST(OpenTest, OpensRfcommUris) {
  auto stream = Open(Uri("rfcomm://00:16:53:0A:0B:0C/1"), milliseconds(300));
  ASSERT_FALSE(stream.ok());  // no Bluetooth device here; rfcomm_stream_test checks the error
  EXPECT_TRUE(stream.error().code == ErrorCode::kUnsupported ||
              stream.error().code == ErrorCode::kTimeout || stream.error().code == ErrorCode::kIo);
}

TEST(OpenTest, RefusesListeningAndSimulatedEndpoints) {
  auto listen = Open(Uri("tcp-listen://0.0.0.0:4711"), kLong);
  ASSERT_FALSE(listen.ok());
  EXPECT_EQ(listen.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(listen.error().message,
            "tcp-listen://0.0.0.0:4711 is a listening endpoint: use Listen(), not Open()");
  auto sim = Open(Uri("sim:office"), kLong);
  ASSERT_FALSE(sim.ok());
  EXPECT_EQ(sim.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(sim.error().message,
            "sim:office: the simulated robot is wired in process by the server, not opened as a "
            "transport");
}

TEST(OpenTest, ListenRefusesNonTcpUris) {
  auto listener = Listen(Uri("serial:///dev/ttyS0"));
  ASSERT_FALSE(listener.ok());
  EXPECT_EQ(listener.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(listener.error().message.find("cannot listen"), std::string::npos);
}

}  // namespace
}  // namespace nxtmap::transport
