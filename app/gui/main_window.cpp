// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/main_window.hpp"

#include <algorithm>
#include <cmath>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include "app/gui/path_planning_controller.hpp"
#include "app/gui/plot_exporter.hpp"
#include "app/gui/resources.hpp"
#include "app/gui/scene_locations.hpp"
#include "app/gui/scene_commands.hpp"
#include "app/gui/tool_icons.hpp"
#include "app/gui/view_export_controller.hpp"
#include "widgets/atomic_save.hpp"
#include "widgets/run_figures.hpp"
#include "widgets/trace_series.hpp"
#include "engine/kinematics/forward_kinematics.hpp"
#include "engine/control/posture_path.hpp"
#include "engine/io/scene_json.hpp"
#include "engine/kinematics/serpenoid_curve.hpp"
#include "engine/sim/stability_estimate.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/properties_panel.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/transport_bar.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

using widgets::armJoints;
using widgets::postureJoints;
using widgets::rowAt;
using widgets::tipTrail;

namespace {

/// Points on the drawn serpenoid curve and on the drawn posture path.
constexpr int kCurveSamples = 64;
constexpr int kPathSamples = 200;
/// Offset of a duplicated obstacle from the original [m].
constexpr double kDuplicateOffset = 0.04;
/// Smallest half-width of the obstacle map over a1 and a2 [rad], and its margin around the path.
constexpr double kMapMinExtent = 1.5;
constexpr double kMapMargin = 1.25;
/// How long status bar messages stay [ms].
constexpr int kMessageMilliseconds = 8000;

QString fromStd(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QString controllerLabel(ControllerType type) {
  switch (type) {
    case ControllerType::Feedforward: return QObject::tr("Feedforward");
    case ControllerType::Pd: return QObject::tr("PD");
    case ControllerType::OpenLoop: return QObject::tr("Open loop");
    case ControllerType::ComputedTorque: return QObject::tr("Computed torque");
  }
  return {};
}

/// Which kind of edit turned `before` into `after` (undo text and merge id).
ObstacleEditKind classifyObstacleEdit(const Obstacle& before, const Obstacle& after) {
  if (const auto* b = std::get_if<CircleObstacle>(&before.shape)) {
    const auto* a = std::get_if<CircleObstacle>(&after.shape);
    return a != nullptr && a->radius != b->radius ? ObstacleEditKind::Resize
                                                  : ObstacleEditKind::Move;
  }
  if (const auto* b = std::get_if<BoxObstacle>(&before.shape)) {
    const auto* a = std::get_if<BoxObstacle>(&after.shape);
    if (a == nullptr) return ObstacleEditKind::Move;
    if (a->angle != b->angle) return ObstacleEditKind::Rotate;
    return a->size != b->size ? ObstacleEditKind::Resize : ObstacleEditKind::Move;
  }
  const auto* b = std::get_if<PolygonObstacle>(&before.shape);
  const auto* a = std::get_if<PolygonObstacle>(&after.shape);
  if (a == nullptr || b == nullptr || a->points.size() != b->points.size() || b->points.empty())
    return ObstacleEditKind::Move;
  // A move shifts every vertex by the same vector; anything else moved one vertex.
  const Eigen::Vector2d shift = a->points[0] - b->points[0];
  for (std::size_t k = 1; k < a->points.size(); ++k)
    if ((a->points[k] - b->points[k] - shift).norm() > 1e-12) return ObstacleEditKind::MoveVertex;
  return ObstacleEditKind::Move;
}

/// The obstacle translated by `offset` [m].
Obstacle shifted(Obstacle obstacle, const Eigen::Vector2d& offset) {
  std::visit(
      [&](auto& shape) {
        using Shape = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<Shape, PolygonObstacle>) {
          for (auto& point : shape.points) point += offset;
        } else {
          shape.center += offset;
        }
      },
      obstacle.shape);
  return obstacle;
}

/// The panel's values from a scene.
widgets::PropertiesValues propertiesOf(const Scene& scene) {
  widgets::PropertiesValues values;
  values.controller = fromStd(toString(scene.controller.type));
  const auto firstGain = [](const GainValue& gain) {
    if (const double* single = std::get_if<double>(&gain)) return *single;
    const auto& perJoint = std::get<std::vector<double>>(gain);
    return perJoint.empty() ? 0.0 : perJoint.front();
  };
  values.kp = firstGain(scene.controller.kp);
  values.kv = firstGain(scene.controller.kv);
  values.gainsPerJoint = std::holds_alternative<std::vector<double>>(scene.controller.kp) ||
                         std::holds_alternative<std::vector<double>>(scene.controller.kv);
  values.profile = fromStd(toString(scene.timing.profile));
  values.duration = scene.timing.duration;
  values.interpolation = fromStd(toString(scene.path.interpolation));
  values.dt = scene.simulation.dt;
  values.integrator = fromStd(toString(scene.simulation.integrator));
  values.plant = fromStd(toString(scene.simulation.plant));
  const auto& links = scene.arm.definition.links;
  values.links = static_cast<int>(links.size());
  if (!links.empty()) {
    values.linkLength = links.front().length;
    values.linkMass = links.front().mass;
  }
  values.linksDiffer = std::any_of(links.begin(), links.end(), [&](const LinkDefinition& link) {
    return link.length != links.front().length || link.mass != links.front().mass ||
           link.inertia != links.front().inertia;
  });
  values.gravity = scene.arm.definition.gravity;
  return values;
}

/// A QVariant from the properties panel as JSON text.
std::string toJsonText(const QVariant& value) {
  switch (value.typeId()) {
    case QMetaType::Bool: return nlohmann::json(value.toBool()).dump();
    case QMetaType::Int:
    case QMetaType::LongLong:
    case QMetaType::UInt: return nlohmann::json(value.toLongLong()).dump();
    case QMetaType::Double:
    case QMetaType::Float: return nlohmann::json(value.toDouble()).dump();
    default: return nlohmann::json(value.toString().toStdString()).dump();
  }
}

/// Where File ▸ Open starts without a document: the installed (or source) example scenes; the
/// home folder when the only scenes are the embedded ones (":/…" is no folder for a dialog).
QString exampleScenesFolder() {
  const QString folder = scenesDirectory();
  return folder.startsWith(QLatin1Char(':')) ? QDir::homePath() : folder;
}

QString formatPosture(const Posture& lambda) {
  return QObject::tr("λ = (%1, %2, %3) rad")
      .arg(lambda[kA1], 0, 'f', 3)
      .arg(lambda[kA2], 0, 'f', 3)
      .arg(lambda[kAlpha0], 0, 'f', 3);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  ensureResources();
  setWindowIcon(QIcon(QStringLiteral(":/icons/posturelab.svg")));
  setObjectName("MainWindow");
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  createViews();
  createActions();
  createMenus();
  createExporters();
  createToolBar();
  createStatusBar();
  connectDocument();
  resize(1600, 1000);
  restoreSettings();
  setScene(Scene::paperDefaults(), QString());
}

MainWindow::~MainWindow() = default;

// ---------------------------------------------------------------- construction

void MainWindow::createViews() {
  auto* centre = new QWidget(this);
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  workspace_ = new widgets::WorkspaceView(centre);
  workspace_->setObjectName("workspaceView");
  transport_ = new widgets::TransportBar(centre);
  transport_->setObjectName("transportBar");
  layout->addWidget(workspace_, 1);
  layout->addWidget(transport_);
  setCentralWidget(centre);

  const auto makeDock = [this](const QString& title, const QString& name, QWidget* content) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(content);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                      QDockWidget::DockWidgetClosable);
    return dock;
  };
  postureView_ = new widgets::PostureSpaceView;
  postureView_->setObjectName("postureSpaceView");
  torquePlot_ = new widgets::TorquePlot;
  torquePlot_->setObjectName("torquePlot");
  errorPlot_ = new widgets::ErrorPlot;
  errorPlot_->setObjectName("errorPlot");
  properties_ = new widgets::PropertiesPanel;
  properties_->setObjectName("propertiesPanel");
  postureDock_ = makeDock(tr("Posture space"), "postureSpaceDock", postureView_);
  torqueDock_ = makeDock(tr("Joint torques"), "torqueDock", torquePlot_);
  errorDock_ = makeDock(tr("Tracking errors"), "errorDock", errorPlot_);
  propertiesDock_ = makeDock(tr("Properties"), "propertiesDock", properties_);

  addDockWidget(Qt::RightDockWidgetArea, postureDock_);
  addDockWidget(Qt::RightDockWidgetArea, propertiesDock_);
  addDockWidget(Qt::BottomDockWidgetArea, torqueDock_);
  addDockWidget(Qt::BottomDockWidgetArea, errorDock_);
  splitDockWidget(torqueDock_, errorDock_, Qt::Horizontal);
  tabifyDockWidget(postureDock_, propertiesDock_);
  postureDock_->raise();
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  resizeDocks({postureDock_}, {480}, Qt::Horizontal);
  resizeDocks({torqueDock_, errorDock_}, {330, 330}, Qt::Vertical);
}

