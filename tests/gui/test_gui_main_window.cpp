// SPDX-License-Identifier: GPL-3.0-or-later
// The workbench driven like a user: real mouse and key events on the main window's views,
// undo with Ctrl+Z, playback with Space, failed loads, save/open round trips, the screenshot.
// Frame rates are measured and printed (qInfo), never asserted.

#include <QApplication>
#include <QDoubleSpinBox>
#include <QDir>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUrl>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "app/gui/main_window.hpp"
#include "widgets/trace_series.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/properties_panel.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/workspace_view.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"

#include <nlohmann/json.hpp>
#include <qcustomplot.h>

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a simulation or a map before failing a test [ms] (not a timing limit:
/// it only turns a hang into a failure).
constexpr int kIdleWait = 30000;
/// The curve end of the closed form (5) is on the target up to round-off [m].
constexpr double kCurveEndTolerance = 1e-9;
/// A pixel of the workspace view, in metres, at the zoom the tests use: where a mouse position
/// and a world position are compared.
double pixelMetres(const widgets::WorkspaceView* view) { return 1.0 / view->pixelsPerMetre(); }

/// Sends one mouse event with `buttons` held (so moves between press and release drag).
void sendMouse(QWidget* widget, QEvent::Type type, const QPointF& pixel, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(type, pixel, widget->mapToGlobal(pixel), button, buttons, modifiers);
  QApplication::sendEvent(widget, &event);
}

/// Press at `from`, `steps` moves to `to`, release there; events processed between moves.
void drag(QWidget* widget, const QPointF& from, const QPointF& to, int steps = 10,
          Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  sendMouse(widget, QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton, modifiers);
  sendMouse(widget, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, modifiers);
  for (int s = 1; s <= steps; ++s) {
    const QPointF at = from + (to - from) * (static_cast<double>(s) / steps);
    sendMouse(widget, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton, modifiers);
    QCoreApplication::processEvents();
  }
  sendMouse(widget, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
  QCoreApplication::processEvents();
}

Eigen::Vector2d centreOf(const Obstacle& obstacle) {
  if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape)) return circle->center;
  if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) return box->center;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const auto& points = std::get<PolygonObstacle>(obstacle.shape).points;
  for (const auto& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

/// Index of the first circle obstacle of the scene (the paper scene has one), −1 if none.
int firstCircle(const Scene& scene) {
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    if (std::holds_alternative<CircleObstacle>(scene.obstacles[k].shape)) return static_cast<int>(k);
  return -1;
}

/// The discrete arm's tip [m] of waypoint posture λ in world coordinates.
QPointF ghostTip(const Scene& scene, const Posture& lambda) {
  return widgets::postureJoints(lambda, scene.linkLengths(), scene.arm.base).back();
}

}  // namespace

class TestGuiMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void cleanup();

  void dragObstacleAndUndo();
  void dragWaypointTipInWorkspace();
  void shiftDragSwingsAlpha0KeepingTip();
  void dragWaypointInPostureSpace();
  void spacePlaysAndPlotsAdvance();
  void failedLoadKeepsScene();
  void saveOpenRoundTrip();
  void droppedSceneFileOpens();
  void saveKeepsUnknownKeysOfTheRemainingObstacles();
  void dragFrameRateWithCompare();
  void gainEditKeepsWorldAndObstacleMap();
  void obstacleDragShowsCoarseMapsFirstAndReplaysMotions();
  void supersededResultsNeverReachTheScreen();
  void screenshotWritesPng();

 private:
  bool waitIdle() { return window_->waitUntilIdle(kIdleWait); }
  testing::IsolatedSettings settings_;
  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

void TestGuiMainWindow::initTestCase() {
  // Never touch the user's settings: test-mode paths, and QSettings in a temporary folder.
  QVERIFY(settings_.install("test_gui_main_window"));
  QVERIFY(files_.isValid());
}

void TestGuiMainWindow::init() {
  window_ = testing::startupWindow(QSize(1400, 900), kIdleWait);
  QVERIFY(window_ != nullptr);
  QVERIFY(window_->result() != nullptr);
}

