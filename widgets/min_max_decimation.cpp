// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/min_max_decimation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace posturelab::widgets {

DecimatedSeries decimateMinMax(const QVector<double>& t, const QVector<double>& v, int columns) {
  const qsizetype count = t.size();
  const auto unchanged = [&] { return DecimatedSeries{t, v}; };
  if (columns < 1 || v.size() != count || count <= 4 * static_cast<qsizetype>(columns)) return unchanged();
  for (qsizetype k = 0; k < count; ++k)
    if (!std::isfinite(t[k]) || !std::isfinite(v[k])) return unchanged();
  const double t0 = t.front();
  const double span = t.back() - t0;
  if (!(span > 0.0)) return unchanged();

  DecimatedSeries out;
  out.t.reserve(4 * static_cast<qsizetype>(columns));
  out.v.reserve(4 * static_cast<qsizetype>(columns));
  // Span c holds the samples with c = floor((t − t_0)/(t_K−1 − t_0) · columns), the last in the last span.
  const auto spanOf = [&](double key) {
    return std::min(columns - 1, static_cast<int>(std::floor((key - t0) / span * columns)));
  };
  qsizetype first = 0;
  while (first < count) {
    const int c = spanOf(t[first]);
    qsizetype last = first, lowest = first, highest = first;
    while (last + 1 < count && spanOf(t[last + 1]) == c) {
      ++last;
      if (v[last] < v[lowest]) lowest = last;
      if (v[last] > v[highest]) highest = last;
    }
    std::array<qsizetype, 4> kept{first, lowest, highest, last};
    std::sort(kept.begin(), kept.end());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (i > 0 && kept[i] == kept[i - 1]) continue;
      out.t.push_back(t[kept[i]]);
      out.v.push_back(v[kept[i]]);
    }
    first = last + 1;
  }
  return out;
}

}  // namespace posturelab::widgets
