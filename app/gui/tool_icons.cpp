// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tool_icons.hpp"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QPolygonF>

#include "widgets/view_palette.hpp"

namespace posturelab::gui {

namespace {

void drawIcon(QPainter& painter, ToolIcon kind) {
  const widgets::ViewPalette palette = widgets::viewPalette();
  QColor fill = palette.obstacle;
  fill.setAlpha(170);
  const QPen outline(palette.emphasised(palette.obstacle, 150), 1.6);
  painter.setPen(outline);
  painter.setBrush(fill);
  switch (kind) {
    case ToolIcon::AddCircle: painter.drawEllipse(QRectF(5, 5, 22, 22)); break;
    case ToolIcon::AddBox:
      painter.save();
      painter.translate(16, 16);
      painter.rotate(-20);
      painter.drawRect(QRectF(-12, -7, 24, 14));
      painter.restore();
      break;
    case ToolIcon::AddPolygon:
      painter.drawPolygon(QPolygonF({QPointF(5, 26), QPointF(13, 5), QPointF(27, 11),
                                     QPointF(24, 27)}));
      break;
    case ToolIcon::Delete: {
      painter.setPen(QPen(palette.contact, 3.2, Qt::SolidLine, Qt::RoundCap));
      painter.drawLine(QPointF(8, 8), QPointF(24, 24));
      painter.drawLine(QPointF(24, 8), QPointF(8, 24));
      break;
    }
    case ToolIcon::Duplicate:
      painter.drawRect(QRectF(4, 4, 16, 16));
      painter.setBrush(palette.background);
      painter.drawRect(QRectF(12, 12, 16, 16));
      break;
    case ToolIcon::Compare: {
      const QColor colours[] = {palette.feedforward, palette.pd, palette.openLoop};
      for (int c = 0; c < 3; ++c) {
        painter.setPen(QPen(colours[c], 2.4, Qt::SolidLine, Qt::RoundCap));
        QPainterPath curve;
        const double lift = 5.0 * c;
        curve.moveTo(4, 26 - lift * 0.2);
        curve.cubicTo(12, 26 - lift, 18, 6 + lift * 0.3, 28, 8 + lift);
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(curve);
      }
      break;
    }
    case ToolIcon::Fit: {
      painter.setBrush(Qt::NoBrush);
      painter.setPen(QPen(palette.arm, 2.4, Qt::SolidLine, Qt::RoundCap));
      const QPointF corners[] = {QPointF(5, 5), QPointF(27, 5), QPointF(27, 27), QPointF(5, 27)};
      const QPointF towards[] = {QPointF(1, 1), QPointF(-1, 1), QPointF(-1, -1), QPointF(1, -1)};
      for (int c = 0; c < 4; ++c) {
        painter.drawLine(corners[c], corners[c] + QPointF(7 * towards[c].x(), 0));
        painter.drawLine(corners[c], corners[c] + QPointF(0, 7 * towards[c].y()));
      }
      painter.setPen(outline);
      painter.setBrush(fill);
      painter.drawEllipse(QRectF(11, 11, 10, 10));
      break;
    }
    case ToolIcon::PlanToTip: {
      // an obstacle, a path bending around it, and the tip target (a ring with a cross)
      painter.drawEllipse(QRectF(12, 12, 9, 9));
      painter.setBrush(Qt::NoBrush);
      painter.setPen(QPen(palette.curve, 2.4, Qt::SolidLine, Qt::RoundCap));
      QPainterPath route;
      route.moveTo(4, 28);
      route.cubicTo(4, 14, 10, 6, 22, 8);
      painter.drawPath(route);
      painter.setPen(QPen(palette.contact, 2.0, Qt::SolidLine, Qt::RoundCap));
      painter.drawEllipse(QRectF(21, 3, 9, 9));
      painter.drawLine(QPointF(25.5, 1), QPointF(25.5, 14));
      painter.drawLine(QPointF(19, 7.5), QPointF(32, 7.5));
      break;
    }
  }
}

}  // namespace

QIcon toolIcon(ToolIcon kind) {
  QIcon icon;
  for (int size : {16, 24, 32, 48}) {
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.scale(size / 32.0, size / 32.0);
    drawIcon(painter, kind);
    painter.end();
    icon.addPixmap(pixmap);
  }
  return icon;
}

}  // namespace posturelab::gui