void TestGuiMainWindow::cleanup() { window_.reset(); }

void TestGuiMainWindow::dragObstacleAndUndo() {
  const Scene before = window_->document()->scene();
  const int index = firstCircle(before);
  QVERIFY2(index >= 0, "the paper scene should have a circle obstacle");
  widgets::WorkspaceView* view = window_->workspaceView();
  const Eigen::Vector2d centre = centreOf(before.obstacles[static_cast<std::size_t>(index)]);
  const QPointF from = view->mapFromWorld(QPointF(centre.x(), centre.y()));
  const QPointF to = from + QPointF(40, -25);
  drag(view, from, to);
  QVERIFY(waitIdle());

  const Scene& moved = window_->document()->scene();
  const Eigen::Vector2d movedCentre = centreOf(moved.obstacles[static_cast<std::size_t>(index)]);
  const QPointF expected = view->mapToWorld(to);
  QVERIFY2(std::abs(movedCentre.x() - expected.x()) < 2 * pixelMetres(view) &&
               std::abs(movedCentre.y() - expected.y()) < 2 * pixelMetres(view),
           "the obstacle should follow the mouse");
  QCOMPARE(window_->document()->undoStack()->count(), 1);  // the whole drag is one step
  QVERIFY(window_->isWindowModified());
  QCOMPARE(window_->result()->scene.obstacles.size(), moved.obstacles.size());

  view->setFocus();
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(waitIdle());
  QVERIFY(window_->document()->scene() == before);
  QVERIFY(!window_->isWindowModified());
}

void TestGuiMainWindow::dragWaypointTipInWorkspace() {
  const Scene before = window_->document()->scene();
  const int k = static_cast<int>(before.path.waypoints.size()) - 1;
  window_->selectWaypoint(k);
  QVERIFY(waitIdle());
  const Posture start = before.path.waypoints[static_cast<std::size_t>(k)];
  widgets::WorkspaceView* view = window_->workspaceView();
  const QPointF from = view->mapFromWorld(ghostTip(before, start));
  const QPointF to = from + QPointF(-18, 12);
  drag(view, from, to);
  QVERIFY(waitIdle());

  const Posture after = window_->document()->scene().path.waypoints[static_cast<std::size_t>(k)];
  QVERIFY2((after - start).norm() > 1e-6, "the waypoint should move");
  QCOMPARE(after[kAlpha0], start[kAlpha0]);  // α0 held
  QVERIFY2((after[kA1] >= 0) == (start[kA1] >= 0), "the branch follows the sign of a1");
  // The closed form puts the curve end where the mouse let go.
  const double ell = before.linkLengths().sum();
  const Eigen::Vector2d end = serpenoidEndPoint(after, ell) + before.arm.base;
  const QPointF target = view->mapToWorld(to);
  QVERIFY2(std::abs(end.x() - target.x()) < kCurveEndTolerance + pixelMetres(view) &&
               std::abs(end.y() - target.y()) < kCurveEndTolerance + pixelMetres(view),
           "the curve end should be at the release point");
  QCOMPARE(window_->document()->undoStack()->count(), 1);
  window_->document()->undoStack()->undo();
  QVERIFY(window_->document()->scene() == before);
}

