// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/main_window.hpp"

#include <algorithm>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTabBar>
#include <QToolBar>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "app/gui/document/autosaver.hpp"
#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_file_controller.hpp"
#include "app/gui/help_menu.hpp"
#include "app/gui/message_status_bar.hpp"
#include "app/gui/export/model_export_controller.hpp"
#include "app/gui/export/plot_exporter.hpp"
#include "app/gui/export/view_export_controller.hpp"
#include "app/gui/presenters/playback_presenter.hpp"
#include "app/gui/presenters/properties_presenter.hpp"
#include "app/gui/presenters/scene_presenter.hpp"
#include "app/gui/presenters/status_bar_presenter.hpp"
#include "app/gui/resources.hpp"
#include "app/gui/runners/background_work_bar.hpp"
#include "app/gui/runners/memory_error_dialog.hpp"
#include "app/gui/phase_plane_dock.hpp"
#include "app/gui/stability_dock.hpp"
#include "app/gui/tool_icons.hpp"
#include "app/gui/tools/obstacle_tool.hpp"
#include "app/gui/tools/path_planning_controller.hpp"
#include "app/gui/tools/tip_path_tool.hpp"
#include "app/gui/tools/waypoint_tip_tool.hpp"
#include "app/gui/tools/waypoint_tool.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/properties_panel.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/transport_bar.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  ensureResources();
  setWindowIcon(QIcon(QStringLiteral(":/icons/posturelab.svg")));
  setObjectName("MainWindow");
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  createViews();
  createParts();
  createActions();
  createMenus();
  // Each exporter adds its actions to File ▸ Export and runs long work off the GUI thread.
  plotExporter_ = new PlotExporter(this);
  exportMenu_->addAction(plotExporter_->action());
  new ViewExportController(this);
  new ModelExportController(this);
  createToolBar();
  connectParts();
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
  stability_ = new StabilityDock;
  stability_->setObjectName("stabilityView");
  stabilityDock_ = makeDock(tr("Stability"), "stabilityDock", stability_);
  phasePlane_ = new PhasePlaneDock;
  phasePlane_->setObjectName("phasePlaneView");
  phasePlaneDock_ = makeDock(tr("Phase plane"), "phasePlaneDock", phasePlane_);

  addDockWidget(Qt::RightDockWidgetArea, postureDock_);
  addDockWidget(Qt::RightDockWidgetArea, propertiesDock_);
  addDockWidget(Qt::RightDockWidgetArea, stabilityDock_);
  addDockWidget(Qt::RightDockWidgetArea, phasePlaneDock_);
  addDockWidget(Qt::BottomDockWidgetArea, torqueDock_);
  addDockWidget(Qt::BottomDockWidgetArea, errorDock_);
  splitDockWidget(torqueDock_, errorDock_, Qt::Horizontal);
  tabifyDockWidget(postureDock_, propertiesDock_);
  tabifyDockWidget(propertiesDock_, stabilityDock_);
  tabifyDockWidget(stabilityDock_, phasePlaneDock_);
  postureDock_->raise();
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  resizeDocks({postureDock_}, {480}, Qt::Horizontal);
  resizeDocks({torqueDock_, errorDock_}, {330, 330}, Qt::Vertical);
}

void MainWindow::createParts() {
  files_ = new SceneFileController(&document_, this);
  autosaver_ = new Autosaver(&document_, this);
  playback_ = new PlaybackPresenter(&clock_, {workspace_, postureView_, torquePlot_, errorPlot_, transport_}, this);
  // a long message is drawn with its advice kept, whoever shows it (the exporters too)
  auto* bar = new MessageStatusBar;
  setStatusBar(bar);
  backgroundWork_ = new BackgroundWorkBar(bar, this, &simulation_, &obstacleMap_, this);
  status_ = new StatusBarPresenter(bar, &clock_, playback_, this);
  // The scene presenter first: the properties read the workspace's obstacle selection after it.
  scenePresenter_ = new ScenePresenter(&document_, &selection_, &obstacleMap_, workspace_, postureView_, this);
  propertiesPresenter_ = new PropertiesPresenter(&document_, properties_, workspace_, this);
  obstacleTool_ = new ObstacleTool(&document_, workspace_, this);
  waypointTool_ = new WaypointTool(&document_, &selection_, postureView_, this);
  tipTool_ = new WaypointTipTool(&document_, workspace_, this);
  planning_ = new PathPlanningController(&document_, workspace_, this);
  tipPath_ = new TipPathTool(&document_, workspace_, this);
}

