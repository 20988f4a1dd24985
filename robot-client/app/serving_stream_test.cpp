#include "robot-client/app/serving_stream.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>

#include "common/memory_stream.h"

namespace nxtmap::robot {
namespace {

using namespace std::chrono_literals;

// A reader that loops to its deadline (as the NXT brick client does) gets the bytes it
// would get from the inner stream, and the hook runs again and again while it waits.
TEST(ServingStreamTest, AWaitIsSlicedWithTheHookBetweenSlices) {
  auto [brick, here] = MakeMemoryStreamPair("brick");
  ServingStream serving(std::move(here));
  int hooks = 0;
  serving.SetHook([&hooks] { ++hooks; });
  std::array<std::uint8_t, 8> buffer{};
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + 200ms;
  std::size_t got = 0;
  while (got == 0 && std::chrono::steady_clock::now() < deadline) {
    Result<std::size_t> n = serving.ReadSome(buffer, deadline - std::chrono::steady_clock::now());
    ASSERT_TRUE(n.ok());
    got = *n;
  }
  EXPECT_EQ(got, 0u);
  // About one hook a slice over the 200 ms wait.
  EXPECT_GE(hooks, 10);

  const std::array<std::uint8_t, 3> bytes{1, 2, 3};
  ASSERT_TRUE(brick->WriteAll(bytes, 1s).ok());
  Result<std::size_t> n = serving.ReadSome(buffer, 1s);
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(*n, 3u);
  EXPECT_EQ(buffer[2], 3);

  serving.SetHook(nullptr);
  const int before = hooks;
  (void)serving.ReadSome(buffer, 20ms);
  EXPECT_EQ(hooks, before);
}

}  // namespace
}  // namespace nxtmap::robot