void MainWindow::createActions() {
  planning_ = new PathPlanningController(&document_, workspace_, this);
  connect(planning_, &PathPlanningController::planFinished, this,
          [this](bool, const QString& message) { statusBar()->showMessage(message, kMessageMilliseconds); });

  newAction_ = new QAction(tr("&New"), this);
  newAction_->setShortcut(QKeySequence::New);
  newAction_->setIcon(QIcon::fromTheme("document-new"));
  connect(newAction_, &QAction::triggered, this, &MainWindow::newScene);

  openAction_ = new QAction(tr("&Open…"), this);
  openAction_->setShortcut(QKeySequence::Open);
  openAction_->setIcon(QIcon::fromTheme("document-open"));
  connect(openAction_, &QAction::triggered, this, &MainWindow::openWithDialog);

  saveAction_ = new QAction(tr("&Save"), this);
  saveAction_->setShortcut(QKeySequence::Save);
  saveAction_->setIcon(QIcon::fromTheme("document-save"));
  connect(saveAction_, &QAction::triggered, this, &MainWindow::save);

  saveAsAction_ = new QAction(tr("Save &As…"), this);
  saveAsAction_->setShortcut(QKeySequence::SaveAs);
  connect(saveAsAction_, &QAction::triggered, this, &MainWindow::saveAsWithDialog);

  quitAction_ = new QAction(tr("&Quit"), this);
  quitAction_->setShortcut(QKeySequence::Quit);
  quitAction_->setMenuRole(QAction::QuitRole);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);

  undoAction_ = document_.undoStack()->createUndoAction(this, tr("&Undo"));
  undoAction_->setShortcut(QKeySequence::Undo);
  undoAction_->setIcon(QIcon::fromTheme("edit-undo"));
  redoAction_ = document_.undoStack()->createRedoAction(this, tr("&Redo"));
  redoAction_->setShortcut(QKeySequence::Redo);
  redoAction_->setIcon(QIcon::fromTheme("edit-redo"));

  deleteAction_ = new QAction(toolIcon(ToolIcon::Delete), tr("&Delete"), this);
  deleteAction_->setShortcut(QKeySequence::Delete);
  deleteAction_->setToolTip(tr("Delete the selected obstacle or waypoint (Del)"));
  connect(deleteAction_, &QAction::triggered, this, &MainWindow::deleteSelection);

  duplicateAction_ = new QAction(toolIcon(ToolIcon::Duplicate), tr("D&uplicate"), this);
  duplicateAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  duplicateAction_->setToolTip(tr("Duplicate the selected obstacle (Ctrl+D)"));
  connect(duplicateAction_, &QAction::triggered, this, &MainWindow::duplicateSelection);

  addCircleAction_ = new QAction(toolIcon(ToolIcon::AddCircle), tr("Add &circle"), this);
  addCircleAction_->setToolTip(tr("Add a circular obstacle at the centre of the view"));
  connect(addCircleAction_, &QAction::triggered, this, [this] {
    const QPointF c = workspace_->viewCentre();
    addObstacle(Obstacle{CircleObstacle{{c.x(), c.y()}, 0.05}, {}}, tr("Add circle"));
  });
  addBoxAction_ = new QAction(toolIcon(ToolIcon::AddBox), tr("Add &box"), this);
  addBoxAction_->setToolTip(tr("Add a box obstacle at the centre of the view"));
  connect(addBoxAction_, &QAction::triggered, this, [this] {
    const QPointF c = workspace_->viewCentre();
    addObstacle(Obstacle{BoxObstacle{{c.x(), c.y()}, {0.1, 0.06}, 0.0}, {}}, tr("Add box"));
  });
  addPolygonAction_ = new QAction(toolIcon(ToolIcon::AddPolygon), tr("Add &polygon"), this);
  addPolygonAction_->setToolTip(tr("Add a triangular obstacle at the centre of the view"));
  connect(addPolygonAction_, &QAction::triggered, this, [this] {
    const Eigen::Vector2d c(workspace_->viewCentre().x(), workspace_->viewCentre().y());
    PolygonObstacle triangle;
    triangle.points = {c + Eigen::Vector2d(-0.05, -0.04), c + Eigen::Vector2d(0.05, -0.04),
                       c + Eigen::Vector2d(0.0, 0.05)};
    addObstacle(Obstacle{triangle, {}}, tr("Add polygon"));
  });

  compareAction_ = new QAction(toolIcon(ToolIcon::Compare), tr("&Compare controllers"), this);
  compareAction_->setCheckable(true);
  compareAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
  compareAction_->setToolTip(
      tr("Run feedforward, PD, open loop and computed torque together (Ctrl+K)"));
  connect(compareAction_, &QAction::toggled, this, &MainWindow::setCompare);

  fitAction_ = new QAction(toolIcon(ToolIcon::Fit), tr("&Fit to scene"), this);
  fitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  fitAction_->setToolTip(tr("Fit the workspace and the posture space to the scene (Ctrl+0)"));
  connect(fitAction_, &QAction::triggered, this, [this] {
    workspace_->fitToScene();
    postureView_->resetView();
  });

  controllerGroup_ = new QActionGroup(this);
  for (ControllerType type : {ControllerType::Feedforward, ControllerType::Pd,
                              ControllerType::OpenLoop, ControllerType::ComputedTorque}) {
    auto* action = new QAction(controllerLabel(type), controllerGroup_);
    action->setCheckable(true);
    action->setData(static_cast<int>(type));
    connect(action, &QAction::triggered, this, [this, type] { setController(type); });
  }
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(newAction_);
  file->addAction(openAction_);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  file->addSeparator();
  file->addAction(saveAction_);
  file->addAction(saveAsAction_);
  file->addSeparator();
  exportMenu_ = file->addMenu(tr("&Export"));
  exportMenu_->setObjectName("exportMenu");
  file->addSeparator();
  file->addAction(quitAction_);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(undoAction_);
  edit->addAction(redoAction_);
  edit->addSeparator();
  edit->addAction(addCircleAction_);
  edit->addAction(addBoxAction_);
  edit->addAction(addPolygonAction_);
  edit->addAction(deleteAction_);
  edit->addAction(duplicateAction_);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : {postureDock_, torqueDock_, errorDock_, propertiesDock_})
    view->addAction(dock->toggleViewAction());
  view->addSeparator();
  view->addAction(fitAction_);

  QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
  QMenu* controller = simulation->addMenu(tr("&Controller"));
  controller->addActions(controllerGroup_->actions());
  simulation->addAction(compareAction_);
  simulation->addSeparator();
  simulation->addAction(planning_->planToLastWaypointAction());
  simulation->addAction(planning_->planToTipAction());
  simulation->addSeparator();
  simulation->addAction(transport_->playPauseAction());
  simulation->addAction(transport_->stepBackwardAction());
  simulation->addAction(transport_->stepForwardAction());
  simulation->addAction(transport_->resetAction());
}