void TestGuiMainWindow::shiftDragSwingsAlpha0KeepingTip() {
  const Scene before = window_->document()->scene();
  const int k = static_cast<int>(before.path.waypoints.size()) - 1;
  window_->selectWaypoint(k);
  QVERIFY(waitIdle());
  const Posture start = before.path.waypoints[static_cast<std::size_t>(k)];
  const double ell = before.linkLengths().sum();
  const Eigen::Vector2d endBefore = serpenoidEndPoint(start, ell);
  const QPointF tipBefore = ghostTip(before, start);
  widgets::WorkspaceView* view = window_->workspaceView();
  const QPointF from = view->mapFromWorld(tipBefore);
  drag(view, from, from + QPointF(-30, 5), 10, Qt::ShiftModifier);
  QVERIFY(waitIdle());

  const Scene& scene = window_->document()->scene();
  const Posture after = scene.path.waypoints[static_cast<std::size_t>(k)];
  QVERIFY2(std::abs(after[kAlpha0] - start[kAlpha0]) > 1e-3, "Shift-drag should swing α0");
  const Eigen::Vector2d endAfter = serpenoidEndPoint(after, ell);
  QVERIFY2((endAfter - endBefore).norm() < kCurveEndTolerance, "the curve end must stay put");
  const QPointF tipAfter = ghostTip(scene, after);
  const double tipShift = std::hypot(tipAfter.x() - tipBefore.x(), tipAfter.y() - tipBefore.y());
  qInfo("Shift-drag: α0 %.4f → %.4f rad; curve end moved %.2e m; discrete tip moved %.2e m",
        start[kAlpha0], after[kAlpha0], (endAfter - endBefore).norm(), tipShift);
  // The discrete arm's tip is not exactly the curve end (docs/design.md section 1): a few mm at most.
  constexpr double kDiscreteTipTolerance = 5e-3;
  QVERIFY(tipShift < kDiscreteTipTolerance);
  QCOMPARE(window_->document()->undoStack()->count(), 1);
}

void TestGuiMainWindow::dragWaypointInPostureSpace() {
  const Scene before = window_->document()->scene();
  const int k = 1;
  widgets::PostureSpaceView* view = window_->postureSpaceView();
  const Posture start = before.path.waypoints[static_cast<std::size_t>(k)];
  QCustomPlot* plot = view->plot();
  const QPointF from = plot->mapFrom(view, view->pixelOf(start, widgets::PostureSpaceView::kPanelA1A2).toPoint());
  drag(plot, from, from + QPointF(25, -20));
  QVERIFY(waitIdle());
  const Posture after = window_->document()->scene().path.waypoints[static_cast<std::size_t>(k)];
  QVERIFY2(std::abs(after[kA1] - start[kA1]) > 1e-4, "a1 should follow the mouse");
  QVERIFY2(std::abs(after[kA2] - start[kA2]) > 1e-4, "a2 should follow the mouse");
  QCOMPARE(after[kAlpha0], start[kAlpha0]);
  QCOMPARE(window_->document()->undoStack()->count(), 1);
  QCOMPARE(window_->selectedWaypoint(), k);
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(waitIdle());
  QVERIFY(window_->document()->scene() == before);
}

void TestGuiMainWindow::spacePlaysAndPlotsAdvance() {
  window_->clock()->reset();
  QCoreApplication::processEvents();
  const int torqueAtStart = window_->torquePlot()->shownSampleCount();
  const int errorAtStart = window_->errorPlot()->shownSampleCount();
  const long framesAtStart = window_->framesDrawn();
  window_->workspaceView()->setFocus();
  QTest::keyClick(window_.get(), Qt::Key_Space);
  QVERIFY(window_->clock()->isPlaying());
  QTRY_VERIFY_WITH_TIMEOUT(window_->clock()->time() > 0.5, kIdleWait);
  QVERIFY(window_->torquePlot()->shownSampleCount() > torqueAtStart);
  QVERIFY(window_->errorPlot()->shownSampleCount() > errorAtStart);
  QTest::qWait(500);
  const double seconds = window_->clock()->playedSeconds();
  const int ticks = window_->clock()->ticks();
  const long frames = window_->framesDrawn() - framesAtStart;
  QTest::keyClick(window_.get(), Qt::Key_Space);
  QVERIFY(!window_->clock()->isPlaying());
  qInfo("playback: %d clock ticks, %ld frames drawn in %.3f s = %.1f frames/s", ticks, frames,
        seconds, seconds > 0 ? static_cast<double>(frames) / seconds : 0.0);
  const double paused = window_->clock()->time();
  QTest::keyClick(window_.get(), Qt::Key_Right);
  QVERIFY(window_->clock()->time() > paused);
  QTest::keyClick(window_.get(), Qt::Key_Home);
  QCOMPARE_EQ(window_->clock()->time(), 0.0);
}

