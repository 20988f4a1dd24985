#include "server/mapping/parallel_for.h"

#include <gtest/gtest.h>

#include <vector>

namespace nxtmap {
namespace {

TEST(ParallelForTest, VisitsEveryIndexOnce) {
  for (int threads : {0, 1, 2, 3, 8}) {
    for (std::size_t count : {0u, 1u, 2u, 7u, 100u}) {
      std::vector<int> visits(count, 0);
      ParallelFor(count, threads, [&](std::size_t i) { ++visits[i]; });
      for (std::size_t i = 0; i < count; ++i) {
        ASSERT_EQ(visits[i], 1) << "threads " << threads << " count " << count << " i " << i;
      }
    }
  }
}

}  // namespace
}  // namespace nxtmap
