#pragma once
// A free list of tile blocks shared by the grids of one particle set (OccupancyGrid's
// copy-on-write storage). Each sweep clones about as many tiles as the resampling before it
// released; through the pool the clones reuse those blocks instead of going back to the
// heap, which would return the memory to the system and fault it in again, page by page.
// Thread-safe: maps are updated on ParallelFor's threads, and a tile is freed by whichever
// copy drops it last.

#include <cstddef>
#include <memory>
#include <mutex>
#include <new>
#include <vector>

namespace nxtmap {

class TilePool {
 public:
  TilePool() = default;
  TilePool(const TilePool&) = delete;
  TilePool& operator=(const TilePool&) = delete;
  ~TilePool();

  // A block of `bytes` (every block of a pool has the size of its first).
  void* Allocate(std::size_t bytes);
  void Deallocate(void* block, std::size_t bytes) noexcept;

  // Blocks waiting for reuse (for tests and memory reports).
  std::size_t FreeBlockCount() const;

 private:
  mutable std::mutex mutex_;
  std::size_t block_bytes_ = 0;
  std::vector<void*> free_;
};

// The allocator of std::allocate_shared for pooled tiles: the tile and its reference
// counts come from one pool block. It keeps the pool alive as long as a tile of it lives
// (a grid's copy can outlive the particle set, e.g. in a snapshot).
template <typename T>
struct TilePoolAllocator {
  using value_type = T;
  explicit TilePoolAllocator(std::shared_ptr<TilePool> p) : pool(std::move(p)) {}
  template <typename U>
  TilePoolAllocator(const TilePoolAllocator<U>& other) : pool(other.pool) {}  // NOLINT: rebinding

  T* allocate(std::size_t n) {
    if (n != 1) return static_cast<T*>(::operator new(n * sizeof(T)));
    return static_cast<T*>(pool->Allocate(sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n != 1) {
      ::operator delete(p);
      return;
    }
    pool->Deallocate(p, sizeof(T));
  }
  template <typename U>
  bool operator==(const TilePoolAllocator<U>& other) const {
    return pool == other.pool;
  }

  std::shared_ptr<TilePool> pool;
};

}  // namespace nxtmap
