// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: Eigen's heap guard, live in Release too. With EIGEN_RUNTIME_NO_MALLOC every
/// Eigen heap allocation first checks eigen_assert(is_malloc_allowed()); here eigen_assert
/// counts a failed check instead of asserting (NDEBUG would otherwise compile the check away).
/// A test switches the guard off over a window with
/// Eigen::internal::set_is_malloc_allowed(false) and compares failedEigenChecks before and
/// after. The engine is compiled with the guard too (engine/CMakeLists.txt), where a failed
/// check is an assertion: with asserts on (the asan preset) an Eigen allocation inside the
/// engine aborts the test.
///
/// Use, as the first lines of a test file (before every other include, so before any Eigen
/// header):
///     #define EIGEN_RUNTIME_NO_MALLOC
///     #include "support/eigen_malloc_guard.hpp"
/// The #define in the test file itself keeps that file out of the precompiled headers
/// (cmake/PrecompiledHeaders.cmake), which would include Eigen before this header.

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "#define EIGEN_RUNTIME_NO_MALLOC in the test file before including support/eigen_malloc_guard.hpp"
#endif
#if defined(EIGEN_WORLD_VERSION) || defined(eigen_assert)
#error "support/eigen_malloc_guard.hpp must come before every Eigen header (and the file outside the precompiled headers)"
#endif

#include <atomic>

namespace posturelab::testing {

/// How many eigen_assert checks of this translation unit failed so far (an Eigen heap
/// allocation while set_is_malloc_allowed(false) is one).
inline std::atomic<int> failedEigenChecks{0};

}  // namespace posturelab::testing

#define eigen_assert(x)                                      \
  do {                                                       \
    if (!(x)) ++::posturelab::testing::failedEigenChecks;    \
  } while (false)
#include <Eigen/Core>
