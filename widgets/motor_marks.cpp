// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/motor_marks.hpp"

namespace posturelab::widgets {

TorqueLimitLines torqueLimitLines(const Scene& scene) {
  TorqueLimitLines lines;
  if (const auto limits = scene.torqueLimits(); limits && *limits && (*limits)->size() > 0) lines.limit = (*limits)->maxCoeff();
  if (scene.timing.profile == TimingProfile::TimeOptimal) lines.feedforwardLimit = scene.timing.torqueFraction * lines.limit;
  return lines;
}

std::vector<TimeInterval> saturatedIntervals(const Trace& trace) {
  std::vector<TimeInterval> out;
  if (!trace.hasSaturationColumn()) return out;
  const int column = trace.saturatedColumn();
  const int rows = trace.rows();
  int first = -1;  // first row of the open stretch
  for (int k = 0; k <= rows; ++k) {
    const bool saturated = k < rows && trace.value(k, column) > 0.0;
    if (saturated && first < 0) first = k;
    if (!saturated && first >= 0) {
      const double begin = trace.value(first, kColT);
      const double end = trace.value(k < rows ? k : rows - 1, kColT);
      if (end > begin) out.push_back({begin, end});
      first = -1;
    }
  }
  return out;
}

}  // namespace posturelab::widgets
