// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/tip_path_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace posturelab {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

/// One finite number filling the whole field, or nothing.
bool parseNumber(const std::string& field, double& value) {
  const std::string text = trim(field);
  if (text.empty()) return false;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

}  // namespace

Result<std::vector<Eigen::Vector2d>> parseTipPathCsv(const std::string& input) {
  std::string text = input;
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  std::istringstream lines(text);
  std::string line;
  int lineNumber = 0;
  bool header = false;
  std::vector<Eigen::Vector2d> points;
  while (std::getline(lines, line)) {
    ++lineNumber;
    if (trim(line).empty()) continue;
    const auto comma = line.find(',');
    const std::string first = comma == std::string::npos ? line : line.substr(0, comma);
    const std::string second = comma == std::string::npos ? std::string() : line.substr(comma + 1);
    if (!header) {
      if (comma == std::string::npos || trim(first) != "x" || trim(second) != "y")
        return fail("line " + std::to_string(lineNumber) + ": the header must be 'x,y' (got '" + trim(line) + "')");
      header = true;
      continue;
    }
    if (comma == std::string::npos || second.find(',') != std::string::npos)
      return fail("line " + std::to_string(lineNumber) + ": needs exactly two values x,y (got '" + trim(line) + "')");
    Eigen::Vector2d point;
    if (!parseNumber(first, point.x()))
      return fail("line " + std::to_string(lineNumber) + ": x is not a finite number (got '" + trim(first) + "')");
    if (!parseNumber(second, point.y()))
      return fail("line " + std::to_string(lineNumber) + ": y is not a finite number (got '" + trim(second) + "')");
    points.push_back(point);
  }
  if (!header) return fail("empty file: the header must be 'x,y'");
  if (points.size() < 2)
    return fail("needs at least 2 tip positions after the header (got " + std::to_string(points.size()) + ")");
  return points;
}

Result<std::vector<Eigen::Vector2d>> loadTipPathCsv(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return fail(FailureKind::Io, path + ": cannot open the tip path file");
  std::ostringstream content;
  content << file.rdbuf();
  if (file.bad()) return fail(FailureKind::Io, path + ": cannot read the tip path file");
  auto points = parseTipPathCsv(content.str());
  if (!points) return fail(path + ": " + points.error());
  return points;
}

}  // namespace posturelab
