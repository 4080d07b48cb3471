// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A std::allocator for the engine's large buffers (traces of long runs, tens of MB), which
/// asks the kernel for transparent huge pages (2 MiB) where Linux offers them (madvise mode)
/// and keeps a few freed blocks for reuse.
///
/// Why: a freshly allocated buffer is faulted in page by page on first write. Under this
/// virtual machine's kernel copying an 18 MB trace into fresh 4 KiB pages (the copy-on-write of
/// a replayed 30-link, 10 s run, every drag frame that changes a contact) took 45 ms alone and
/// 40–80 ms per replay during a drag, of which the copy itself is 1.3 ms; into fresh huge pages
/// 2–26 ms (the kernel zeroes them), into a reused block the copy alone. Below kLargeBlockBytes
/// it is the plain operator new. A large block is rounded up to whole huge pages (≤ 2 MiB more;
/// glibc's aligned_alloc may reserve up to 2 MiB more address space for the alignment).

#include <cstddef>
#include <new>

namespace posturelab {

/// Blocks from this size on are 2 MiB-aligned and advised for huge pages [bytes].
inline constexpr std::size_t kLargeBlockBytes = std::size_t{4} << 20;
/// Freed large blocks kept for reuse at most, in all (the rest go back to the system) [bytes].
inline constexpr std::size_t kLargeBlockPoolBytes = std::size_t{160} << 20;

/// Allocates `bytes` (a large block as described above); throws std::bad_alloc.
void* allocateLargeBlock(std::size_t bytes);
/// Frees a block from allocateLargeBlock of the same `bytes`.
void freeLargeBlock(void* block, std::size_t bytes) noexcept;

/// Bytes held by freed large blocks kept for reuse (≤ kLargeBlockPoolBytes).
std::size_t pooledLargeBlockBytes();
/// Gives every kept block back to the system (tests; a long-lived process after big runs).
void releasePooledLargeBlocks();

/// std::allocator-compatible: every allocation goes through allocateLargeBlock.
template <class T>
struct LargeBlockAllocator {
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "small blocks come from the unaligned operator new");
  using value_type = T;
  LargeBlockAllocator() = default;
  template <class U>
  LargeBlockAllocator(const LargeBlockAllocator<U>&) noexcept {}
  T* allocate(std::size_t count) {
    if (count > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(allocateLargeBlock(count * sizeof(T)));
  }
  void deallocate(T* block, std::size_t count) noexcept { freeLargeBlock(block, count * sizeof(T)); }
  template <class U>
  bool operator==(const LargeBlockAllocator<U>&) const noexcept { return true; }
};

}  // namespace posturelab
