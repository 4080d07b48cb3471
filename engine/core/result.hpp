// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Result<T>: a value, or a Failure saying why there is none: what kind of failure it is (for
/// programs: the GUI's dialog, the command line's exit code) and one line for a person (C++20
/// has no std::expected).

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace posturelab {

/// What kind of failure a Failure is: what a program decides by, never the message's wording.
enum class FailureKind {
  InvalidInput,  ///< the scene, a file's content or an argument is not valid (nothing was run)
  Memory,        ///< the work would not fit its memory budget, or the machine ran out of memory
  Io,            ///< a file or folder could not be read or written
  Cancelled,     ///< stopped by the user (a cancel flag, Ctrl+C)
  Infeasible,    ///< a valid question without an answer: a target out of reach, no path found
  Diverged,      ///< the numbers left every finite bound
  Busy,          ///< another process is writing the same output (engine/core/folder_lock.hpp)
};

/// "invalid input", "memory", "i/o", "cancelled", "infeasible", "diverged", "busy".
std::string_view toString(FailureKind kind);

/// Why there is no value: its kind and one line that names what is wrong (a key, a link, a number).
struct Failure {
  std::string message;  ///< one line, names what is wrong (a key, a link, a number)
  FailureKind kind = FailureKind::InvalidInput;
};

/// Either a value of T or a Failure. Never both, never neither.
template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}                // NOLINT: implicit by design
  Result(Failure failure) : failure_(std::move(failure)) {}    // NOLINT: implicit by design

  [[nodiscard]] bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  /// The value; only valid when ok().
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  /// The reason there is no value; empty when ok().
  const std::string& error() const { return failure_.message; }
  /// The kind of failure; only meaningful when !ok().
  FailureKind errorKind() const { return failure_.kind; }
  /// The failure (kind and message), to pass on unchanged; only meaningful when !ok().
  const Failure& failure() const { return failure_; }

 private:
  std::optional<T> value_;
  Failure failure_;
};

/// Shorthand: return fail("link 3: mass must be positive"); (an invalid input).
inline Failure fail(std::string message) { return Failure{std::move(message), FailureKind::InvalidInput}; }
/// A failure of a given kind: return fail(FailureKind::Io, "cannot write " + path);
inline Failure fail(FailureKind kind, std::string message) { return Failure{std::move(message), kind}; }

}  // namespace posturelab
