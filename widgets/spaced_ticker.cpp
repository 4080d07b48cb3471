// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/spaced_ticker.hpp"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>

namespace posturelab::widgets {

namespace {
/// Mantissas of the candidate steps, ascending.
constexpr double kMantissas[] = {1.0, 2.0, 2.5, 5.0};
/// Candidate decades tried above the finest one (a range of 10^k spans at most this many).
constexpr int kDecades = 12;
}  // namespace

double SpacedTicker::getTickStep(const QCPRange& range) {
  const double span = range.size();
  const bool horizontal = axis_ != nullptr && axis_->orientation() == Qt::Horizontal;
  const double pixels =
      axis_ != nullptr ? std::abs(horizontal ? axis_->axisRect()->width() : axis_->axisRect()->height()) : 0.0;
  if (!(span > 0.0) || !std::isfinite(span) || pixels < 1.0) return QCPAxisTicker::getTickStep(range);
  const QFontMetricsF metrics(axis_->tickLabelFont());
  const QLocale locale = axis_->parentPlot() != nullptr ? axis_->parentPlot()->locale() : QLocale();
  const QString format = axis_->numberFormat();
  const QChar formatChar = format.isEmpty() ? QLatin1Char('g') : format.at(0);
  const int precision = axis_->numberPrecision();
  // the finest decade: at most ~pixels/8 ticks, whatever the labels
  const double finest = std::pow(10.0, std::floor(std::log10(span * 8.0 / pixels)));
  for (int decade = 0; decade < kDecades; ++decade) {
    for (double mantissa : kMantissas) {
      const double step = mantissa * finest * std::pow(10.0, decade);
      // widest label of the ticks this step gives inside the range (on a vertical axis the
      // labels are stacked: their height counts)
      double widest = horizontal ? 0.0 : metrics.height();
      const double first = std::ceil(range.lower / step);
      const double last = std::floor(range.upper / step);
      if (last - first > pixels) continue;
      for (double k = first; horizontal && k <= last; k += 1.0) {
        const double tick = std::abs(k * step) < 0.5 * step ? 0.0 : k * step;
        widest = std::max(widest, metrics.horizontalAdvance(getTickLabel(tick, locale, formatChar, precision)));
      }
      // neighbours step·pixels/span apart, each label centred on its tick
      if (step * pixels / span >= widest + (horizontal ? kTickLabelGap : kTickLabelGapVertical)) return step;
    }
  }
  return QCPAxisTicker::getTickStep(range);
}

void useSpacedTicker(QCPAxis* axis) { axis->setTicker(QSharedPointer<QCPAxisTicker>(new SpacedTicker(axis))); }

}  // namespace posturelab::widgets
