// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/motor_legend_item.hpp"

#include <QFontMetrics>

#include <algorithm>

namespace posturelab::widgets {

namespace {
/// Room under the text line [px]: the underscore of "τ_ff" sits at the bottom of its descent,
/// where the layer's clip (one pixel up) would cut it.
constexpr int kDescentRoom = 3;
}  // namespace

MotorLegendItem::MotorLegendItem(QCPLegend* legend, MotorLegendMark mark, const QPen& pen, const QBrush& brush,
                                 const QString& text)
    : QCPAbstractLegendItem(legend), mark_(mark), pen_(pen), brush_(brush), text_(text) {}

void MotorLegendItem::draw(QCPPainter* painter) {
  const QSize icon = mParentLegend->iconSize();
  painter->setFont(font());
  const QRect textBox = painter->fontMetrics().boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, text_);
  const int height = std::max(textBox.height(), icon.height());
  // The icon, vertically centred on the text line as the curves' icons are.
  const QRect iconRect(mRect.topLeft() + QPoint(0, (height - icon.height()) / 2), icon);
  painter->save();
  painter->setClipRect(iconRect, Qt::IntersectClip);
  if (mark_ == MotorLegendMark::Line) {
    painter->setPen(pen_);
    const double y = iconRect.center().y() + 0.5;
    painter->drawLine(QLineF(iconRect.left(), y, iconRect.right() + 1, y));
  } else {
    painter->setPen(pen_);
    painter->setBrush(brush_);
    painter->drawRect(iconRect.adjusted(0, 1, -1, -2));
  }
  painter->restore();
  painter->setPen(QPen(textColor()));
  painter->drawText(mRect.x() + icon.width() + mParentLegend->iconTextPadding(), mRect.y(), textBox.width(), height,
                    Qt::TextDontClip, text_);
}

QSize MotorLegendItem::minimumOuterSizeHint() const {
  const QSize icon = mParentLegend->iconSize();
  const QRect textBox = QFontMetrics(font()).boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, text_);
  return {icon.width() + mParentLegend->iconTextPadding() + textBox.width() + mMargins.left() + mMargins.right(),
          std::max(textBox.height(), icon.height()) + kDescentRoom + mMargins.top() + mMargins.bottom()};
}

}  // namespace posturelab::widgets
