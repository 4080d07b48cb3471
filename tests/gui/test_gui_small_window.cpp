// SPDX-License-Identifier: GPL-3.0-or-later
// The window at 1280×720 is usable: the torque and error plots share the bottom area as tabs,
// each the area's whole width, with axes at least kMinAxesHeight tall on every shipped scene,
// their legends and notes beside the axes and not cut off, and each value axis label no longer
// than its axes (issue 27 item 7); a narrow, tall torque plot puts its legend under the axes;
// the divergence banner of a diverging scene stays compact, inside the view and off the legend
// (item 10); the workspace shows the whole reach circle, and the Properties dock
// shows the scene's groups without a vertical scroll bar. Every shipped scene fits a 1280×720
// screen: the window's minimum size is at most that, and resized to it, it is that size
// (issue 27 item 10). With POSTURELAB_SCREENSHOT_DIR set,
// the window and its Properties tab are saved there (docs/small-window.png).
#include <QtTest>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QTemporaryDir>
#include <QScrollArea>
#include <QScrollBar>
#include <qcustomplot.h>

#include <algorithm>
#include <memory>

#include "app/gui/main_window.hpp"
#include "posturelab/io/scene_json.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/screenshots.hpp"
#include "widgets/error_plot.hpp"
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
/// The small screen [px].
constexpr QSize kSmallScreen(1280, 720);
/// Every plot's axes are at least this tall at 1280×720 [px] (the torque axes had ≈ 40).
constexpr int kMinAxesHeight = 120;
/// The divergence banner is at most this share of the workspace view's height (it had a third).
constexpr double kMaxBannerHeightShare = 0.15;

/// The scene files the project ships (scenes/*.json), by name.
QStringList shippedScenes() { return QDir(QStringLiteral(POSTURELAB_SCENES_DIR)).entryList({"*.json"}, QDir::Files); }

/// A window of `size` on the shipped scene `name`, idle, at the end of its playback (null: it did not open).
std::unique_ptr<MainWindow> shippedSceneAtItsEnd(const QString& name, QSize size) {
  auto window = testing::windowOnFile(QDir(QStringLiteral(POSTURELAB_SCENES_DIR)).filePath(name), size, kIdleWait);
  if (window) window->showPlaybackEnd();
  return window;
}

/// "" when every element of `plot`'s layout (legends, notes, colour scale, axes) is inside the
/// plot and at least as large as it asks to be (nothing cut off or squeezed); else what is not.
QString squeezedElement(QCustomPlot* plot) {
  QString what;
  const QRect room = plot->rect();
  for (QCPLayoutElement* element : plot->plotLayout()->elements(true)) {
    if (element == nullptr || !element->visible() || qobject_cast<QCPLayoutGrid*>(element) != nullptr) continue;
    if (auto* legend = qobject_cast<QCPLegend*>(element); legend != nullptr && legend->itemCount() == 0) continue;
    const QRect r = element->outerRect();
    const QSize wanted = element->minimumOuterSizeHint();
    if (!room.contains(r) || r.height() < wanted.height() || r.width() < wanted.width())
      what += QString(" %1 at %2,%3 %4×%5 (wants %6×%7)").arg(element->metaObject()->className())
                  .arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height()).arg(wanted.width()).arg(wanted.height());
  }
  return what;
}