void MainWindow::createExporters() {
  // Each exporter adds its actions to File ▸ Export and runs long work off the GUI thread.
  plotExporter_ = new PlotExporter(this);
  exportMenu_->addAction(plotExporter_->action());
  new ViewExportController(this);
}

void MainWindow::createToolBar() {
  QToolBar* tools = addToolBar(tr("Tools"));
  tools->setObjectName("mainToolBar");
  tools->setIconSize(QSize(22, 22));
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tools->addAction(addCircleAction_);
  tools->addAction(addBoxAction_);
  tools->addAction(addPolygonAction_);
  tools->addSeparator();
  tools->addAction(deleteAction_);
  tools->addAction(duplicateAction_);
  tools->addSeparator();
  tools->addAction(undoAction_);
  tools->addAction(redoAction_);
  tools->addSeparator();
  tools->addAction(compareAction_);
  tools->addAction(planning_->planToTipAction());
  tools->addAction(fitAction_);
  tools->addAction(transport_->playPauseAction());
  for (QAction* action : {deleteAction_, duplicateAction_, undoAction_, redoAction_, fitAction_})
    if (QWidget* button = tools->widgetForAction(action))
      button->setProperty("iconOnly", true);
}

void MainWindow::createStatusBar() {
  const auto makeLabel = [this](const QString& name, int minimumWidth) {
    auto* label = new QLabel(this);
    label->setObjectName(name);
    label->setMinimumWidth(minimumWidth);
    label->setContentsMargins(6, 0, 6, 0);
    statusBar()->addPermanentWidget(label);
    return label;
  };
  progress_ = new QProgressBar(this);
  progress_->setObjectName("simulationProgress");
  progress_->setMaximumWidth(120);
  progress_->setMaximumHeight(14);
  progress_->setTextVisible(false);
  progress_->setVisible(false);
  statusBar()->addPermanentWidget(progress_);
  statusTime_ = makeLabel("statusTime", 150);
  statusSpeed_ = makeLabel("statusSpeed", 170);
  statusFps_ = makeLabel("statusFps", 70);
  statusPosture_ = makeLabel("statusPosture", 230);
  statusTip_ = makeLabel("statusTip", 150);
  statusContact_ = makeLabel("statusContact", 150);
  statusStability_ = makeLabel("statusStability", 110);
}

