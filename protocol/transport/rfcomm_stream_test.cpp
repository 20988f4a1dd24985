#include "protocol/transport/rfcomm_stream.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "protocol/transport/testing/stream_test_support.h"

namespace nxtmap::transport {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kTimeout{300};

// Whether this kernel offers Bluetooth sockets at all (31 = AF_BLUETOOTH, 3 = RFCOMM).
bool KernelHasBluetooth() {
  const int fd = ::socket(31, SOCK_STREAM, 3);
  if (fd >= 0) ::close(fd);
  return fd >= 0 || errno != EAFNOSUPPORT;
}

TEST(RfcommStreamTest, ConnectFailsClearlyWithoutHardware) {
  auto address = ParseBluetoothAddress("00:16:53:0A:0B:0C");
  ASSERT_TRUE(address.ok());
  const testing::Stopwatch watch;
  auto stream = ConnectRfcomm(*address, 1, kTimeout);
  EXPECT_LT(watch.Elapsed(), 2 * kTimeout);
  ASSERT_FALSE(stream.ok()) << "connected to a Bluetooth device that should not be here";
  if (!KernelHasBluetooth()) {
    EXPECT_EQ(stream.error().code, ErrorCode::kUnsupported);
    EXPECT_EQ(stream.error().message,
              "Bluetooth RFCOMM is not available on this machine (kernel has no AF_BLUETOOTH)");
  } else {
    // A kernel with Bluetooth but no such device: a timeout or a connect error naming it.
    EXPECT_TRUE(stream.error().code == ErrorCode::kTimeout || stream.error().code == ErrorCode::kIo)
        << stream.error().ToString();
    EXPECT_NE(stream.error().message.find("rfcomm://00:16:53:0A:0B:0C/1"), std::string::npos);
  }
}

TEST(RfcommStreamTest, ChannelOutOfRangeIsRefusedBeforeAnySocket) {
  auto address = ParseBluetoothAddress("00:16:53:0A:0B:0C");
  ASSERT_TRUE(address.ok());
  for (unsigned channel : {0u, 31u}) {
    auto stream = ConnectRfcomm(*address, channel, kTimeout);
    ASSERT_FALSE(stream.ok());
    EXPECT_EQ(stream.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(stream.error().message.find("out of range (1..30)"), std::string::npos);
  }
}

}  // namespace
}  // namespace nxtmap::transport
