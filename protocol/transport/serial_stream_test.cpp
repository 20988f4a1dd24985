#include "protocol/transport/serial_stream.h"

#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include "protocol/transport/descriptor_stream.h"
#include "protocol/transport/testing/stream_test_support.h"

namespace nxtmap::transport {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kLong{5000};

// A pty pair: the slave opened as a serial port, the master adopted as the "line".
struct Pty {
  std::string name;
  std::unique_ptr<ByteStream> serial, line;
};

Pty OpenPty(unsigned baud) {
  int master = -1, slave = -1;
  char name[256] = {};
  EXPECT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  Pty pty{name, nullptr, nullptr};
  auto serial = OpenSerial(name, baud);
  EXPECT_TRUE(serial.ok()) << serial.error().ToString();
  ::close(slave);
  auto line = AdoptDescriptor(master, "pty-master");
  EXPECT_TRUE(line.ok());
  if (serial.ok()) pty.serial = std::move(*serial);
  if (line.ok()) pty.line = std::move(*line);
  return pty;
}

TEST(SerialStreamTest, OpensAPtyAtAStandardRateAndDescribesIt) {
  Pty pty = OpenPty(9600);
  ASSERT_TRUE(pty.serial && pty.line);
  EXPECT_EQ(pty.serial->Describe(), "serial://" + pty.name + "?baud=9600");
  // Raw mode: line-discipline bytes (CR, LF, ^C, XON, XOFF, DEL, NUL) pass unchanged.
  const std::vector<std::uint8_t> special{0x0D, 0x0A, 0x03, 0x11, 0x13, 0x7F, 0x00, 0x7E, 0x04};
  ASSERT_TRUE(pty.line->WriteAll(special, kLong).ok());
  EXPECT_EQ(testing::ReadExactly(*pty.serial, special.size(), kLong), special);
  ASSERT_TRUE(pty.serial->WriteAll(special, kLong).ok());
  EXPECT_EQ(testing::ReadExactly(*pty.line, special.size(), kLong), special);
}

TEST(SerialStreamTest, LineSideSeesTheSerialSideCloseAsDisconnected) {
  Pty pty = OpenPty(115200);
  ASSERT_TRUE(pty.serial && pty.line);
  pty.serial->Close();
  std::uint8_t buffer[8];
  const testing::Stopwatch watch;
  auto r = pty.line->ReadSome(buffer, kLong);  // EIO on the master
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDisconnected) << r.error().ToString();
  EXPECT_LT(watch.Elapsed(), milliseconds(1000));
}

TEST(SerialStreamTest, MissingDeviceIsNotFound) {
  auto serial = OpenSerial("/dev/nxtmap-no-such-tty", 115200);
  ASSERT_FALSE(serial.ok());
  EXPECT_EQ(serial.error().code, ErrorCode::kNotFound);
  EXPECT_EQ(serial.error().message,
            "serial:///dev/nxtmap-no-such-tty?baud=115200: no such device "
            "/dev/nxtmap-no-such-tty");
}

TEST(SerialStreamTest, NonTerminalDeviceIsRefused) {
  auto serial = OpenSerial("/dev/null", 115200);
  ASSERT_FALSE(serial.ok());
  EXPECT_EQ(serial.error().code, ErrorCode::kIo);
  EXPECT_EQ(serial.error().message, "serial:///dev/null?baud=115200: /dev/null is not a serial device");
}

TEST(SerialStreamTest, NonStandardBaudIsRefused) {
  auto serial = OpenSerial("/dev/null", 12345);
  ASSERT_FALSE(serial.ok());
  EXPECT_EQ(serial.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(serial.error().message.find("baud 12345 is not a standard rate"), std::string::npos);
}

}  // namespace
}  // namespace nxtmap::transport
