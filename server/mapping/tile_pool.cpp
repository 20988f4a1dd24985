#include "server/mapping/tile_pool.h"

namespace nxtmap {

TilePool::~TilePool() {
  for (void* block : free_) ::operator delete(block);
}

void* TilePool::Allocate(std::size_t bytes) {
  {
    const std::lock_guard lock(mutex_);
    if (block_bytes_ == 0) block_bytes_ = bytes;
    if (bytes == block_bytes_ && !free_.empty()) {
      void* block = free_.back();
      free_.pop_back();
      return block;
    }
  }
  return ::operator new(bytes);
}

void TilePool::Deallocate(void* block, std::size_t bytes) noexcept {
  {
    const std::lock_guard lock(mutex_);
    if (bytes == block_bytes_) {
      try {
        free_.push_back(block);
        return;
      } catch (const std::bad_alloc&) {
        // No room to remember it: give it back to the heap.
      }
    }
  }
  ::operator delete(block);
}

std::size_t TilePool::FreeBlockCount() const {
  const std::lock_guard lock(mutex_);
  return free_.size();
}

}  // namespace nxtmap
