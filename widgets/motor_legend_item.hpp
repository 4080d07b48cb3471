// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A legend entry of the torque plot for what is not a curve: a limit line (its pen drawn
/// across the icon) or the saturated shading (its brush filling the icon), with its text.

#include <QBrush>
#include <QPen>
#include <QString>
#include <qcustomplot.h>

namespace posturelab::widgets {

/// What the entry's icon shows.
enum class MotorLegendMark {
  Line,  ///< a horizontal line in the entry's pen (±limit, ±f·limit)
  Band,  ///< a rectangle filled with the entry's brush (the saturated stretches)
};

/// One entry: icon (legend's icon size) then text, as the curves' entries are laid out.
class MotorLegendItem : public QCPAbstractLegendItem {
 public:
  /// @param legend the legend it belongs to (it owns the item once added); @param mark the icon;
  /// @param pen the line's pen (Line) or the band's outline (Band, usually none);
  /// @param brush the band's fill (Band only); @param text the entry's text.
  MotorLegendItem(QCPLegend* legend, MotorLegendMark mark, const QPen& pen, const QBrush& brush, const QString& text);

  MotorLegendMark mark() const { return mark_; }
  QString text() const { return text_; }

 protected:
  void draw(QCPPainter* painter) override;
  QSize minimumOuterSizeHint() const override;

 private:
  MotorLegendMark mark_;
  QPen pen_;
  QBrush brush_;
  QString text_;
};

}  // namespace posturelab::widgets