void MainWindow::createActions() {
  quitAction_ = new QAction(tr("&Quit"), this);
  quitAction_->setShortcut(QKeySequence::Quit);
  quitAction_->setMenuRole(QAction::QuitRole);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);

  undoAction_ = document_.undoStack()->createUndoAction(this, tr("&Undo"));
  undoAction_->setShortcut(QKeySequence::Undo);
  undoAction_->setIcon(QIcon::fromTheme("edit-undo"));
  redoAction_ = document_.undoStack()->createRedoAction(this, tr("&Redo"));
  // Ctrl+Shift+Z (the platform's Redo) and Ctrl+Y, the other common one.
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y))) redoKeys << QKeySequence(Qt::CTRL | Qt::Key_Y);
  redoAction_->setShortcuts(redoKeys);
  redoAction_->setIcon(QIcon::fromTheme("edit-redo"));

  deleteAction_ = new QAction(toolIcon(ToolIcon::Delete), tr("&Delete"), this);
  deleteAction_->setShortcut(QKeySequence::Delete);
  deleteAction_->setToolTip(tr("Delete the selected obstacle or waypoint (Del)"));
  connect(deleteAction_, &QAction::triggered, this, &MainWindow::deleteSelection);

  duplicateAction_ = new QAction(toolIcon(ToolIcon::Duplicate), tr("D&uplicate"), this);
  duplicateAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  duplicateAction_->setToolTip(tr("Duplicate the selected obstacle (Ctrl+D)"));
  connect(duplicateAction_, &QAction::triggered, obstacleTool_, &ObstacleTool::duplicateSelected);

  compareAction_ = new QAction(toolIcon(ToolIcon::Compare), tr("&Compare controllers"), this);
  compareAction_->setCheckable(true);
  compareAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
  compareAction_->setToolTip(tr("Run feedforward, PD, open loop and computed torque together (Ctrl+K)"));
  connect(compareAction_, &QAction::toggled, this, &MainWindow::setCompare);

  fitAction_ = new QAction(toolIcon(ToolIcon::Fit), tr("&Fit to scene"), this);
  fitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  fitAction_->setToolTip(tr("Fit the workspace and the posture space to the scene (Ctrl+0)"));
  connect(fitAction_, &QAction::triggered, this, [this] {
    workspace_->fitToScene();
    postureView_->resetView();
  });

  fitPostureAction_ = new QAction(tr("Fit &posture views"), this);
  fitPostureAction_->setObjectName("fitPostureAction");
  fitPostureAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
  fitPostureAction_->setToolTip(tr("Fit the three posture-space panels to the path and the waypoints (Ctrl+Shift+F)"));
  connect(fitPostureAction_, &QAction::triggered, postureView_, &widgets::PostureSpaceView::resetView);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(files_->newAction());
  file->addAction(files_->openAction());
  files_->attachRecentMenu(file->addMenu(tr("Open &Recent")));
  file->addSeparator();
  file->addAction(files_->saveAction());
  file->addAction(files_->saveAsAction());
  file->addSeparator();
  exportMenu_ = file->addMenu(tr("&Export"));
  exportMenu_->setObjectName("exportMenu");
  file->addSeparator();
  file->addAction(quitAction_);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(undoAction_);
  edit->addAction(redoAction_);
  edit->addSeparator();
  edit->addAction(obstacleTool_->addCircleAction());
  edit->addAction(obstacleTool_->addBoxAction());
  edit->addAction(obstacleTool_->addPolygonAction());
  edit->addAction(deleteAction_);
  edit->addAction(duplicateAction_);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : {postureDock_, torqueDock_, errorDock_, propertiesDock_, stabilityDock_, phasePlaneDock_})
    view->addAction(dock->toggleViewAction());
  view->addSeparator();
  view->addAction(fitAction_);
  view->addAction(fitPostureAction_);

  QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
  QMenu* controller = simulation->addMenu(tr("&Controller"));
  controller->addActions(propertiesPresenter_->controllerActions()->actions());
  simulation->addAction(compareAction_);
  simulation->addAction(backgroundWork_->cancelAction());
  simulation->addSeparator();
  simulation->addAction(planning_->planToLastWaypointAction());
  simulation->addAction(planning_->planToTipAction());
  simulation->addAction(tipPath_->drawAction());
  simulation->addAction(propertiesPresenter_->fastestTimingAction());
  simulation->addSeparator();
  simulation->addAction(transport_->playPauseAction());
  simulation->addAction(transport_->stepBackwardAction());
  simulation->addAction(transport_->stepForwardAction());
  simulation->addAction(transport_->resetAction());
  simulation->addAction(transport_->endAction());

  helpMenu_ = new HelpMenu(this);
}