void TestGuiMainWindow::failedLoadKeepsScene() {
  const Scene before = window_->document()->scene();
  const QString bad = files_.filePath("bad.plab.json");
  QFile file(bad);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(R"({"format": "posturelab-scene", "version": 1, "arm": {"links": -3,
      "link_length": 0.08, "link_mass": 0.3}, "path": {"waypoints": [[0,0,0],[1,0,0]]}})");
  file.close();
  QVERIFY(!window_->openFile(bad));
  QVERIFY(window_->document()->scene() == before);
  QVERIFY(window_->document()->filePath().isEmpty());
  const QString message = window_->statusBar()->currentMessage();
  QVERIFY2(message.contains("/arm/links"), qPrintable(message));
  auto* box = window_->findChild<QMessageBox*>("loadErrorBox");
  QVERIFY(box != nullptr);
  QVERIFY(box->informativeText().contains("/arm/links"));
  box->close();
  QVERIFY(!window_->openFile(files_.filePath("does-not-exist.plab.json")));
  QVERIFY(window_->document()->scene() == before);
}

void TestGuiMainWindow::saveOpenRoundTrip() {
  // An edit through the UI, then Save As, then open the file again.
  const Scene original = window_->document()->scene();
  const int index = firstCircle(original);
  QVERIFY(index >= 0);
  widgets::WorkspaceView* view = window_->workspaceView();
  const Eigen::Vector2d centre = centreOf(original.obstacles[static_cast<std::size_t>(index)]);
  const QPointF from = view->mapFromWorld(QPointF(centre.x(), centre.y()));
  drag(view, from, from + QPointF(15, 15));
  QVERIFY(waitIdle());
  QVERIFY(window_->isWindowModified());
  const Scene edited = window_->document()->scene();

  const QString path = files_.filePath("round-trip.plab.json");
  QVERIFY(window_->saveFileAs(path));
  QVERIFY(!window_->isWindowModified());
  QVERIFY(window_->windowTitle().contains("round-trip.plab.json"));
  QCOMPARE(window_->document()->filePath(), QFileInfo(path).absoluteFilePath());

  window_->setScene(Scene::paperDefaults(), QString());
  QVERIFY(window_->openFile(path));
  QVERIFY(waitIdle());
  QVERIFY(window_->document()->scene() == edited);
  QVERIFY(!window_->isWindowModified());
  const auto reloaded = loadSceneFile(path.toStdString());
  QVERIFY2(reloaded.ok(), reloaded.error().c_str());
  QVERIFY(*reloaded == edited);
}

void TestGuiMainWindow::droppedSceneFileOpens() {
  Scene dropped = Scene::paperDefaults();
  dropped.timing.duration = 5.5;
  const QString path = files_.filePath("dropped.plab.json");
  QVERIFY(saveSceneFile(dropped, path.toStdString()).ok());
  window_->setScene(Scene::paperDefaults(), QString());
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(path)});
  const QPoint at = window_->rect().center();
  QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window_.get(), &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window_.get(), &drop);
  QVERIFY(drop.isAccepted());
  QVERIFY(waitIdle());
  QCOMPARE(window_->document()->scene().timing.duration, 5.5);
  QCOMPARE(window_->document()->filePath(), QFileInfo(path).absoluteFilePath());
  // Something that is not a local file is not taken.
  QMimeData remote;
  remote.setUrls({QUrl("https://example.invalid/scene.json")});
  QDragEnterEvent refused(at, Qt::CopyAction, &remote, Qt::LeftButton, Qt::NoModifier);
  refused.ignore();
  QApplication::sendEvent(window_.get(), &refused);
  QVERIFY(!refused.isAccepted());
}

