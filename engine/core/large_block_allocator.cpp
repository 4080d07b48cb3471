// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/large_block_allocator.hpp"

#include <cstdlib>
#include <mutex>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace posturelab {
namespace {

/// A transparent huge page on x86-64 (and on arm64 with 4 KiB base pages) [bytes].
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// The size a large block really has: whole huge pages [bytes] (allocateLargeBlock refuses a
/// size for which this overflows, so every block it gave out rounds safely).
std::size_t roundedSize(std::size_t bytes) { return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes; }

/// Freed large blocks kept for the next request of the same size, up to kLargeBlockPoolBytes:
/// a drag replays every controller's run each frame, and each replay that changes a contact
/// column copies its trace into a new block of the size the previous frame just freed. Reusing
/// that block skips the page faults and the kernel's zeroing of fresh pages.
class BlockPool {
 public:
  /// Room for every block the budget can hold, so that keep() never allocates (it runs in a
  /// noexcept deallocation).
  BlockPool() { blocks_.reserve(kLargeBlockPoolBytes / kLargeBlockBytes + 1); }
  void* take(std::size_t rounded) {
    const std::lock_guard lock(mutex_);
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      if (blocks_[k].first != rounded) continue;
      void* block = blocks_[k].second;
      blocks_[k] = blocks_.back();
      blocks_.pop_back();
      pooled_ -= rounded;
      return block;
    }
    return nullptr;
  }
  /// False when the pool is full (the caller frees the block).
  bool keep(void* block, std::size_t rounded) {
    const std::lock_guard lock(mutex_);
    if (pooled_ + rounded > kLargeBlockPoolBytes || blocks_.size() == blocks_.capacity()) return false;
    blocks_.emplace_back(rounded, block);
    pooled_ += rounded;
    return true;
  }
  std::size_t pooled() {
    const std::lock_guard lock(mutex_);
    return pooled_;
  }
  void release() {
    const std::lock_guard lock(mutex_);
    for (const auto& [size, block] : blocks_) std::free(block);
    blocks_.clear();
    pooled_ = 0;
  }

 private:
  std::mutex mutex_;
  std::vector<std::pair<std::size_t, void*>> blocks_;
  std::size_t pooled_ = 0;
};

/// Never destroyed: a trace may be freed during static destruction (a worker thread's result,
/// a Python object at interpreter exit), after a function-local static pool would be gone. What
/// it holds at exit stays reachable, so a leak checker does not report it.
BlockPool& pool() {
  static BlockPool* const blocks = new BlockPool;
  return *blocks;
}

}  // namespace

std::size_t pooledLargeBlockBytes() { return pool().pooled(); }

void releasePooledLargeBlocks() { pool().release(); }

void* allocateLargeBlock(std::size_t bytes) {
  if (bytes >= kLargeBlockBytes) {
    if (bytes > static_cast<std::size_t>(-1) - kHugePageBytes) throw std::bad_alloc();
    const std::size_t rounded = roundedSize(bytes);
    if (void* reused = pool().take(rounded)) return reused;
    // Whole huge pages, aligned to one, so that the kernel can back all of it with them.
    void* block = std::aligned_alloc(kHugePageBytes, rounded);
    if (block == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // Advice only: where huge pages are off or unavailable it fails or does nothing.
    static_cast<void>(madvise(block, rounded, MADV_HUGEPAGE));
#endif
    return block;
  }
  return ::operator new(bytes);
}

void freeLargeBlock(void* block, std::size_t bytes) noexcept {
  if (bytes >= kLargeBlockBytes) {
    if (!pool().keep(block, roundedSize(bytes))) std::free(block);
    return;
  }
  ::operator delete(block, bytes);
}

}  // namespace posturelab
