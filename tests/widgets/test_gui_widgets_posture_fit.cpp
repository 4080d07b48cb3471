// SPDX-License-Identifier: GPL-3.0-or-later
// PostureSpaceView refits when the waypoints or the path leave the view (a waypoint moved
// elsewhere, a planned path), not while the user drags a marker in it; and the horizontal
// tick labels of every panel, the narrow α0–a2 one included, never run into each other.
#include <QApplication>
#include <QFontMetricsF>
#include <QMouseEvent>
#include <QTest>
#include <qcustomplot.h>

#include "widgets/posture_space_view.hpp"

using posturelab::Posture;
using posturelab::widgets::PostureSpaceView;

namespace {

std::vector<Posture> line(const Posture& from, const Posture& to, int samples) {
  std::vector<Posture> path;
  for (int i = 0; i <= samples; ++i) path.push_back(from + (to - from) * (static_cast<double>(i) / samples));
  return path;
}

bool insideRect(const PostureSpaceView& view, const Posture& p) {
  for (auto panel : {PostureSpaceView::kPanelA1A2, PostureSpaceView::kPanelA1Alpha0, PostureSpaceView::kPanelAlpha0A2}) {
    const QRect rect = view.panelRect(panel)->rect();
    if (!QRectF(rect).adjusted(-0.5, -0.5, 0.5, 0.5).contains(view.pixelOf(p, panel))) return false;
  }
  return true;
}

}  // namespace

class TestGuiWidgetsPostureFit : public QObject {
  Q_OBJECT

 private slots:
  void waypointOutOfViewRefits() {
    PostureSpaceView view;
    view.resize(600, 600);
    const std::vector<Posture> start{Posture(0.0, 0.0, 0.0), Posture(0.6, -0.3, 0.5)};
    view.setWaypoints(start);
    view.resetView();
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.plot()->replot();
    const QCPRange before = view.panelRect(PostureSpaceView::kPanelA1A2)->axis(QCPAxis::atBottom)->range();
    // a waypoint moved far away by something other than this view (e.g. a Shift-drag in the workspace)
    const Posture far(2.5, -1.8, 2.2);
    view.setWaypoints({start[0], far});
    view.plot()->replot();
    QVERIFY(view.showsAllData());
    QVERIFY(insideRect(view, far));
    QVERIFY(view.panelRect(PostureSpaceView::kPanelA1A2)->axis(QCPAxis::atBottom)->range().upper > before.upper);
    // data inside the view leave the user's zoom alone
    view.panelRect(PostureSpaceView::kPanelA1A2)->axis(QCPAxis::atBottom)->setRange(-3.0, 3.0);
    view.setWaypoints({start[0], Posture(2.0, -1.8, 2.2)});
    QCOMPARE(view.panelRect(PostureSpaceView::kPanelA1A2)->axis(QCPAxis::atBottom)->range(), QCPRange(-3.0, 3.0));
  }

  void plannedPathOutOfViewRefits() {
    PostureSpaceView view;
    view.resize(600, 600);
    view.setWaypoints({Posture(0.0, 0.0, 0.0), Posture(0.3, 0.1, 0.2)});
    view.setPath(line(Posture(0.0, 0.0, 0.0), Posture(0.3, 0.1, 0.2), 50));
    view.resetView();
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(view.showsAllData());
    // a planned path wandering far off before it reaches the goal
    std::vector<Posture> planned = line(Posture(0.0, 0.0, 0.0), Posture(-2.0, 1.5, -1.2), 40);
    const std::vector<Posture> back = line(Posture(-2.0, 1.5, -1.2), Posture(0.3, 0.1, 0.2), 40);
    planned.insert(planned.end(), back.begin(), back.end());
    view.setPath(planned);
    view.plot()->replot();
    QVERIFY(view.showsAllData());
    QVERIFY(insideRect(view, Posture(-2.0, 1.5, -1.2)));
  }

  void dragInTheViewDoesNotRefit() {
    PostureSpaceView view;
    view.resize(600, 600);
    const std::vector<Posture> waypoints{Posture(0.0, 0.0, 0.0), Posture(0.6, -0.3, 0.5)};
    view.setWaypoints(waypoints);
    view.resetView();
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.plot()->replot();
    QCPAxis* a1 = view.panelRect(PostureSpaceView::kPanelA1A2)->axis(QCPAxis::atBottom);
    const QCPRange before = a1->range();
    QWidget* plot = view.plot();
    const QPoint start = view.pixelOf(waypoints[1], PostureSpaceView::kPanelA1A2).toPoint();
    QTest::mousePress(plot, Qt::LeftButton, {}, start);
    // past the right edge of the panel: the marker follows the cursor out, the axes stay
    const QPoint outside(view.panelRect(PostureSpaceView::kPanelA1A2)->rect().right() + 40, start.y());
    QMouseEvent move(QEvent::MouseMove, QPointF(outside), plot->mapToGlobal(QPointF(outside)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(plot, &move);
    QCOMPARE(a1->range(), before);
    QTest::mouseRelease(plot, Qt::LeftButton, {}, outside);
  }

  void narrowPanelTicksDoNotOverlap_data() {
    QTest::addColumn<int>("width");
    for (int width : {300, 380, 460, 520, 700, 1000}) QTest::newRow(qPrintable(QString::number(width))) << width;
  }

  void narrowPanelTicksDoNotOverlap() {
    QFETCH(int, width);
    PostureSpaceView view;
    view.resize(width, 600);
    // the paper scene's waypoints: α0 from 0 to 0.9
    view.setWaypoints({Posture(0.0, 0.0, 0.0), Posture(0.5, 0.0, 0.6), Posture(1.1, -0.9, 0.7), Posture(0.9, -0.4, 0.9)});
    view.resetView();
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.plot()->replot();
    view.plot()->replot();  // the ticker measures the panel as laid out by the first replot
    for (int panel = 0; panel < 3; ++panel) {
      QCPAxis* axis = view.panelRect(PostureSpaceView::Panel(panel))->axis(QCPAxis::atBottom);
      const QVector<double> ticks = axis->tickVector();
      const QVector<QString> labels = axis->tickVectorLabels();
      QVERIFY2(ticks.size() >= 2, qPrintable(QString("panel %1: %2 ticks").arg(panel).arg(ticks.size())));
      const QFontMetricsF metrics(axis->tickLabelFont());
      for (int k = 0; k + 1 < ticks.size(); ++k) {
        const double distance = std::abs(axis->coordToPixel(ticks[k + 1]) - axis->coordToPixel(ticks[k]));
        const double halfWidths = 0.5 * (metrics.horizontalAdvance(labels[k]) + metrics.horizontalAdvance(labels[k + 1]));
        QVERIFY2(distance >= halfWidths + 2.0,
                 qPrintable(QString("panel %1, width %2: '%3' and '%4' are %5 px apart, need %6")
                                .arg(panel).arg(width).arg(labels[k], labels[k + 1]).arg(distance).arg(halfWidths + 2.0)));
      }
    }
  }
};

QTEST_MAIN(TestGuiWidgetsPostureFit)
#include "test_gui_widgets_posture_fit.moc"