/// "" when the value axis label of `rect` is no longer than the axes are tall; else the label.
QString clippedLabel(QCPAxisRect* rect) {
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  const int length = QFontMetrics(y->labelFont()).horizontalAdvance(y->label());
  return length <= rect->height() ? QString() : QString("\"%1\" %2 px on %3 px").arg(y->label()).arg(length).arg(rect->height());
}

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

  void torqueLegendGoesUnderANarrowTallPlot() {
    auto* torques = window_->findChild<widgets::TorquePlot*>("torquePlot");
    QVERIFY(torques != nullptr);
    QCustomPlot* plot = torques->plot();
    // in the window: short, so the legend is right of the axes
    QVERIFY2(torques->height() < widgets::TorquePlot::kLegendBelowMinHeight, qPrintable(QString::number(torques->height())));
    QVERIFY(!torques->legendBelow());
    plot->replot();
    QVERIFY(plot->legend->outerRect().left() >= plot->axisRect()->outerRect().right());
    // narrow and tall: under the axes, which keep most of the width
    torques->resize(widgets::TorquePlot::kLegendBelowWidth - 60, widgets::TorquePlot::kLegendBelowMinHeight + 160);
    QVERIFY(torques->legendBelow());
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

  void plotsAreReadableOnEveryShippedScene() {
    const QStringList scenes = shippedScenes();
    QVERIFY(scenes.size() >= 7);
    for (const QString& name : scenes) {
      auto window = shippedSceneAtItsEnd(name, kSmallScreen);
      QVERIFY2(window != nullptr, qPrintable(name));
      auto* torqueDock = window->findChild<QDockWidget*>("torqueDock");
      auto* errorDock = window->findChild<QDockWidget*>("errorDock");
      QVERIFY(torqueDock != nullptr && errorDock != nullptr);
      // tabs, each the bottom area's whole width
      QVERIFY2(window->tabifiedDockWidgets(torqueDock).contains(errorDock), qPrintable(name));
      torqueDock->raise();
      QCoreApplication::processEvents();
      QCustomPlot* torques = window->torquePlot()->plot();
      torques->replot();
      QVERIFY2(torques->axisRect()->height() >= kMinAxesHeight,
               qPrintable(QString("%1: torque axes %2 px tall").arg(name).arg(torques->axisRect()->height())));
      QString squeezed = squeezedElement(torques);
      QVERIFY2(squeezed.isEmpty(), qPrintable(name + ": torque plot:" + squeezed));
      if (!window->torquePlot()->showsHeatMap()) QVERIFY2(clippedLabel(torques->axisRect()).isEmpty(), qPrintable(name + ": " + clippedLabel(torques->axisRect())));
      errorDock->raise();
      QCoreApplication::processEvents();
      QCustomPlot* errors = window->errorPlot()->plot();
      errors->replot();
      QCOMPARE(errors->axisRectCount(), 2);
      for (QCPAxisRect* rect : errors->axisRects()) {
        QVERIFY2(rect->height() >= kMinAxesHeight, qPrintable(QString("%1: error axes %2 px tall").arg(name).arg(rect->height())));
        QVERIFY2(clippedLabel(rect).isEmpty(), qPrintable(name + ": " + clippedLabel(rect)));
      }
      squeezed = squeezedElement(errors);
      QVERIFY2(squeezed.isEmpty(), qPrintable(name + ": error plot:" + squeezed));
    }
  }

  void divergenceBannerStaysCompactAndOffTheLegend() {
    // scenes/paper.json under PD gains that make it diverge at once
    Result<Scene> scene = loadSceneFile(QDir(QStringLiteral(POSTURELAB_SCENES_DIR)).filePath("paper.json").toStdString());
    QVERIFY(scene.ok());
    scene->controller.type = ControllerType::Pd;
    scene->controller.kp = 1e9;
    scene->controller.kv = 1e7;
    QTemporaryDir dir;
    const QString path = dir.filePath("diverging.plab.json");
    QVERIFY(saveSceneFile(*scene, path.toStdString()).ok());
    for (const QSize screen : {kSmallScreen, QSize(1920, 1080)}) {
      auto window = testing::windowOnFile(path, screen, kIdleWait);
      QVERIFY(window != nullptr);
      window->showPlaybackEnd();
      QCoreApplication::processEvents();
      widgets::WorkspaceView* view = window->workspaceView();
      const widgets::WorkspaceFrame& frame = view->frame();
      QVERIFY2(frame.bannerText.contains("diverged"), qPrintable(frame.bannerText));
      const widgets::WorkspaceOverlay overlay = widgets::workspaceOverlay(frame, view->viewTransform(), view->font(), view);
      const QString where = QString("%1×%2: banner %3,%4 %5×%6, legend %7,%8 %9×%10, view %11×%12")
                                .arg(screen.width()).arg(screen.height())
                                .arg(overlay.banner.x()).arg(overlay.banner.y()).arg(overlay.banner.width()).arg(overlay.banner.height())
                                .arg(overlay.legend.x()).arg(overlay.legend.y()).arg(overlay.legend.width()).arg(overlay.legend.height())
                                .arg(view->width()).arg(view->height());
      QVERIFY2(!overlay.banner.isEmpty() && !overlay.legend.isEmpty(), qPrintable(where));
      QVERIFY2(view->rect().contains(overlay.banner), qPrintable(where));
      QVERIFY2(!QRectF(overlay.banner).intersects(overlay.legend), qPrintable(where));
      // at most two lines of the bold font, and a small share of the view
      QFont bold = view->font();
      bold.setBold(true);
      QVERIFY2(overlay.banner.height() <= 2 * QFontMetrics(bold, view).lineSpacing() + 8, qPrintable(where));
      QVERIFY2(overlay.banner.height() <= kMaxBannerHeightShare * view->height(), qPrintable(where));
      // what diverged stays at its start, whatever is shortened in the middle
      QVERIFY2(overlay.bannerText.left(20) == frame.bannerText.left(20), qPrintable(overlay.bannerText));
    }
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
    const QStringList scenes = shippedScenes();
    QVERIFY(scenes.size() >= 7);
    for (const QString& name : scenes) {
      auto window = shippedSceneAtItsEnd(name, screen);
      QVERIFY2(window != nullptr, qPrintable(name));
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
