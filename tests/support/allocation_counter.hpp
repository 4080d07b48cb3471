// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: every C++ heap allocation of the process counted (the global operator new
/// replaced), so that a test can check that a window of its run allocates nothing
/// (std::vector and friends in the engine; Eigen allocates with malloc, which only
/// support/eigen_malloc_guard.hpp sees).
///
/// Header-only, and it defines the replacement: include it in exactly one translation unit of
/// a test executable (every tests/**/test_*.cpp is one); a second one fails to link
/// (operator new defined twice).

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace posturelab::testing {

/// How many times operator new was called in this process so far.
inline std::atomic<long> heapAllocations{0};

}  // namespace posturelab::testing

// Counts, then allocates as the default does (new[] and the nothrow forms call this one).
void* operator new(std::size_t size) {
  ++posturelab::testing::heapAllocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
