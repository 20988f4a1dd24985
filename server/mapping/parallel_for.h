#pragma once
// The mapping core's only threads (docs/style.md "Threading stays at the edges"): a blocking
// parallel loop over [0, count) in contiguous chunks, one per thread. Each index must touch
// only its own data, so the result does not depend on the number of threads.

#include <cstddef>
#include <functional>

namespace nxtmap {

// Calls body(i) once for every i in [0, count), on min(thread_count, count) threads (the
// caller's thread is one of them; thread_count <= 1 runs inline). Returns when all are done.
void ParallelFor(std::size_t count, int thread_count, const std::function<void(std::size_t)>& body);

}  // namespace nxtmap
