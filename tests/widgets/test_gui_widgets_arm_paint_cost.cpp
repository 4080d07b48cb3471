// SPDX-License-Identifier: GPL-3.0-or-later
// What painting a many-link arm hands the paint engine (issue 27 item 1): the workspace of a
// 1000-link arm is painted on the GUI thread for every result and every playback frame, so
// what it costs must not grow with the link count. paintWorkspace draws onto a paint device
// whose engine only counts what it is given (primitives and their points); the same arm shape
// (an arc 0.8 m long, 400 px on screen, a tenth of it touching an obstacle) with 10, 1000 and
// 3000 links. No clock is read: the engine's work is linear in these counts.
#include <QFont>
#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <numbers>

#include "widgets/workspace_painter.hpp"

using namespace posturelab;
using namespace posturelab::widgets;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kPixelsPerMetre = 500.0;
constexpr double kArmLength = 0.8;  ///< [m]: 400 px on screen

/// What a paint engine was handed.
struct PaintCounts {
  int primitives = 0;  ///< calls that draw something (polygons, polylines, lines, ellipses, paths, texts…)
  qint64 points = 0;   ///< their points (an ellipse or a text counts one, a line two)
  int ellipses = 0;
};

/// A paint engine that draws nothing and counts what it is asked to draw.
class CountingEngine : public QPaintEngine {
 public:
  CountingEngine() : QPaintEngine(QPaintEngine::AllFeatures) {}
  bool begin(QPaintDevice*) override { return true; }
  bool end() override { return true; }
  void updateState(const QPaintEngineState&) override {}
  Type type() const override { return QPaintEngine::User; }
  void drawPixmap(const QRectF&, const QPixmap&, const QRectF&) override { add(1); }
  void drawImage(const QRectF&, const QImage&, const QRectF&, Qt::ImageConversionFlags) override { add(1); }
  void drawPolygon(const QPointF*, int count, PolygonDrawMode) override { add(count); }
  void drawPolygon(const QPoint*, int count, PolygonDrawMode) override { add(count); }
  void drawLines(const QLineF*, int count) override { add(2 * count, count); }
  void drawLines(const QLine*, int count) override { add(2 * count, count); }
  void drawPoints(const QPointF*, int count) override { add(count); }
  void drawRects(const QRectF*, int count) override { add(4 * count, count); }
  void drawRects(const QRect*, int count) override { add(4 * count, count); }
  void drawPath(const QPainterPath& path) override { add(path.elementCount()); }
  void drawEllipse(const QRectF&) override {
    add(1);
    ++counts.ellipses;
  }
  void drawEllipse(const QRect& r) override { drawEllipse(QRectF(r)); }
  void drawTextItem(const QPointF&, const QTextItem&) override { add(1); }
  void drawTiledPixmap(const QRectF&, const QPixmap&, const QPointF&) override { add(1); }

  PaintCounts counts;

 private:
  void add(qint64 points, int primitives = 1) {
    counts.points += points;
    counts.primitives += primitives;
  }
};

/// A paint device of kWidth × kHeight px whose engine counts.
class CountingDevice : public QPaintDevice {
 public:
  QPaintEngine* paintEngine() const override { return &engine_; }
  const PaintCounts& counts() const { return engine_.counts; }

 protected:
  int metric(PaintDeviceMetric metric) const override {
    switch (metric) {
      case PdmWidth: return kWidth;
      case PdmHeight: return kHeight;
      case PdmWidthMM: return kWidth * 254 / 960;
      case PdmHeightMM: return kHeight * 254 / 960;
      case PdmNumColors: return 0;
      case PdmDepth: return 32;
      case PdmDpiX:
      case PdmDpiY:
      case PdmPhysicalDpiX:
      case PdmPhysicalDpiY: return 96;
      case PdmDevicePixelRatio: return 1;
      case PdmDevicePixelRatioScaled: return static_cast<int>(QPaintDevice::devicePixelRatioFScale());
      default: return 0;
    }
  }

 private:
  mutable CountingEngine engine_;
};

/// The joints (n + 1, base first) of an arm of n equal links along an arc of kArmLength that
/// turns by π/2 in all, from the origin [m].
QVector<QPointF> arcArm(int links, double startAngle) {
  QVector<QPointF> joints{QPointF(0.0, 0.0)};
  const double step = kArmLength / links;
  for (int i = 0; i < links; ++i) {
    const double angle = startAngle + (i + 0.5) * (std::numbers::pi / 2.0) / links;
    joints.push_back(joints.back() + step * QPointF(std::cos(angle), std::sin(angle)));
  }
  return joints;
}

/// What paintWorkspace hands the engine for the arm (and its desired ghost) of `links` links,
/// the links of the middle tenth touching an obstacle.
PaintCounts paintArmOf(int links) {
  WorkspaceFrame frame;
  frame.actualArm = arcArm(links, -0.6);
  frame.desiredArm = arcArm(links, -0.65);
  frame.linkWidth = 0.02;
  for (int i = links * 45 / 100; i < links * 55 / 100; ++i) frame.contactLinks.push_back(i);
  WorkspaceTransform view;
  view.centre = QPointF(0.4, 0.0);
  view.pixelsPerMetre = kPixelsPerMetre;
  view.size = QSizeF(kWidth, kHeight);
  CountingDevice device;
  QPainter painter(&device);
  paintWorkspace(painter, frame, view, QFont());
  painter.end();
  return device.counts();
}

}  // namespace

class TestGuiWidgetsArmPaintCost : public QObject {
  Q_OBJECT

 private slots:
  void aThousandLinksPaintNoMoreThanTheirPixels() {
    const PaintCounts ten = paintArmOf(10);
    const PaintCounts thousand = paintArmOf(1000);
    const PaintCounts threeThousand = paintArmOf(3000);
    const QString counts = QString("primitives %1 / %2 / %3, points %4 / %5 / %6, ellipses %7 / %8 / %9")
                               .arg(ten.primitives).arg(thousand.primitives).arg(threeThousand.primitives)
                               .arg(ten.points).arg(thousand.points).arg(threeThousand.points)
                               .arg(ten.ellipses).arg(thousand.ellipses).arg(threeThousand.ellipses);
    // The 10-link arm: its joint dots are drawn (links 40 px long).
    QVERIFY2(ten.ellipses >= 9, qPrintable(counts));
    // A thousand links (0.4 px each): no dot per joint, no stroke per link — no more drawing
    // calls than for 10 links (the dots were one call a joint, the links one a link).
    QVERIFY2(thousand.ellipses < ten.ellipses, qPrintable(counts));
    QVERIFY2(thousand.primitives <= ten.primitives, qPrintable(counts));
    // Their points: the strokes are thinned to the pixels they cover. Three arm strokes
    // (outline, fill, ghost) and the red run of 40 px, each at most one point per 0.75 px and
    // two ends, over what the 10-link picture hands the engine.
    const double armPixels = kArmLength * kPixelsPerMetre;
    const qint64 bound = ten.points + static_cast<qint64>(3 * (armPixels / 0.75 + 2) + (0.1 * armPixels / 0.75 + 2));
    QVERIFY2(thousand.points <= bound, qPrintable(counts + QString(", bound %1").arg(bound)));
    // Three times the links: the same pixels, the same work (within a few points of rounding).
    QVERIFY2(threeThousand.primitives == thousand.primitives, qPrintable(counts));
    QVERIFY2(threeThousand.points <= thousand.points + thousand.points / 50, qPrintable(counts));
  }
};

QTEST_MAIN(TestGuiWidgetsArmPaintCost)
#include "test_gui_widgets_arm_paint_cost.moc"
