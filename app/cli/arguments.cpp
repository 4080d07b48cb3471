// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "engine/model/scene.hpp"

namespace posturelab::cli {

Result<double> parseNumber(const std::string& text, const std::string& what) {
  if (text.empty()) return fail(what + ": expected a number, got nothing");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE)
    return fail(what + ": expected a number, got '" + text + "'");
  if (!std::isfinite(value)) return fail(what + ": must be finite, got '" + text + "'");
  return value;
}

Result<Arguments> Arguments::parse(const std::vector<std::string>& words,
                                   const std::map<std::string, int>& valueCounts) {
  Arguments parsed;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    const bool looksLikeOption = word.size() > 2 && word.rfind("--", 0) == 0;
    if (!looksLikeOption) {
      parsed.positional_.push_back(word);
      continue;
    }
    const auto known = valueCounts.find(word);
    if (known == valueCounts.end()) return fail("unknown option " + word);
    if (parsed.has(word)) return fail("option " + word + " given twice");
    std::vector<std::string> values;
    for (int k = 0; k < known->second; ++k) {
      if (i + 1 >= words.size())
        return fail("option " + word + " needs " + std::to_string(known->second) + " value(s)");
      values.push_back(words[++i]);
    }
    parsed.values_[word] = std::move(values);
  }
  return parsed;
}

const std::vector<std::string>& Arguments::values(const std::string& option) const {
  static const std::vector<std::string> none;
  const auto it = values_.find(option);
  return it == values_.end() ? none : it->second;
}

Result<double> Arguments::number(const std::string& option, std::size_t index) const {
  const auto& given = values(option);
  if (index >= given.size()) return fail("missing " + option);
  return parseNumber(given[index], option);
}

Result<long long> Arguments::integer(const std::string& option, long long lo, long long hi) const {
  const auto& given = values(option);
  if (given.empty()) return fail("missing " + option);
  const std::string& text = given.front();
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    return fail(option + ": expected an integer, got '" + text + "'");
  if (value < lo || value > hi)
    return fail(option + ": must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                ", got " + text);
  return value;
}

Result<EqualLinkArm> equalLinkArm(const Arguments& args) {
  const auto links = args.integer("--links", 1, kMaxSceneLinks);
  if (!links) return fail(links.error());
  const auto linkLength = args.number("--link-length");
  if (!linkLength) return fail(linkLength.error());
  if (*linkLength <= 0.0)
    return fail("--link-length: must be positive, got " + args.values("--link-length").front());
  return EqualLinkArm{static_cast<int>(*links), *linkLength};
}

}  // namespace posturelab::cli
