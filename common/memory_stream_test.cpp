#include "common/memory_stream.h"

#include <gtest/gtest.h>

#include <array>
#include <thread>

namespace nxtmap {
namespace {

using namespace std::chrono_literals;

TEST(MemoryStreamTest, BytesCrossBothWays) {
  auto [a, b] = MakeMemoryStreamPair();
  const std::array<std::uint8_t, 3> msg{1, 2, 3};
  ASSERT_TRUE(a->WriteAll(msg, 10ms).ok());
  std::array<std::uint8_t, 8> buf{};
  auto n = b->ReadSome(buf, 10ms);
  ASSERT_TRUE(n.ok());
  ASSERT_EQ(*n, 3u);
  EXPECT_EQ(buf[2], 3);
  ASSERT_TRUE(b->WriteAll(std::span(msg).first(1), 10ms).ok());
  EXPECT_EQ(*a->ReadSome(buf, 10ms), 1u);
}

TEST(MemoryStreamTest, TimeoutReturnsZeroAndCloseDisconnects) {
  auto [a, b] = MakeMemoryStreamPair();
  std::array<std::uint8_t, 8> buf{};
  EXPECT_EQ(*b->ReadSome(buf, 5ms), 0u);
  std::thread closer([&] {
    std::this_thread::sleep_for(10ms);
    a->Close();
  });
  auto r = b->ReadSome(buf, 2s);
  closer.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDisconnected);
  EXPECT_FALSE(b->WriteAll(std::span(buf).first(1), 5ms).ok());
}

}  // namespace
}  // namespace nxtmap