void MainWindow::connectDocument() {
  connect(&document_, &SceneDocument::sceneChanged, this, &MainWindow::onSceneChanged);
  connect(&document_, &SceneDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(&document_, &SceneDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(&document_, &SceneDocument::sceneReplaced, this, [this] {
    fitPending_ = true;
    clock_.reset();
    workspace_->setSelectedObstacle(-1);
    properties_->clearObstacle();
    const int count = static_cast<int>(document_.scene().path.waypoints.size());
    selectWaypoint(count - 1);
  });

  connect(&simulation_, &SimulationRunner::finished, this, &MainWindow::onSimulationFinished);
  connect(&simulation_, &SimulationRunner::progress, this, [this](int done, int total) {
    progress_->setRange(0, std::max(total, 1));
    progress_->setValue(done);
  });
  connect(&simulation_, &SimulationRunner::busyChanged, this, [this](bool busy) {
    // Only long runs show the bar: a drag re-simulates in milliseconds.
    if (!busy) progress_->setVisible(false);
  });
  connect(&simulation_, &SimulationRunner::progress, this, [this](int done, int total) {
    if (done < total) progress_->setVisible(true);
  });
  connect(&obstacleMap_, &ObstacleMapRunner::finished, this,
          [this](const widgets::PostureSliceGrid& grid) { postureView_->setObstacleMap(grid); });
  connect(&obstacleMap_, &ObstacleMapRunner::failed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Obstacle map: %1").arg(message), kMessageMilliseconds);
  });

  connect(&clock_, &PlaybackClock::timeChanged, this, &MainWindow::showFrame);
  connect(&clock_, &PlaybackClock::playingChanged, transport_, &widgets::TransportBar::setPlaying);
  connect(&clock_, &PlaybackClock::speedChanged, transport_, &widgets::TransportBar::setSpeed);
  connect(&clock_, &PlaybackClock::speedChanged, this, [this] { updateStatus(-1); });
  connect(transport_, &widgets::TransportBar::playPauseRequested, &clock_,
          &PlaybackClock::togglePlay);
  connect(transport_, &widgets::TransportBar::stepForwardRequested, this, [this] { clock_.step(1); });
  connect(transport_, &widgets::TransportBar::stepBackwardRequested, this,
          [this] { clock_.step(-1); });
  connect(transport_, &widgets::TransportBar::resetRequested, &clock_, &PlaybackClock::reset);
  connect(transport_, &widgets::TransportBar::scrubbed, &clock_, &PlaybackClock::setTime);
  connect(transport_, &widgets::TransportBar::speedChanged, &clock_, &PlaybackClock::setSpeed);

  connect(workspace_, &widgets::WorkspaceView::obstacleDragged, this,
          &MainWindow::onObstacleDragged);
  connect(workspace_, &widgets::WorkspaceView::obstacleSelected, this, [this](int index) {
    const auto& obstacles = document_.scene().obstacles;
    if (index >= 0 && index < static_cast<int>(obstacles.size()))
      properties_->setObstacle(index, obstacles[static_cast<std::size_t>(index)]);
    else
      properties_->clearObstacle();
  });
  connect(workspace_, &widgets::WorkspaceView::deleteObstacleRequested, this, [this](int index) {
    if (index >= 0 && index < static_cast<int>(document_.scene().obstacles.size()))
      document_.undoStack()->push(new DeleteObstacleCommand(&document_, index));
  });
  connect(workspace_, &widgets::WorkspaceView::duplicateObstacleRequested, this,
          [this](int) { duplicateSelection(); });
  connect(workspace_, &widgets::WorkspaceView::waypointTipDragged, this,
          &MainWindow::onWaypointTipDragged);
  connect(workspace_, &widgets::WorkspaceView::cursorMoved, this, [this](QPointF world) {
    statusBar()->showMessage(tr("x = %1 m, y = %2 m").arg(world.x(), 0, 'f', 3).arg(world.y(), 0, 'f', 3));
  });

  connect(postureView_, &widgets::PostureSpaceView::waypointSelected, this,
          &MainWindow::selectWaypoint);
  connect(postureView_, &widgets::PostureSpaceView::waypointDragged, this,
          &MainWindow::onWaypointDragged);
  connect(postureView_, &widgets::PostureSpaceView::waypointInsertRequested, this,
          [this](int index, const Posture& posture) {
            document_.undoStack()->push(new InsertWaypointCommand(&document_, index, posture));
            selectWaypoint(index);
          });
  connect(postureView_, &widgets::PostureSpaceView::waypointRemoveRequested, this, [this](int k) {
    const int count = static_cast<int>(document_.scene().path.waypoints.size());
    if (k < 0 || k >= count) return;
    if (count <= 2) {
      statusBar()->showMessage(tr("A path needs at least two waypoints"), kMessageMilliseconds);
      return;
    }
    document_.undoStack()->push(new DeleteWaypointCommand(&document_, k));
    selectWaypoint(std::min(k, count - 2));
  });
  connect(postureView_, &widgets::PostureSpaceView::waypointMoveRequested, this,
          [this](int from, int to) {
            const int count = static_cast<int>(document_.scene().path.waypoints.size());
            if (from < 0 || from >= count || to < 0 || to >= count || from == to) return;
            document_.undoStack()->push(new ReorderWaypointCommand(&document_, from, to));
            selectWaypoint(to);
          });

  connect(properties_, &widgets::PropertiesPanel::editRequested, this, &MainWindow::onPropertyEdit);
  connect(properties_, &widgets::PropertiesPanel::obstacleEdited, this,
          [this](int index, const Obstacle& before, const Obstacle& after) {
            if (index < 0 || index >= static_cast<int>(document_.scene().obstacles.size())) return;
            document_.undoStack()->push(new ObstacleEditCommand(
                &document_, index, document_.scene().obstacles[static_cast<std::size_t>(index)],
                after, classifyObstacleEdit(before, after), 0));
          });
  connect(properties_, &widgets::PropertiesPanel::waypointEdited, this,
          [this](int k, const Posture&, const Posture& after) {
            const auto& waypoints = document_.scene().path.waypoints;
            if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
            document_.undoStack()->push(new WaypointMoveCommand(
                &document_, k, waypoints[static_cast<std::size_t>(k)], after, 0));
          });

  connect(errorPlot_, &widgets::ErrorPlot::compareToggled, this, &MainWindow::setCompare);
}

// ---------------------------------------------------------------- settings

void MainWindow::restoreSettings() {
  QSettings settings;
  const QByteArray geometry = settings.value("mainWindow/geometry").toByteArray();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  const QByteArray state = settings.value("mainWindow/state").toByteArray();
  if (!state.isEmpty()) restoreState(state);
  setCompare(settings.value("simulation/compare", false).toBool());
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue("mainWindow/geometry", saveGeometry());
  settings.setValue("mainWindow/state", saveState());
  settings.setValue("simulation/compare", simulation_.compare());
}

// ---------------------------------------------------------------- documents

void MainWindow::setScene(const Scene& scene, const QString& filePath) {
  const QString absolute = filePath.isEmpty() ? QString() : QFileInfo(filePath).absoluteFilePath();
  document_.reset(scene, absolute);
  updateTitle();
}

bool MainWindow::openFile(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  Result<Scene> scene = loadSceneFile(absolute.toStdString());
  if (!scene) {
    showLoadError(QString::fromStdString(scene.error()));
    return false;
  }
  setScene(*scene, absolute);
  addRecentFile(absolute);
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(absolute).fileName()),
                           kMessageMilliseconds);
  return true;
}

