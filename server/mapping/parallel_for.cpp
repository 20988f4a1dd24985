#include "server/mapping/parallel_for.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace nxtmap {

void ParallelFor(std::size_t count, int thread_count,
                 const std::function<void(std::size_t)>& body) {
  const std::size_t threads =
      std::min<std::size_t>(count, static_cast<std::size_t>(std::max(thread_count, 1)));
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  // Contiguous chunks: chunk t is [count * t / threads, count * (t + 1) / threads).
  const auto run_chunk = [&](std::size_t t) {
    const std::size_t begin = count * t / threads, end = count * (t + 1) / threads;
    for (std::size_t i = begin; i < end; ++i) body(i);
  };
  std::vector<std::jthread> workers;
  workers.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(run_chunk, t);
  run_chunk(0);
}

}  // namespace nxtmap