void MainWindow::createToolBar() {
  QToolBar* tools = addToolBar(tr("Tools"));
  tools->setObjectName("mainToolBar");
  tools->setIconSize(QSize(22, 22));
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tools->addAction(obstacleTool_->addCircleAction());
  tools->addAction(obstacleTool_->addBoxAction());
  tools->addAction(obstacleTool_->addPolygonAction());
  tools->addSeparator();
  tools->addAction(deleteAction_);
  tools->addAction(duplicateAction_);
  tools->addSeparator();
  // The toolbar's Undo and Redo keep one word ("Undo Move obstacle" is the menu's and the
  // tooltip's), so that the buttons after them never shift as the next step changes.
  QList<QAction*> fixedWidth;
  for (QAction* source : {undoAction_, redoAction_}) {
    auto* button = new QAction(source->icon(), source == undoAction_ ? tr("Undo") : tr("Redo"), tools);
    const auto follow = [button, source] {
      button->setEnabled(source->isEnabled());
      button->setToolTip(source->text().remove(QLatin1Char('&')));
    };
    follow();
    connect(source, &QAction::changed, button, follow);
    connect(button, &QAction::triggered, source, &QAction::trigger);
    tools->addAction(button);
    fixedWidth.push_back(button);
  }
  tools->addSeparator();
  tools->addAction(compareAction_);
  tools->addAction(planning_->planToTipAction());
  tools->addAction(tipPath_->drawAction());
  tools->addAction(fitAction_);
  tools->addAction(transport_->playPauseAction());
  for (QAction* action : QList<QAction*>{deleteAction_, duplicateAction_, fitAction_} + fixedWidth)
    if (QWidget* button = tools->widgetForAction(action)) button->setProperty("iconOnly", true);
  // Qt's overflow buttons (shown when the window is too narrow) have no name of their own.
  if (auto* more = tools->findChild<QToolButton*>("qt_toolbar_ext_button")) more->setAccessibleName(tr("More tools"));
  if (auto* more = menuBar()->findChild<QToolButton*>("qt_menubar_ext_button")) more->setAccessibleName(tr("More menus"));
}

