// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Result<T>: a value or a human-readable reason why there is none (C++20 has no std::expected).

#include <optional>
#include <string>
#include <utility>

namespace posturelab {

/// Marker for the failure branch of Result<T>: carries the one-line reason.
struct Failure {
  std::string message;  ///< one line, names what is wrong (a key, a link, a number)
};

/// Either a value of T or a Failure. Never both, never neither.
template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}                    // NOLINT: implicit by design
  Result(Failure failure) : error_(std::move(failure.message)) {}  // NOLINT: implicit by design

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
  const std::string& error() const { return error_; }

 private:
  std::optional<T> value_;
  std::string error_;
};

/// Shorthand: return fail("link 3: mass must be positive");
inline Failure fail(std::string message) { return Failure{std::move(message)}; }

}  // namespace posturelab
