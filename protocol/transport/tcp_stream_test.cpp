#include "protocol/transport/tcp_stream.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <vector>

#include "protocol/transport/testing/stream_test_support.h"
#include "protocol/transport/tcp_listener.h"

namespace nxtmap::transport {
namespace {

using std::chrono::milliseconds;
using testing::Stopwatch;

constexpr milliseconds kTimeout{300};
constexpr milliseconds kLong{5000};

TEST(TcpListenerTest, BindsPortZeroAndReportsThePortItGot) {
  auto listener = TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok()) << listener.error().ToString();
  const std::uint16_t port = (*listener)->LocalPort();
  EXPECT_NE(port, 0);
  EXPECT_EQ((*listener)->Describe(), "tcp-listen://127.0.0.1:" + std::to_string(port));
  EXPECT_TRUE((*listener)->IsOpen());
}

TEST(TcpListenerTest, StreamsDescribeTheirPeers) {
  auto listener = TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok());
  const std::uint16_t port = (*listener)->LocalPort();
  auto client = ConnectTcp("127.0.0.1", port, kLong);
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  auto server = (*listener)->Accept(kLong);
  ASSERT_TRUE(server.ok()) << server.error().ToString();
  EXPECT_EQ((*client)->Describe(), "tcp://127.0.0.1:" + std::to_string(port));
  EXPECT_EQ((*server)->Describe().rfind("tcp://127.0.0.1:", 0), 0u) << (*server)->Describe();
}

TEST(TcpListenerTest, AcceptWithNoClientTimesOut) {
  auto listener = TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok());
  const Stopwatch watch;
  auto accepted = (*listener)->Accept(kTimeout);
  ASSERT_FALSE(accepted.ok());
  EXPECT_EQ(accepted.error().code, ErrorCode::kTimeout);
  EXPECT_NE(accepted.error().message.find("no client within 300 ms"), std::string::npos);
  EXPECT_GE(watch.Elapsed(), kTimeout - milliseconds(5));
  EXPECT_LT(watch.Elapsed(), 2 * kTimeout);
  // Still listening afterwards.
  auto client = ConnectTcp("127.0.0.1", (*listener)->LocalPort(), kLong);
  ASSERT_TRUE(client.ok());
  EXPECT_TRUE((*listener)->Accept(kLong).ok());
}

TEST(TcpListenerTest, AcceptAfterCloseIsDisconnected) {
  auto listener = TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok());
  (*listener)->Close();
  EXPECT_FALSE((*listener)->IsOpen());
  auto accepted = (*listener)->Accept(kLong);
  ASSERT_FALSE(accepted.ok());
  EXPECT_EQ(accepted.error().code, ErrorCode::kDisconnected);
}

TEST(TcpListenerTest, BindingAPortInUseFailsNamingTheCause) {
  auto first = TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(first.ok());
  auto second = TcpListener::Bind("127.0.0.1", (*first)->LocalPort());
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.error().code, ErrorCode::kIo);
  EXPECT_NE(second.error().message.find("bind failed"), std::string::npos);
  EXPECT_NE(second.error().message.find("in use"), std::string::npos) << second.error().message;
}

TEST(TcpStreamTest, ConnectToAClosedPortIsRefused) {
  std::uint16_t port = 0;
  {
    auto listener = TcpListener::Bind("127.0.0.1", 0);
    ASSERT_TRUE(listener.ok());
    port = (*listener)->LocalPort();
  }
  const Stopwatch watch;
  auto client = ConnectTcp("127.0.0.1", port, kTimeout);
  ASSERT_FALSE(client.ok());
  EXPECT_EQ(client.error().code, ErrorCode::kIo);
  EXPECT_EQ(client.error().message, "tcp://127.0.0.1:" + std::to_string(port) +
                                        ": connection refused: nothing is listening there");
  EXPECT_LT(watch.Elapsed(), 2 * kTimeout);
}

TEST(TcpStreamTest, ConnectToAServerThatNeverAcceptsTimesOut) {
  // A listener with backlog 0 that nobody accepts on: once its queue is full the kernel
  // drops further SYNs, so the next connect hears nothing at all.
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(fd, 0), 0);
  socklen_t length = sizeof address;
  ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const std::uint16_t port = ntohs(address.sin_port);

  std::vector<std::unique_ptr<ByteStream>> queued;  // kept open to fill the queue
  bool timed_out = false;
  for (int i = 0; i < 8 && !timed_out; ++i) {
    const Stopwatch watch;
    auto client = ConnectTcp("127.0.0.1", port, kTimeout);
    EXPECT_LT(watch.Elapsed(), 2 * kTimeout);
    if (client.ok()) {
      queued.push_back(std::move(*client));
      continue;
    }
    EXPECT_EQ(client.error().code, ErrorCode::kTimeout) << client.error().ToString();
    EXPECT_NE(client.error().message.find("no connection within 300 ms"), std::string::npos);
    EXPECT_GE(watch.Elapsed(), kTimeout - milliseconds(5));
    timed_out = true;
  }
  EXPECT_TRUE(timed_out);
  ::close(fd);
}

TEST(TcpStreamTest, ConnectsByName) {
  auto listener = TcpListener::Bind("localhost", 0);
  ASSERT_TRUE(listener.ok()) << listener.error().ToString();
  auto client = ConnectTcp("localhost", (*listener)->LocalPort(), kLong);
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  EXPECT_EQ((*client)->Describe(), "tcp://localhost:" + std::to_string((*listener)->LocalPort()));
  auto server = (*listener)->Accept(kLong);
  ASSERT_TRUE(server.ok());
  ASSERT_TRUE((*client)->WriteAll(testing::Pattern(10), kLong).ok());
  EXPECT_EQ(testing::ReadExactly(**server, 10, kLong), testing::Pattern(10));
}

}  // namespace
}  // namespace nxtmap::transport
