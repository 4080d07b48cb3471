// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view_palette.hpp"

#include <array>

namespace posturelab::widgets {

const ViewPalette& viewPalette() {
  static const ViewPalette palette;
  return palette;
}

QColor controllerColor(const QString& controller) {
  const ViewPalette& p = viewPalette();
  if (controller == QLatin1String("feedforward")) return p.feedforward;
  if (controller == QLatin1String("pd")) return p.pd;
  if (controller == QLatin1String("open-loop")) return p.openLoop;
  if (controller == QLatin1String("computed-torque")) return p.computedTorque;
  return p.neutral;
}

QColor jointColor(int joint) {
  // the "tab10" qualitative hues
  static const std::array<QColor, 10> hues{
      QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),  QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127),
      QColor(188, 189, 34),  QColor(23, 190, 207)};
  const int n = static_cast<int>(hues.size());
  return hues[static_cast<std::size_t>(((joint % n) + n) % n)];
}

}  // namespace posturelab::widgets