void TestGuiMainWindow::saveKeepsUnknownKeysOfTheRemainingObstacles() {
  // A file with keys this version does not know, on the document and on each obstacle.
  nlohmann::ordered_json document = nlohmann::ordered_json::parse(sceneToJson(Scene::paperDefaults()));
  document["x-editor"] = {{"zoom", 2}};
  const char* colours[] = {"red", "blue", "green"};  // overhead disc, wall, pocket floor
  QCOMPARE(document["obstacles"].size(), std::size_t{3});
  for (std::size_t k = 0; k < 3; ++k) document["obstacles"][k]["x-colour"] = colours[k];
  const QString path = files_.filePath("unknown-keys.plab.json");
  {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QByteArray::fromStdString(document.dump(2)));
  }
  QVERIFY(window_->openFile(path));
  QVERIFY(waitIdle());
  const Scene opened = window_->document()->scene();
  widgets::WorkspaceView* view = window_->workspaceView();

  // Drag the disc (obstacle 0) with the mouse, then click the wall (obstacle 1) and delete it.
  const Eigen::Vector2d disc = centreOf(opened.obstacles[0]);
  const QPointF from = view->mapFromWorld(QPointF(disc.x(), disc.y()));
  drag(view, from, from + QPointF(20, 10));
  QVERIFY(waitIdle());
  const Eigen::Vector2d movedDisc = centreOf(window_->document()->scene().obstacles[0]);
  QVERIFY((movedDisc - disc).norm() > pixelMetres(view));
  const Eigen::Vector2d wall = centreOf(opened.obstacles[1]);
  const QPointF wallPixel = view->mapFromWorld(QPointF(wall.x(), wall.y()));
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, wallPixel.toPoint());
  QCOMPARE(view->selectedObstacle(), 1);
  view->setFocus();
  QTest::keyClick(view, Qt::Key_Delete);
  QVERIFY(waitIdle());
  QCOMPARE(window_->document()->scene().obstacles.size(), std::size_t{2});

  // Ctrl+S writes to the opened file.
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
  QVERIFY(!window_->isWindowModified());
  const auto readSaved = [&] {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return nlohmann::ordered_json();
    return nlohmann::ordered_json::parse(file.readAll().toStdString());
  };
  nlohmann::ordered_json saved = readSaved();
  QCOMPARE(saved["x-editor"]["zoom"], nlohmann::ordered_json(2));
  QCOMPARE(saved["obstacles"].size(), std::size_t{2});
  QCOMPARE(saved["obstacles"][0]["name"], nlohmann::ordered_json("overhead disc"));
  QCOMPARE(saved["obstacles"][0]["x-colour"], nlohmann::ordered_json("red"));
  QCOMPARE(saved["obstacles"][0]["center"][0].get<double>(), movedDisc.x());
  QCOMPARE(saved["obstacles"][1]["name"], nlohmann::ordered_json("pocket floor"));
  QCOMPARE(saved["obstacles"][1]["x-colour"], nlohmann::ordered_json("green"));
  QVERIFY(saved.dump().find("blue") == std::string::npos);

  // Undo the deletion and save again: the wall is back with its key.
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(waitIdle());
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
  saved = readSaved();
  QCOMPARE(saved["obstacles"].size(), std::size_t{3});
  QCOMPARE(saved["obstacles"][1]["name"], nlohmann::ordered_json("wall"));
  QCOMPARE(saved["obstacles"][1]["x-colour"], nlohmann::ordered_json("blue"));
}