void MainWindow::connectParts() {
  // Scene → views, properties and a new simulation (debounced).
  connect(&document_, &SceneDocument::sceneChanged, scenePresenter_, &ScenePresenter::showScene);
  connect(&document_, &SceneDocument::sceneChanged, propertiesPresenter_, &PropertiesPresenter::showScene);
  connect(&document_, &SceneDocument::sceneChanged, this, [this] { simulation_.request(document_.scene()); });
  // Stability does not depend on the obstacles: an obstacle drag keeps the map.
  connect(&document_, &SceneDocument::sceneChanged, stability_, [this](SceneChanges what) {
    if (what != SceneChanges(SceneChange::Obstacles)) stability_->setScene(document_.scene());
  });
  // The phase plane follows every retiming: load, edit, waypoint drag (not obstacles: no timing).
  connect(&document_, &SceneDocument::sceneChanged, phasePlane_, [this](SceneChanges what) {
    if (what != SceneChanges(SceneChange::Obstacles)) phasePlane_->setScene(document_.scene());
  });
  // The map's marker sets Kp and Kv together: one undo step.
  connect(stability_, &StabilityDock::gainsChosen, this, [this](double kp, double kv) {
    if (auto pushed = pushGains(&document_, kp, kv); !pushed) status_->showMessage(QString::fromStdString(pushed.error()));
  });
  connect(&document_, &SceneDocument::sceneReplaced, this, [this] {
    // Nothing of the old scene stays (its run in flight is never delivered); sceneChanged,
    // which follows, requests the new one's run.
    simulation_.newScene();
    playback_->clear();
    status_->clearRun();
    workspace_->setSelectedObstacle(-1);
    propertiesPresenter_->showObstacle(-1);
    selection_.select(static_cast<int>(document_.scene().path.waypoints.size()) - 1);
  });
  connect(&selection_, &WaypointSelection::selected, propertiesPresenter_, &PropertiesPresenter::showWaypoint);
  connect(workspace_, &widgets::WorkspaceView::obstacleSelected, propertiesPresenter_,
          &PropertiesPresenter::showObstacle);
  connect(obstacleTool_, &ObstacleTool::obstacleSelected, propertiesPresenter_, &PropertiesPresenter::showObstacle);

  // Results → playback → status bar and properties.
  connect(&simulation_, &SimulationRunner::finished, playback_, &PlaybackPresenter::showResult);
  connect(backgroundWork_, &BackgroundWorkBar::message, status_, &StatusBarPresenter::showMessage);
  connect(playback_, &PlaybackPresenter::resultShown, propertiesPresenter_, &PropertiesPresenter::showResult);
  connect(playback_, &PlaybackPresenter::resultShown, status_, &StatusBarPresenter::showRunMessages);
  connect(playback_, &PlaybackPresenter::resultRefused, status_, &StatusBarPresenter::showNotSimulated);
  // A run over the memory budget (or out of memory) is said in a dialog, not only a status line.
  connect(&simulation_, &SimulationRunner::finished, this, [this](std::shared_ptr<const SimulationResult> result) {
    if (result->memoryError)
      showMemoryErrorDialog(this, *result, kWorkbenchMemoryLimit,
                            [this](double dt) { propertiesPresenter_->setTimeStep(dt); });
  });
  connect(playback_, &PlaybackPresenter::frameShown, status_, &StatusBarPresenter::showPlayback);
  connect(&clock_, &PlaybackClock::speedChanged, status_, [this] { status_->showPlayback(-1); });
  connect(workspace_, &widgets::WorkspaceView::cursorMoved, status_, &StatusBarPresenter::showCursor);

  // Everything that reports one line.
  connect(files_, &SceneFileController::message, status_, &StatusBarPresenter::showMessage);
  connect(autosaver_, &Autosaver::message, status_, &StatusBarPresenter::showMessage);
  connect(scenePresenter_, &ScenePresenter::message, status_, &StatusBarPresenter::showMessage);
  connect(propertiesPresenter_, &PropertiesPresenter::message, status_, &StatusBarPresenter::showMessage);
  connect(waypointTool_, &WaypointTool::message, status_, &StatusBarPresenter::showMessage);
  connect(tipTool_, &WaypointTipTool::message, status_, &StatusBarPresenter::showMessage);
  connect(planning_, &PathPlanningController::planFinished, status_,
          [this](bool, const QString& message) { status_->showMessage(message); });
  connect(tipPath_, &TipPathTool::trackingFinished, status_, [this](bool ok, const QString& message) {
    status_->showMessage(message);
    if (ok) postureView_->resetView();  // show the whole new η(z): how the redundancy was used
  });

  connect(errorPlot_, &widgets::ErrorPlot::compareToggled, this, &MainWindow::setCompare);
}