bool MainWindow::saveFileAs(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  const Result<std::monostate> written =
      widgets::saveBytesAtomically(absolute, QByteArray::fromStdString(sceneToJson(document_.scene())));
  if (!written) {
    // "cannot write <path>: <reason>"; the old file is as it was
    const QString message = tr("Not saved: %1").arg(QString::fromStdString(written.error()));
    statusBar()->showMessage(message, kMessageMilliseconds);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Save failed"), message,
                                QMessageBox::Ok, this);
    box->setObjectName("saveErrorBox");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return false;
  }
  document_.markSaved(absolute);
  addRecentFile(absolute);
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(absolute).fileName()),
                           kMessageMilliseconds);
  return true;
}

bool MainWindow::save() {
  if (document_.filePath().isEmpty()) return saveAsWithDialog();
  return saveFileAs(document_.filePath());
}

void MainWindow::newScene() {
  if (!maybeSave()) return;
  Scene scene = Scene::paperDefaults();
  scene.name.clear();
  setScene(scene, QString());
}

void MainWindow::openWithDialog() {
  if (!maybeSave()) return;
  const QString folder = document_.filePath().isEmpty()
                             ? exampleScenesFolder()
                             : QFileInfo(document_.filePath()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open scene"), folder, tr("PostureLab scenes (*.plab.json *.json);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

bool MainWindow::saveAsWithDialog() {
  QString suggestion = document_.filePath();
  if (suggestion.isEmpty())
    suggestion = QDir::home().filePath(
        (document_.scene().name.empty() ? QStringLiteral("scene")
                                        : QString::fromStdString(document_.scene().name)) +
        ".plab.json");
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save scene"), suggestion, tr("PostureLab scenes (*.plab.json *.json)"));
  return !path.isEmpty() && saveFileAs(path);
}

bool MainWindow::maybeSave() {
  if (!document_.isModified()) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved changes"),
      tr("The scene has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue("recentFiles", recent);
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent) {
    QAction* action = recentMenu_->addAction(QFileInfo(path).fileName());
    action->setToolTip(path);
    connect(action, &QAction::triggered, this, [this, path] {
      if (maybeSave()) openFile(path);
    });
  }
  if (recent.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
}

void MainWindow::updateTitle() {
  QString name;
  if (!document_.filePath().isEmpty())
    name = QFileInfo(document_.filePath()).fileName();
  else if (!document_.scene().name.empty())
    name = QString::fromStdString(document_.scene().name);
  else
    name = tr("Untitled");
  setWindowTitle(tr("%1[*] — PostureLab").arg(name));
  setWindowModified(document_.isModified());
}

void MainWindow::showLoadError(const QString& message) {
  statusBar()->showMessage(tr("Not opened: %1").arg(message), kMessageMilliseconds);
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open scene"),
                              tr("The scene was not opened; the current scene is unchanged."),
                              QMessageBox::Ok, this);
  box->setInformativeText(message);
  box->setObjectName("loadErrorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  clock_.pause();
  saveSettings();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (mime->hasUrls() && !mime->urls().isEmpty() && mime->urls().front().isLocalFile())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile()) return;
  event->acceptProposedAction();
  if (maybeSave()) openFile(urls.front().toLocalFile());
}

// ---------------------------------------------------------------- scene → views

void MainWindow::onSceneChanged(SceneChanges what) {
  const Scene& scene = document_.scene();
  workspace_->setObstacles(scene.obstacles);
  workspace_->setLinkWidth(scene.arm.effectiveWidth());
  const int obstacle = workspace_->selectedObstacle();
  if (obstacle >= static_cast<int>(scene.obstacles.size())) {
    workspace_->setSelectedObstacle(-1);
    properties_->clearObstacle();
  } else if (obstacle >= 0) {
    properties_->setObstacle(obstacle, scene.obstacles[static_cast<std::size_t>(obstacle)]);
  }

  postureView_->setWaypoints(scene.path.waypoints);
  const PosturePath path(scene.path.waypoints, scene.path.interpolation);
  std::vector<Posture> samples(kPathSamples);
  for (int k = 0; k < kPathSamples; ++k) samples[static_cast<std::size_t>(k)] = path.eta(k / (kPathSamples - 1.0));
  postureView_->setPath(samples);
  if (selectedWaypoint_ >= static_cast<int>(scene.path.waypoints.size()))
    selectWaypoint(static_cast<int>(scene.path.waypoints.size()) - 1);
  else
    selectWaypoint(selectedWaypoint_);

  properties_->setValues(propertiesOf(scene));
  for (QAction* action : controllerGroup_->actions())
    action->setChecked(action->data().toInt() == static_cast<int>(scene.controller.type));
  updateTitle();

  simulation_.request(scene);
  requestObstacleMap(what & (SceneChange::Obstacles | SceneChange::Other));
}

void MainWindow::selectWaypoint(int k) {
  const auto& waypoints = document_.scene().path.waypoints;
  if (k >= static_cast<int>(waypoints.size())) k = -1;
  const bool sliceChanged =
      k >= 0 && (selectedWaypoint_ < 0 ||
                 selectedWaypoint_ >= static_cast<int>(waypoints.size()) || k != selectedWaypoint_);
  selectedWaypoint_ = k;
  postureView_->setSelectedWaypoint(k);
  if (k >= 0)
    properties_->setWaypoint(k, waypoints[static_cast<std::size_t>(k)]);
  else
    properties_->clearWaypoint();
  refreshWaypointGhost();
  if (sliceChanged) requestObstacleMap(false);
}

void MainWindow::refreshWaypointGhost() {
  const Scene& scene = document_.scene();
  if (selectedWaypoint_ < 0) {
    workspace_->setWaypointGhost(-1, {});
    return;
  }
  const Posture& lambda = scene.path.waypoints[static_cast<std::size_t>(selectedWaypoint_)];
  workspace_->setWaypointGhost(selectedWaypoint_,
                               postureJoints(lambda, scene.linkLengths(), scene.arm.base));
}

void MainWindow::requestObstacleMap(bool sceneChanged) {
  const Scene& scene = document_.scene();
  const auto& waypoints = scene.path.waypoints;
  if (waypoints.empty()) return;
  const int k = selectedWaypoint_ >= 0 ? selectedWaypoint_ : 0;
  double extent = kMapMinExtent;
  for (const Posture& w : waypoints)
    extent = std::max({extent, kMapMargin * std::abs(w[kA1]), kMapMargin * std::abs(w[kA2])});
  const double alpha0 = waypoints[static_cast<std::size_t>(k)][kAlpha0];
  // Only a new scene or a new slice (α0, extent) needs a new map.
  if (!sceneChanged && mapRequested_ && alpha0 == mapAlpha0_ && extent == mapExtent_) return;
  mapRequested_ = true;
  mapAlpha0_ = alpha0;
  mapExtent_ = extent;
  obstacleMap_.request(scene, alpha0, extent);
}

void MainWindow::onSimulationFinished(std::shared_ptr<const SimulationResult> result) {
  if (!result->error.empty() || result->runs.empty()) {
    statusBar()->showMessage(tr("Not simulated: %1").arg(QString::fromStdString(result->error)),
                             kMessageMilliseconds);
    statusContact_->setText(tr("invalid scene"));
    return;
  }
  result_ = std::move(result);
  const Scene& scene = result_->scene;
  const SimulationRun& own = result_->runs.front();

  displayWorkspace_.reset();
  displayReport_.reset();
  displayWorld_.reset();
  if (!scene.obstacles.empty()) {
    Result<World> world = World::fromScene(scene);
    if (world) {
      displayWorld_.emplace(std::move(world).value());
      displayWorkspace_ = std::make_unique<WorldWorkspace>(*displayWorld_);
      displayReport_.emplace(displayWorld_->makeReport());
    }
  }

  widgets::showRunTorques(*torquePlot_, own);
  std::vector<const SimulationRun*> runs;
  for (const SimulationRun& run : result_->runs) runs.push_back(&run);
  widgets::showRunErrors(*errorPlot_, runs);
  workspace_->setTipTrails(tipTrail(own.trace, true), tipTrail(own.trace, false));
  workspace_->setLinkWidth(scene.arm.effectiveWidth());
  properties_->setSpectralRadius(own.spectralRadius);

  // A diverged run ends where it diverged: playback stops there, the banner says why (until
  // the next result, i.e. until the scene changes).
  const bool diverged = own.outcome.status == RunStatus::Diverged;
  const double shownDuration = diverged ? std::max(own.dt, own.outcome.time) : scene.timing.duration;
  clock_.setTrace(shownDuration, own.dt);
  transport_->setDuration(shownDuration);
  workspace_->setBanner(diverged ? tr("%1 diverged: %2. %3")
                                       .arg(controllerLabel(own.controller),
                                            QString::fromStdString(own.outcome.message),
                                            QString::fromStdString(own.outcome.hint))
                                 : QString());
  if (own.outcome.status == RunStatus::Diverged)
    statusBar()->showMessage(tr("%1 diverged: %2 %3")
                                 .arg(controllerLabel(own.controller),
                                      QString::fromStdString(own.outcome.message),
                                      QString::fromStdString(own.outcome.hint)),
                             kMessageMilliseconds);
  else if (!own.stabilityNote.empty())
    statusBar()->showMessage(QString::fromStdString(own.stabilityNote), kMessageMilliseconds);
  for (const std::string& note : result_->notes)
    statusBar()->showMessage(QString::fromStdString(note), kMessageMilliseconds);

  showFrame(clock_.time());
  if (fitPending_) {
    fitPending_ = false;
    workspace_->fitToScene();
    postureView_->resetView();
    torquePlot_->resetView();
    errorPlot_->resetView();
  }
}

void MainWindow::showFrame(double t) {
  transport_->setTime(t);
  torquePlot_->setPlaybackTime(t);
  errorPlot_->setPlaybackTime(t);
  if (!result_ || result_->runs.empty()) return;
  const Scene& scene = result_->scene;
  const SimulationRun& own = result_->runs.front();
  const Trace& trace = own.trace;
  if (trace.rows() == 0) return;
  const int row = rowAt(trace, t, own.dt);
  const Eigen::VectorXd lengths = scene.linkLengths();
  workspace_->setActualArm(armJoints(trace, row, JointGroup::Q, lengths, scene.arm.base));
  workspace_->setDesiredArm(armJoints(trace, row, JointGroup::QDes, lengths, scene.arm.base));
  workspace_->setTrailShownCount(row + 1);

  const double* values = trace.row(row);
  const Posture desired(values[kColA1Des], values[kColA2Des], values[kColAlpha0Des]);
  const Posture actual(values[kColA1], values[kColA2], values[kColAlpha0]);
  QVector<QPointF> curve;
  curve.reserve(kCurveSamples);
  for (const Eigen::Vector2d& p : sampleSerpenoid(desired, lengths.sum(), kCurveSamples))
    curve.push_back(QPointF(p.x() + scene.arm.base.x(), p.y() + scene.arm.base.y()));
  workspace_->setCurve(curve);
  postureView_->setPlaybackPostures(desired, actual);
  postureView_->setPlaybackMarkersVisible(true);

  QVector<int> contactObstacles;
  QVector<int> contactLinks;
  QVector<widgets::WorkspaceContact> contactPoints;
  if (own.contacts.rows() == trace.rows()) {
    // What the run recorded: Box2D's contacts with their forces, or the rigid arm's overlaps.
    for (const ContactPoint& c : own.contacts.row(row)) {
      if (!contactObstacles.contains(c.obstacle)) contactObstacles.push_back(c.obstacle);
      if (!contactLinks.contains(c.link)) contactLinks.push_back(c.link);
      contactPoints.push_back({QPointF(c.point.x(), c.point.y()), QPointF(c.normal.x(), c.normal.y()), c.normalForce});
    }
  } else if (displayWorld_ && displayWorkspace_ && displayReport_) {
    Eigen::VectorXd q(trace.links());
    for (int i = 0; i < trace.links(); ++i) q[i] = values[trace.column(JointGroup::Q, i)];
    displayWorld_->query(q, *displayWorkspace_, *displayReport_);
    for (const ObstacleContact& contact : displayReport_->obstacleContacts) {
      if (!contactObstacles.contains(contact.obstacle)) contactObstacles.push_back(contact.obstacle);
      if (!contactLinks.contains(contact.link)) contactLinks.push_back(contact.link);
    }
  }
  // One arrow scale for the run: its largest force 6 cm long.
  workspace_->setContactPoints(contactPoints, own.summary.maxContactForce > 0.0 ? 0.06 / own.summary.maxContactForce : 0.0);
  workspace_->setContacts(contactObstacles, contactLinks);

  ++framesDrawn_;
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  frameTimes_.push_back(now);
  while (!frameTimes_.empty() && frameTimes_.front() < now - 1000) frameTimes_.pop_front();
  updateStatus(row);
}

double MainWindow::framesPerSecond() const {
  if (frameTimes_.size() < 2) return 0.0;
  const double span = static_cast<double>(frameTimes_.back() - frameTimes_.front()) / 1000.0;
  return span > 0.0 ? static_cast<double>(frameTimes_.size() - 1) / span : 0.0;
}

void MainWindow::updateStatus(int row) {
  statusSpeed_->setText(tr("%1× real time").arg(clock_.speed(), 0, 'g', 3));
  if (!result_ || result_->runs.empty()) return;
  const SimulationRun& own = result_->runs.front();
  statusTime_->setText(
      tr("t = %1 / %2 s").arg(clock_.time(), 0, 'f', 3).arg(clock_.duration(), 0, 'f', 3));
  if (own.simSeconds > 0.0)
    statusSpeed_->setText(tr("%1× · sim %2× real time")
                              .arg(clock_.speed(), 0, 'g', 3)
                              .arg(result_->scene.timing.duration / own.simSeconds, 0, 'f', 0));
  statusFps_->setText(tr("%1 fps").arg(framesPerSecond(), 0, 'f', 0));
  if (row < 0) row = rowAt(own.trace, clock_.time(), own.dt);
  if (row < own.trace.rows()) {
    const double* values = own.trace.row(row);
    statusPosture_->setText(
        formatPosture(Posture(values[kColA1], values[kColA2], values[kColAlpha0])));
    statusTip_->setText(
        tr("tip (%1, %2) m").arg(values[kColTipX], 0, 'f', 3).arg(values[kColTipY], 0, 'f', 3));
    const bool contact = values[own.trace.collisionColumn()] > 0.5;
    const double force = values[own.trace.contactForceColumn()];
    const int links = static_cast<int>(values[own.trace.contactLinksColumn()]);
    statusContact_->setText(!contact    ? tr("no contact")
                            : force > 0 ? tr("⚠ contact: %n link(s), %1 N", nullptr, links).arg(force, 0, 'g', 3)
                                        : tr("⚠ contact: %n link(s) overlap", nullptr, links));
    statusContact_->setStyleSheet(contact ? "color: #d62728; font-weight: bold;" : "");
  }
  if (own.spectralRadius) {
    const bool unstable = own.stabilityLabel == StabilityLabel::Unstable;
    statusStability_->setText(tr("ρ = %1 (%2)")
                                  .arg(QString::fromStdString(formatSpectralRadius(*own.spectralRadius)),
                                       QString::fromUtf8(toString(own.stabilityLabel).data())));
    statusStability_->setStyleSheet(unstable ? "color: #d62728; font-weight: bold;" : "");
    statusStability_->setToolTip(unstable ? QString::fromStdString(own.stabilityNote)
                                          : tr("Spectral radius of the sampled loop's one-step map at "
                                               "the start: below 1 stable, 1 marginal (errors neither "
                                               "grow nor decay), above 1 unstable"));
  } else {
    statusStability_->setText(tr("ρ = —"));
    statusStability_->setToolTip(QString::fromStdString(own.stabilityNote));
  }
}

bool MainWindow::waitUntilIdle(int timeoutMilliseconds) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < timeoutMilliseconds) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    if (!simulation_.isBusy() && !obstacleMap_.isBusy() && result_) {
      QApplication::processEvents();
      return true;
    }
  }
  return false;
}

