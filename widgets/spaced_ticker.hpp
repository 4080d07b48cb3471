// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A QCustomPlot ticker that picks the finest "nice" step (1, 2, 2.5 or 5 × 10^k) whose tick
/// labels, measured in the axis's tick label font, leave a gap between neighbours at the
/// axis's current length: the labels' widths on a horizontal axis, their height on a vertical
/// one — so a narrow or short panel shows fewer ticks instead of labels running into each
/// other ("0 0.00250.0050.0075").

#include <qcustomplot.h>

namespace posturelab::widgets {

/// Horizontal gap kept between neighbouring tick labels [px].
inline constexpr double kTickLabelGap = 10.0;
/// Vertical gap kept between neighbouring tick labels of a vertical axis [px].
inline constexpr double kTickLabelGapVertical = 6.0;

class SpacedTicker : public QCPAxisTicker {
 public:
  /// `axis`: the axis this ticker is set on (it owns the ticker).
  explicit SpacedTicker(QCPAxis* axis) : axis_(axis) {}

 protected:
  double getTickStep(const QCPRange& range) override;

 private:
  QCPAxis* axis_;
};

/// Installs a SpacedTicker on `axis`.
void useSpacedTicker(QCPAxis* axis);

}  // namespace posturelab::widgets
