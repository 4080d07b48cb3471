// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/batch/sweep_spec.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace posturelab {
namespace {

/// The whole of `text` as a finite double, or nothing.
std::optional<double> exactNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

/// A number as the scene receives it: integral values as JSON integers.
SweepValue numberValue(double value) {
  SweepValue result;
  result.label = shortestNumberText(value);
  if (value == std::floor(value) && std::fabs(value) < 9007199254740992.0) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%lld", static_cast<long long>(value));
    result.json = buffer;
  } else {
    result.json = result.label;
  }
  return result;
}

/// A list item that is not a number: true/false as JSON booleans, anything else as a name.
SweepValue wordValue(const std::string& word) {
  if (word == "true" || word == "false") return {word, word};
  return {nlohmann::json(word).dump(), word};
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

Result<std::vector<SweepValue>> rangeValues(const std::string& spec) {
  const auto parts = split(spec, ':');
  if (parts.size() != 3 && parts.size() != 4)
    return fail("expected a:b:n or a:b:n:log, got '" + spec + "'");
  const auto a = exactNumber(parts[0]);
  const auto b = exactNumber(parts[1]);
  if (!a) return fail("range start '" + parts[0] + "' is not a finite number");
  if (!b) return fail("range end '" + parts[1] + "' is not a finite number");
  const auto count = exactNumber(parts[2]);
  if (!count || *count != std::floor(*count) || *count < 1 || *count > kMaxSweepAxisValues)
    return fail("range count '" + parts[2] + "' must be an integer in 1 … " +
                std::to_string(kMaxSweepAxisValues));
  const bool logarithmic = parts.size() == 4;
  if (logarithmic && parts[3] != "log") return fail("expected 'log' after a:b:n, got '" + parts[3] + "'");
  if (logarithmic && (*a <= 0.0 || *b <= 0.0))
    return fail("a logarithmic range needs a > 0 and b > 0, got " + parts[0] + ":" + parts[1]);
  const int n = static_cast<int>(*count);
  if (n == 1 && *a != *b) return fail("a range of 1 value needs a = b (got " + parts[0] + ":" + parts[1] + ")");
  std::vector<SweepValue> values;
  values.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    double v = *b;  // the last value is b exactly
    if (k < n - 1) {
      const double s = static_cast<double>(k) / static_cast<double>(n - 1);
      // v_k = a + (b − a)·s, or a·(b/a)^s = exp(ln a + (ln b − ln a)·s) in log spacing
      v = logarithmic ? (k == 0 ? *a : std::exp(std::log(*a) + (std::log(*b) - std::log(*a)) * s))
                      : *a + (*b - *a) * s;
    }
    values.push_back(numberValue(v));
  }
  return values;
}

Result<std::vector<SweepValue>> listValues(const std::string& spec) {
  std::vector<SweepValue> values;
  for (const std::string& item : split(spec, ',')) {
    if (item.empty()) return fail("empty value in the list '" + spec + "'");
    if (const auto number = exactNumber(item)) values.push_back(numberValue(*number));
    else values.push_back(wordValue(item));
  }
  if (values.size() > static_cast<std::size_t>(kMaxSweepAxisValues))
    return fail("at most " + std::to_string(kMaxSweepAxisValues) + " values per axis");
  return values;
}

}  // namespace

std::string shortestNumberText(double value) {
  char buffer[64];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, written.ptr);
}

Result<SweepAxis> parseSweepAxis(const std::string& pointer, const std::string& spec) {
  const std::string what = pointer + "=" + spec;
  if (pointer.empty() || pointer.front() != '/')
    return fail(what + ": POINTER must be a JSON pointer starting with '/' (e.g. /controller/kp)");
  try {
    (void)nlohmann::json::json_pointer(pointer);
  } catch (const nlohmann::json::exception&) {
    return fail(what + ": '" + pointer + "' is not a valid JSON pointer ('~' must be written ~0 or ~1)");
  }
  if (spec.empty()) return fail(what + ": no values after '='");
  auto values = spec.find(':') != std::string::npos ? rangeValues(spec) : listValues(spec);
  if (!values) return fail(what + ": " + values.error());
  return SweepAxis{pointer, std::move(values.value())};
}

Result<SweepAxis> parseSweepAxis(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) return fail("'" + text + "': expected POINTER=SPEC (e.g. /controller/kp=1:8:16)");
  return parseSweepAxis(text.substr(0, equals), text.substr(equals + 1));
}

Result<SweepAxis> sweepAxisOfNumbers(const std::string& pointer, const std::vector<double>& values) {
  if (values.empty()) return fail(pointer + ": no values");
  if (values.size() > static_cast<std::size_t>(kMaxSweepAxisValues))
    return fail(pointer + ": at most " + std::to_string(kMaxSweepAxisValues) + " values per axis");
  auto axis = parseSweepAxis(pointer, "0");  // checks the pointer
  if (!axis) return axis;
  axis->values.clear();
  for (double v : values) {
    if (!std::isfinite(v)) return fail(pointer + ": values must be finite (got " + shortestNumberText(v) + ")");
    axis->values.push_back(numberValue(v));
  }
  return axis;
}

}  // namespace posturelab