void MainWindow::showPlaybackEnd() {
  clock_.toEnd();
  showFrame(clock_.time());
}

void MainWindow::setCompare(bool on) {
  if (compareAction_->isChecked() != on) compareAction_->setChecked(on);
  errorPlot_->setCompare(on);
  simulation_.setCompare(on);
}

// ---------------------------------------------------------------- user edits

void MainWindow::onObstacleDragged(int index, const Obstacle& before, const Obstacle& after,
                                   bool, int dragId) {
  const auto& obstacles = document_.scene().obstacles;
  if (index < 0 || index >= static_cast<int>(obstacles.size())) return;
  const Obstacle& current = obstacles[static_cast<std::size_t>(index)];
  document_.undoStack()->push(new ObstacleEditCommand(&document_, index, current, after,
                                                      classifyObstacleEdit(before, after), dragId));
}

void MainWindow::onWaypointTipDragged(int k, QPointF targetTip, bool swingAlpha0, bool,
                                      int dragId) {
  const Scene& scene = document_.scene();
  const auto& waypoints = scene.path.waypoints;
  if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
  const Posture current = waypoints[static_cast<std::size_t>(k)];
  const double ell = scene.linkLengths().sum();
  const Eigen::Vector2d target = Eigen::Vector2d(targetTip.x(), targetTip.y()) - scene.arm.base;

  Result<Posture> solved = fail("no solution");
  if (!swingAlpha0) {
    // Paper's closed form (5) with α0 held, on the branch of the waypoint's own a1.
    const IkBranch branch = current[kA1] >= 0.0 ? IkBranch::Plus : IkBranch::Minus;
    solved = inverseKinematics(target, current[kAlpha0], ell, branch);
  } else {
    if (swing_.dragId != dragId) {
      // The curve end stays where it was when the drag started; α0 swings inside the
      // interval atan2(y, x) ± J0⁻¹(d/ℓ) that reaches it.
      const Eigen::Vector2d tip = serpenoidEndPoint(current, ell);
      Result<Alpha0Range> range = reachableAlpha0(tip, ell);
      if (!range) {
        workspace_->setUnreachableTarget(targetTip, QString::fromStdString(range.error()));
        return;
      }
      swing_ = {dragId, current, tip, *range,
                current[kA1] >= 0.0 ? IkBranch::Plus : IkBranch::Minus};
    }
    const double pixels = (target.x() - swing_.tip.x()) * workspace_->pixelsPerMetre();
    const double width = swing_.range.hi - swing_.range.lo;
    const double alpha0 = swing_.start[kAlpha0] + pixels * width / kSwingPixelsPerInterval;
    if (alpha0 < swing_.range.lo || alpha0 > swing_.range.hi) {
      const QString message = tr("α0 = %1 outside the reachable [%2, %3] rad")
                                  .arg(alpha0, 0, 'f', 3)
                                  .arg(swing_.range.lo, 0, 'f', 3)
                                  .arg(swing_.range.hi, 0, 'f', 3);
      workspace_->setUnreachableTarget(targetTip, message);
      statusBar()->showMessage(message, kMessageMilliseconds);
      return;
    }
    solved = inverseKinematics(swing_.tip, alpha0, ell, swing_.branch);
  }
  if (!solved) {
    const QString message = QString::fromStdString(solved.error());
    workspace_->setUnreachableTarget(targetTip, tr("out of reach"));
    statusBar()->showMessage(message, kMessageMilliseconds);
    return;
  }
  workspace_->clearUnreachableTarget();
  if (*solved == current) return;
  document_.undoStack()->push(new WaypointMoveCommand(&document_, k, current, *solved, dragId));
}

