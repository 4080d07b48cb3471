// SPDX-License-Identifier: GPL-3.0-or-later
// The window at 1280×720 is usable: the torque plot's legend sits under its axes (which keep
// most of the width), the workspace shows the whole reach circle, and the Properties dock
// shows the scene's groups without a vertical scroll bar. Every shipped scene fits a 1280×720
// screen: the window's minimum size is at most that, and resized to it, it is that size
// (issue 27 item 10). With POSTURELAB_SCREENSHOT_DIR set,
// the window and its Properties tab are saved there (docs/small-window.png).
#include <QtTest>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <qcustomplot.h>

#include <algorithm>
#include <memory>

#include "app/gui/main_window.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/screenshots.hpp"
#include "widgets/properties_panel.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/workspace_painter.hpp"
#include "widgets/workspace_view.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

constexpr int kIdleWait = 60000;
/// The workspace view keeps at least this share of the window's height (it had ~250 of 720 px).
constexpr double kMinWorkspaceHeightShare = 0.45;
/// The torque axes keep at least this share of the plot's width with the legend underneath.
constexpr double kMinAxesShare = 0.7;

}  // namespace

class TestGuiSmallWindow : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_small_window"));
    window_ = testing::startupWindow(QSize(1280, 720), kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->showPlaybackEnd();
    QCoreApplication::processEvents();
    testing::saveShot(window_.get(), "small-window.png");
  }

  void cleanupTestCase() { window_.reset(); }

  void torqueLegendGoesUnderThePlot() {
    auto* torques = window_->findChild<widgets::TorquePlot*>("torquePlot");
    QVERIFY(torques != nullptr);
    QVERIFY2(torques->width() < widgets::TorquePlot::kLegendBelowWidth, qPrintable(QString::number(torques->width())));
    QVERIFY(torques->legendBelow());
    QCustomPlot* plot = torques->plot();
    plot->replot();
    const QRect axes = plot->axisRect()->outerRect();
    const QRect legend = plot->legend->outerRect();
    QVERIFY2(legend.top() >= axes.bottom(), qPrintable(QString("legend top %1, axes bottom %2").arg(legend.top()).arg(axes.bottom())));
    QVERIFY(static_cast<double>(plot->axisRect()->width()) >= kMinAxesShare * plot->width());
    // every joint's entry is in the legend, none squeezed to nothing
    int entries = 0;
    for (int k = 0; k < plot->legend->itemCount(); ++k) {
      if (plot->legend->item(k) == nullptr) continue;  // an empty cell of the last row
      ++entries;
      QVERIFY(plot->legend->item(k)->outerRect().width() > 30);
    }
    QCOMPARE(entries, torques->jointCount());
    // a wide plot takes the legend back to the right
    torques->resize(900, torques->height());
    QVERIFY(!torques->legendBelow());
    plot->replot();
    QVERIFY(plot->legend->outerRect().left() >= plot->axisRect()->outerRect().right());
  }

  void workspaceShowsTheReachCircle() {
    auto* view = window_->findChild<widgets::WorkspaceView*>("workspaceView");
    QVERIFY(view != nullptr);
    QVERIFY2(view->height() >= kMinWorkspaceHeightShare * window_->height(),
             qPrintable(QString("workspace %1 px tall in %2").arg(view->height()).arg(window_->height())));
    const QRectF reach = view->sceneBounds();  // holds the reach disc
    const QPointF topLeft = view->mapFromWorld(QPointF(reach.left(), reach.bottom()));
    const QPointF bottomRight = view->mapFromWorld(QPointF(reach.right(), reach.top()));
    QVERIFY2(QRectF(view->rect()).contains(QRectF(topLeft, bottomRight).adjusted(1, 1, -1, -1)),
             qPrintable(QString("reach %1,%2 – %3,%4 in %5×%6").arg(topLeft.x()).arg(topLeft.y())
                            .arg(bottomRight.x()).arg(bottomRight.y()).arg(view->width()).arg(view->height())));
  }

  void labelsMeetNeitherEachOtherNorTheArm() {
    // The paper scene at 1280×720, at its end, waypoint 4 selected: "waypoint 4" was drawn
    // over the wall and the arm, "pocket floor" over "wall".
    auto* view = window_->findChild<widgets::WorkspaceView*>("workspaceView");
    QVERIFY(view != nullptr);
    window_->selectWaypoint(3);
    QCoreApplication::processEvents();
    const widgets::WorkspaceFrame& frame = view->frame();
    const widgets::WorkspaceTransform transform = view->viewTransform();
    const widgets::WorkspaceLabels labels = widgets::workspaceLabels(frame, transform, view->fontMetrics(), &view->chrome());
    QCOMPARE(labels.obstacleNames.size(), 3);
    QVERIFY(!labels.waypoint.isEmpty());
    QVector<QRectF> outlines;
    for (const Obstacle& o : frame.obstacles) outlines.push_back(widgets::obstacleOutline(o, transform).boundingRect());
    QVector<QRectF> all = labels.obstacleNames;
    all.push_back(labels.waypoint);
    for (int i = 0; i < all.size(); ++i) {
      for (int j = i + 1; j < all.size(); ++j) QVERIFY2(!all[i].intersects(all[j]), qPrintable(QString("labels %1 and %2").arg(i).arg(j)));
      for (const QRectF& outline : outlines) QVERIFY2(!all[i].intersects(outline), qPrintable(QString("label %1 on an obstacle").arg(i)));
    }
    // No point of the arms' links (every half pixel along them) within their half width of the waypoint label.
    const double halfWidth = std::max(3.0, frame.linkWidth * transform.pixelsPerMetre) / 2.0;
    const QRectF grown = labels.waypoint.adjusted(-halfWidth, -halfWidth, halfWidth, halfWidth);
    for (const QVector<QPointF>* arm : {&frame.actualArm, &frame.desiredArm, &frame.waypointArm}) {
      QVERIFY(arm->size() >= 2);
      for (int i = 0; i + 1 < arm->size(); ++i) {
        const QPointF a = transform.toPixel((*arm)[i]), b = transform.toPixel((*arm)[i + 1]);
        const int steps = 1 + static_cast<int>(2.0 * QLineF(a, b).length());
        for (int k = 0; k <= steps; ++k)
          QVERIFY2(!grown.contains(a + (b - a) * (static_cast<double>(k) / steps)), qPrintable(QString("link %1").arg(i)));
      }
    }
  }

  void everyShippedSceneFitsTheSmallScreen() {
    const QSize screen(1280, 720);
    const QStringList scenes = QDir(QStringLiteral(POSTURELAB_SCENES_DIR)).entryList({"*.json"}, QDir::Files);
    QVERIFY(scenes.size() >= 7);
    for (const QString& name : scenes) {
      auto window = testing::windowOnFile(QDir(QStringLiteral(POSTURELAB_SCENES_DIR)).filePath(name), screen, kIdleWait);
      QVERIFY2(window != nullptr, qPrintable(name));
      window->showPlaybackEnd();
      QCoreApplication::processEvents();
      // What asks for the room, when it does not fit: every dock's minimum.
      QString docks;
      for (const QDockWidget* dock : window->findChildren<QDockWidget*>())
        docks += QString(" %1 %2×%3").arg(dock->objectName()).arg(dock->minimumSizeHint().width()).arg(dock->minimumSizeHint().height());
      const QSize minimum = window->minimumSizeHint().expandedTo(window->minimumSize());
      const QString what = QString("%1: minimum %2×%3, size %4×%5;%6").arg(name).arg(minimum.width()).arg(minimum.height())
                               .arg(window->width()).arg(window->height()).arg(docks);
      QVERIFY2(minimum.width() <= screen.width() && minimum.height() <= screen.height(), qPrintable(what));
      QVERIFY2(window->size() == screen, qPrintable(what));
    }
  }

  void propertiesFitWithoutScrolling() {
    auto* dock = window_->findChild<QDockWidget*>("propertiesDock");
    QVERIFY(dock != nullptr);
    dock->raise();
    QCoreApplication::processEvents();
    auto* panel = window_->findChild<widgets::PropertiesPanel*>("propertiesPanel");
    QVERIFY(panel != nullptr);
    auto* scroll = panel->findChild<QScrollArea*>();
    QVERIFY(scroll != nullptr);
    testing::saveShot(window_.get(), "small-window-properties.png");
    QCOMPARE(scroll->verticalScrollBar()->maximum(), 0);
    QCOMPARE(scroll->horizontalScrollBar()->maximum(), 0);
  }

 private:
  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiSmallWindow)
#include "test_gui_small_window.moc"