void TestGuiMainWindow::dragFrameRateWithCompare() {
  window_->setCompare(true);
  QVERIFY(waitIdle());
  QCOMPARE(window_->result()->runs.size(), std::size_t{4});
  const Scene& scene = window_->document()->scene();
  const int index = firstCircle(scene);
  QVERIFY(index >= 0);
  widgets::WorkspaceView* view = window_->workspaceView();
  const Eigen::Vector2d centre = centreOf(scene.obstacles[static_cast<std::size_t>(index)]);
  QPointF at = view->mapFromWorld(QPointF(centre.x(), centre.y()));
  // Each frame: one mouse move, then wait until its simulation (4 controllers) is drawn.
  constexpr int kFrames = 60;
  sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  QElapsedTimer timer;
  timer.start();
  for (int frame = 0; frame < kFrames; ++frame) {
    at += QPointF(frame < kFrames / 2 ? 1.5 : -1.5, 0.5);
    sendMouse(view, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    // Wait for the simulation only: the obstacle map follows on its own, later.
    QElapsedTimer waited;
    waited.start();
    while (window_->simulationRunner()->isBusy() && waited.elapsed() < kIdleWait)
      QCoreApplication::processEvents(QEventLoop::AllEvents);
    QVERIFY(!window_->simulationRunner()->isBusy());
    view->repaint();
  }
  const double seconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
  sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  QVERIFY(waitIdle());
  qInfo("drag with compare on: %d re-simulated and redrawn frames in %.3f s = %.1f frames/s",
        kFrames, seconds, kFrames / seconds);
  QCOMPARE(window_->document()->undoStack()->count(), 1);
  QCOMPARE(window_->result()->runs.size(), std::size_t{4});
}

void TestGuiMainWindow::gainEditKeepsWorldAndObstacleMap() {
  window_->setCompare(true);
  QVERIFY(waitIdle());
  const RunSceneCache& cache = window_->simulationRunner()->cache();
  const int worlds = cache.worldsBuilt();
  const int simulated = cache.runsSimulated();
  const int maps = window_->obstacleMapRunner()->jobsStarted();
  const auto before = window_->result();
  auto* kp = qobject_cast<QDoubleSpinBox*>(window_->propertiesPanel()->editorFor("/controller/kp"));
  QVERIFY(kp != nullptr);
  const double oldKp = kp->value();
  kp->setFocus();
  QTest::keyClick(kp, Qt::Key_Up);  // one step up: a gain edit
  QVERIFY(waitIdle());
  QVERIFY(std::get<double>(window_->document()->scene().controller.kp) > oldKp);
  QVERIFY(window_->result() != before);
  QCOMPARE(window_->result()->scene.controller.kp, window_->document()->scene().controller.kp);
  // A new simulation of every controller, on the World and obstacle map it had.
  QCOMPARE(cache.worldsBuilt(), worlds);
  QCOMPARE(cache.runsSimulated(), simulated + 4);
  QVERIFY(window_->result()->world == before->world);
  QCOMPARE(window_->obstacleMapRunner()->jobsStarted(), maps);
}

void TestGuiMainWindow::obstacleDragShowsCoarseMapsFirstAndReplaysMotions() {
  window_->setCompare(true);
  QVERIFY(waitIdle());
  const RunSceneCache& cache = window_->simulationRunner()->cache();
  const int simulated = cache.runsSimulated();
  const int replayed = cache.runsReplayed();
  std::vector<int> mapSizes;  // nodes per axis of each map that reached the posture view
  connect(window_->obstacleMapRunner(), &ObstacleMapRunner::finished, this,
          [&mapSizes](const PostureSlice& slice) { mapSizes.push_back(slice.spec.a1Count); });
  const auto mapShowsTheDocument = [this] {
    const Scene& mapped = window_->obstacleMapRunner()->lastScene();
    const Scene& shown = window_->document()->scene();
    return !mapped.obstacles.empty() && centreOf(mapped.obstacles[0]) == centreOf(shown.obstacles[0]);
  };
  const Scene& scene = window_->document()->scene();
  widgets::WorkspaceView* view = window_->workspaceView();
  const Eigen::Vector2d centre = centreOf(scene.obstacles[0]);
  QPointF at = view->mapFromWorld(QPointF(centre.x(), centre.y()));
  sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  constexpr int kMoves = 12;
  for (int move = 0; move < kMoves; ++move) {
    at += QPointF(2.0, 1.0);
    sendMouse(view, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    // Wait for this position's coarse map and simulation before the next move.
    QTRY_VERIFY_WITH_TIMEOUT(mapShowsTheDocument(), kIdleWait);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->simulationRunner()->isBusy() ||
                                 window_->simulationRunner()->lastResult()->scene == window_->document()->scene(),
                             kIdleWait);
  }
  sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  QVERIFY(waitIdle());
  // Every map during the drag was a coarse one; the full map came last, after a coarse one of
  // the same (final) position.
  QVERIFY2(mapSizes.size() >= 2, "at least a coarse and a full map");
  QCOMPARE(mapSizes.back(), ObstacleMapRunner::kGridNodes);
  QCOMPARE(mapSizes[mapSizes.size() - 2], ObstacleMapRunner::kCoarseNodes);
  const long coarse = std::count(mapSizes.begin(), mapSizes.end(), ObstacleMapRunner::kCoarseNodes);
  QVERIFY2(coarse >= kMoves / 2, qPrintable(QString("only %1 coarse maps for %2 moves").arg(coarse).arg(kMoves)));
  QVERIFY(mapShowsTheDocument());
  // The rigid arm's motions did not change: replayed against the moved obstacle, never simulated.
  QCOMPARE(cache.runsSimulated(), simulated);
  QVERIFY(cache.runsReplayed() >= replayed + 4);
  QVERIFY(window_->result()->scene == window_->document()->scene());
  QCOMPARE(window_->result()->runs.size(), std::size_t{4});
}

void TestGuiMainWindow::supersededResultsNeverReachTheScreen() {
  // On the Box2D plant every move simulates again (the obstacles push the arm). Each move is
  // sent once the run of the one before has started (an event, not a time): the next move's
  // request reaches the runner in the next pass of the event loop, while that run (some
  // 8000 Box2D steps) is in flight, and overtakes it.
  Scene scene = window_->document()->scene();
  scene.simulation.plant = PlantType::Box2d;
  window_->setScene(scene, QString());
  QVERIFY(waitIdle());
  std::vector<std::shared_ptr<const SimulationResult>> announced;
  connect(window_->simulationRunner(), &SimulationRunner::finished, this,
          [&announced](std::shared_ptr<const SimulationResult> result) { announced.push_back(result); });
  const int superseded = window_->simulationRunner()->jobsSuperseded();
  widgets::WorkspaceView* view = window_->workspaceView();
  const Eigen::Vector2d centre = centreOf(scene.obstacles[0]);
  QPointF at = view->mapFromWorld(QPointF(centre.x(), centre.y()));
  sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  const SimulationRunner* runner = window_->simulationRunner();
  for (int move = 0; move < 10; ++move) {
    const int started = runner->jobsStarted();
    at += QPointF(4.0, 2.0);
    sendMouse(view, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(runner->jobsStarted() > started, kIdleWait);  // a hang guard
  }
  sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  QVERIFY(waitIdle());
  QVERIFY2(window_->simulationRunner()->jobsSuperseded() > superseded, "some run was superseded");
  QVERIFY(!announced.empty());
  for (std::size_t k = 0; k < announced.size(); ++k) {
    QVERIFY2(!announced[k]->cancelled, "a cancelled run reached the screen");
    if (k > 0) QVERIFY(announced[k]->generation > announced[k - 1]->generation);
  }
  // What is on screen is the newest scene's run.
  QVERIFY(window_->result() == announced.back());
  QVERIFY(window_->result()->scene == window_->document()->scene());
  QVERIFY(!window_->result()->cancelled);
}

void TestGuiMainWindow::screenshotWritesPng() {
  const QString path = files_.filePath("shot.png");
  QCOMPARE(takeScreenshot(*window_, path), 0);
  QImage image(path);
  QVERIFY(!image.isNull());
  QCOMPARE(image.size(), window_->size() * window_->devicePixelRatio());
  QVERIFY(image.width() >= 800 && image.height() >= 500);
  QCOMPARE(window_->clock()->time(), window_->clock()->duration());
  // Not a blank image: the arm, plots and text give many distinct colours.
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 7)
    for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
  QVERIFY(colours.size() > 50);
}

QTEST_MAIN(TestGuiMainWindow)
#include "test_gui_main_window.moc"