void MainWindow::onWaypointDragged(int k, const Posture&, const Posture& after, bool,
                                   int dragId) {
  const auto& waypoints = document_.scene().path.waypoints;
  if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
  if (k != selectedWaypoint_) selectWaypoint(k);
  const Posture current = waypoints[static_cast<std::size_t>(k)];
  if (after == current) return;
  document_.undoStack()->push(new WaypointMoveCommand(&document_, k, current, after, dragId));
}

void MainWindow::onPropertyEdit(const QString& key, const QVariant& value) {
  Result<QUndoCommand*> command =
      PropertyEditCommand::create(&document_, key.toStdString(), toJsonText(value));
  if (!command) {
    statusBar()->showMessage(tr("Not changed: %1").arg(QString::fromStdString(command.error())),
                             kMessageMilliseconds);
    properties_->setValues(propertiesOf(document_.scene()));
    return;
  }
  document_.undoStack()->push(*command);
}

void MainWindow::addObstacle(const Obstacle& obstacle, const QString& text) {
  const int index = static_cast<int>(document_.scene().obstacles.size());
  document_.undoStack()->push(new AddObstacleCommand(&document_, index, obstacle, text));
  workspace_->setSelectedObstacle(index);
  properties_->setObstacle(index, obstacle);
}

void MainWindow::deleteSelection() {
  const Scene& scene = document_.scene();
  const int obstacle = workspace_->selectedObstacle();
  const bool postureFocused = postureView_->isAncestorOf(QApplication::focusWidget());
  if (obstacle >= 0 && obstacle < static_cast<int>(scene.obstacles.size()) && !postureFocused) {
    document_.undoStack()->push(new DeleteObstacleCommand(&document_, obstacle));
    workspace_->setSelectedObstacle(-1);
    properties_->clearObstacle();
    return;
  }
  const int count = static_cast<int>(scene.path.waypoints.size());
  if (selectedWaypoint_ >= 0 && selectedWaypoint_ < count) {
    if (count <= 2) {
      statusBar()->showMessage(tr("A path needs at least two waypoints"), kMessageMilliseconds);
      return;
    }
    const int k = selectedWaypoint_;
    document_.undoStack()->push(new DeleteWaypointCommand(&document_, k));
    selectWaypoint(std::min(k, count - 2));
  }
}

void MainWindow::duplicateSelection() {
  const auto& obstacles = document_.scene().obstacles;
  const int index = workspace_->selectedObstacle();
  if (index < 0 || index >= static_cast<int>(obstacles.size())) return;
  Obstacle copy = shifted(obstacles[static_cast<std::size_t>(index)],
                          Eigen::Vector2d(kDuplicateOffset, -kDuplicateOffset));
  if (!copy.name.empty()) copy.name += " copy";
  addObstacle(copy, tr("Duplicate obstacle"));
}

void MainWindow::setController(ControllerType type) {
  if (document_.scene().controller.type == type) return;
  onPropertyEdit(QStringLiteral("/controller/type"), fromStd(toString(type)));
}

}  // namespace posturelab::gui
