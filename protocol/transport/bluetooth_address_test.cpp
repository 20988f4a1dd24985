#include "protocol/transport/bluetooth_address.h"

#include <bluetooth/bluetooth.h>
#include <gtest/gtest.h>

#include <cstring>

namespace nxtmap::transport {
namespace {

TEST(BluetoothAddressTest, ParsesEitherCaseAndPrintsUpperCase) {
  auto address = ParseBluetoothAddress("00:16:53:0a:Bb:fF");
  ASSERT_TRUE(address.ok());
  const std::array<std::uint8_t, 6> expected{0x00, 0x16, 0x53, 0x0A, 0xBB, 0xFF};
  EXPECT_EQ(address->bytes, expected);
  EXPECT_EQ(address->ToString(), "00:16:53:0A:BB:FF");
}

TEST(BluetoothAddressTest, BdaddrOrderMatchesBlueZStr2ba) {
  const char* text = "00:16:53:0A:0B:0C";
  auto address = ParseBluetoothAddress(text);
  ASSERT_TRUE(address.ok());
  bdaddr_t bluez{};
  ASSERT_EQ(str2ba(text, &bluez), 0);
  const auto ours = address->ToBdaddr();
  static_assert(sizeof bluez == 6);
  EXPECT_EQ(std::memcmp(&bluez, ours.data(), ours.size()), 0);
  EXPECT_EQ(ours[0], 0x0C);  // least significant byte first
}

TEST(BluetoothAddressTest, RejectsMalformedAddresses) {
  for (const char* text : {"", "00:16:53:0A:0B", "00:16:53:0A:0B:0C:0D", "00-16-53-0A-0B-0C",
                           "0016530A0B0C", "00:16:53:0A:0B:0G", "0:016:53:0A:0B:0C",
                           " 0:16:53:0A:0B:0C"}) {
    auto address = ParseBluetoothAddress(text);
    ASSERT_FALSE(address.ok()) << text;
    EXPECT_EQ(address.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(address.error().message,
              "bad Bluetooth address '" + std::string(text) +
                  "' (expected six hex pairs like 00:16:53:0A:0B:0C)");
  }
}

}  // namespace
}  // namespace nxtmap::transport