// ---------------------------------------------------------------- settings

void MainWindow::restoreSettings() {
  QSettings settings;
  const QByteArray geometry = settings.value("mainWindow/geometry").toByteArray();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  const QByteArray state = settings.value("mainWindow/state").toByteArray();
  if (!state.isEmpty()) docksUnsized_ = !restoreState(state);
  setCompare(settings.value("simulation/compare", false).toBool());
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue("mainWindow/geometry", saveGeometry());
  settings.setValue("mainWindow/state", saveState());
  settings.setValue("simulation/compare", simulation_.compare());
}

// ---------------------------------------------------------------- documents and state

void MainWindow::setScene(const SceneFile& file, const QString& filePath) { files_->setScene(file, filePath); }
bool MainWindow::openFile(const QString& path) { return files_->openFile(path); }
bool MainWindow::saveFileAs(const QString& path) { return files_->saveFileAs(path); }
bool MainWindow::save() { return files_->save(); }

void MainWindow::recoverScene(const SceneFile& file, const QString& originalFile) {
  files_->setScene(file, originalFile);
  document_.markRecovered();
  autosaver_->saveNow();
}

std::shared_ptr<const SimulationResult> MainWindow::result() const { return playback_->result(); }
long MainWindow::framesDrawn() const { return playback_->framesDrawn(); }
double MainWindow::framesPerSecond() const { return playback_->framesPerSecond(); }
void MainWindow::selectWaypoint(int k) { selection_.select(k); }

bool MainWindow::waitUntilIdle(int timeoutMilliseconds) {
  QElapsedTimer timer;
  timer.start();
  // Sleeps in the event loop between events (a wake-up timer bounds each sleep): a loop of
  // non-blocking processEvents kept the GUI thread at 100 % of a core while the workers ran,
  // which took a core from them and counted as GUI work in --measure-drag.
  QTimer wake;
  wake.start(kIdlePollMilliseconds);
  while (timer.elapsed() < timeoutMilliseconds) {
    QApplication::processEvents(QEventLoop::WaitForMoreEvents);
    if (!simulation_.isBusy() && !obstacleMap_.isBusy() && !phasePlane_->isComputing() && result()) {
      QApplication::processEvents();
      return true;
    }
  }
  return false;
}

void MainWindow::showPlaybackEnd() {
  clock_.toEnd();
  playback_->showFrame(clock_.time());
}

void MainWindow::setCompare(bool on) {
  if (compareAction_->isChecked() != on) compareAction_->setChecked(on);
  errorPlot_->setCompare(on);
  simulation_.setCompare(on);
}

void MainWindow::deleteSelection() {
  const bool postureFocused = postureView_->isAncestorOf(QApplication::focusWidget());
  if (!postureFocused && obstacleTool_->deleteSelected()) return;
  waypointTool_->deleteSelected();
}

// ---------------------------------------------------------------- window events

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (!docksUnsized_) return;
  docksUnsized_ = false;
  if (height() < kTabbedPlotsBelowHeight) {
    tabifyDockWidget(torqueDock_, errorDock_);
    torqueDock_->raise();
    // the dock areas' tab bars (made by the layout, the one emptied by this too) get a name
    for (QTabBar* bar : findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
      if (bar->accessibleName().isEmpty()) bar->setAccessibleName(tr("Dock tabs"));
  }
  const int right = std::min(kRightDockWidest, static_cast<int>(kRightDockShare * width()));
  const int bottom = static_cast<int>(kBottomDockShare * height());
  resizeDocks({postureDock_}, {right}, Qt::Horizontal);
  resizeDocks({torqueDock_, errorDock_}, {bottom, bottom}, Qt::Vertical);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->maybeSave()) {
    event->ignore();
    return;
  }
  clock_.pause();
  saveSettings();
  autosaver_->endSession();  // a clean end: nothing left to recover
  event->accept();
}

}  // namespace posturelab::gui
