// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workbench's main window: the workspace view in the centre with the transport bar under
/// it; docks for the posture space, the torque and error plots and the properties; menus,
/// toolbar and a status bar (time, real-time factor, frames per second, λ, tip, contact,
/// stability). It wires the scene document, its undo stack, the simulation and obstacle-map
/// runners and the playback clock to the views. File dialogs call openFile / saveFileAs, which
/// tests call directly.

#include <deque>
#include <memory>
#include <optional>

#include <QMainWindow>
#include <QPointF>
#include <QString>

#include "app/gui/obstacle_map_runner.hpp"
#include "app/gui/playback_clock.hpp"
#include "app/gui/scene_document.hpp"
#include "app/gui/simulation_runner.hpp"
#include "engine/kinematics/inverse_kinematics.hpp"
#include "engine/world/world.hpp"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;

namespace posturelab::widgets {
class ErrorPlot;
class PostureSpaceView;
class PropertiesPanel;
class TorquePlot;
class TransportBar;
class WorkspaceView;
}  // namespace posturelab::widgets

namespace posturelab::gui {

class PathPlanningController;
class PlotExporter;

/// The PostureLab main window.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// Pixels of horizontal mouse motion that swing α0 across its whole reachable interval
  /// (Shift-drag of a waypoint's tip).
  static constexpr double kSwingPixelsPerInterval = 400.0;
  /// Most recent files remembered.
  static constexpr int kMaxRecentFiles = 8;

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // ---- documents (the dialogs call these; tests too) ----

  /// Shows `scene` as an unmodified document from `filePath` (empty: untitled).
  void setScene(const Scene& scene, const QString& filePath);
  /// Loads a scene file. On failure the current scene stays, a message box (non-blocking) and
  /// the status bar say why, and false is returned. Does not ask about unsaved changes.
  bool openFile(const QString& path);
  /// Writes the scene atomically (QSaveFile) to `path` and makes it the document's file.
  bool saveFileAs(const QString& path);
  /// Save to the current file (asks for a name when there is none).
  bool save();

  // ---- state, for tests and scripts ----

  SceneDocument* document() { return &document_; }
  PlaybackClock* clock() { return &clock_; }
  SimulationRunner* simulationRunner() { return &simulation_; }
  ObstacleMapRunner* obstacleMapRunner() { return &obstacleMap_; }
  widgets::WorkspaceView* workspaceView() const { return workspace_; }
  widgets::PostureSpaceView* postureSpaceView() const { return postureView_; }
  widgets::TorquePlot* torquePlot() const { return torquePlot_; }
  widgets::ErrorPlot* errorPlot() const { return errorPlot_; }
  widgets::PropertiesPanel* propertiesPanel() const { return properties_; }
  widgets::TransportBar* transportBar() const { return transport_; }
  /// The simulation result on display (null before the first).
  std::shared_ptr<const SimulationResult> result() const { return result_; }
  /// The selected waypoint (−1: none).
  int selectedWaypoint() const { return selectedWaypoint_; }
  /// Frames drawn so far, and the rate over the last second [frames/s].
  long framesDrawn() const { return framesDrawn_; }
  double framesPerSecond() const;
  QAction* compareAction() const { return compareAction_; }
  /// "Plan path" (to the last waypoint, or to a clicked tip target).
  PathPlanningController* pathPlanning() const { return planning_; }
  /// File ▸ Export: the export controllers add their actions here.
  QMenu* exportMenu() const { return exportMenu_; }
  /// File ▸ Export ▸ Plots (torque and error figures to PNG, PDF, SVG).
  PlotExporter* plotExporter() const { return plotExporter_; }

  /// Runs the event loop until the simulation and the obstacle map are done and on display
  /// (or `timeoutMilliseconds` passed). True when idle.
  bool waitUntilIdle(int timeoutMilliseconds);
  /// Pauses playback at the end of the trace and draws that frame.
  void showPlaybackEnd();

 public slots:
  /// Selects waypoint k (−1: none): posture view, properties, workspace ghost, map slice.
  void selectWaypoint(int k);
  /// Turns "compare controllers" on or off.
  void setCompare(bool on);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createViews();
  void createActions();
  void createMenus();
  /// The File ▸ Export controllers (plots, workspace, trace, animation).
  void createExporters();
  void createToolBar();
  void createStatusBar();
  void connectDocument();
  void restoreSettings();
  void saveSettings() const;

  void newScene();
  void openWithDialog();
  bool saveAsWithDialog();
  /// True when it is fine to discard the scene (saved, discarded, or nothing to lose).
  bool maybeSave();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void updateTitle();
  void showLoadError(const QString& message);

  void onSceneChanged(SceneChanges what);
  void onSimulationFinished(std::shared_ptr<const SimulationResult> result);
  /// Asks for the map of the selected waypoint's α0 slice if the scene or the slice changed.
  void requestObstacleMap(bool sceneChanged);
  void showFrame(double t);
  void updateStatus(int row);
  void refreshWaypointGhost();

  void onObstacleDragged(int index, const Obstacle& before, const Obstacle& after, bool finished,
                         int dragId);
  void onWaypointTipDragged(int k, QPointF targetTip, bool swingAlpha0, bool finished, int dragId);
  void onWaypointDragged(int k, const Posture& before, const Posture& after, bool finished,
                         int dragId);
  void onPropertyEdit(const QString& key, const QVariant& value);
  void addObstacle(const Obstacle& obstacle, const QString& text);
  void deleteSelection();
  void duplicateSelection();
  void setController(ControllerType type);

  SceneDocument document_;
  SimulationRunner simulation_;
  ObstacleMapRunner obstacleMap_;
  PlaybackClock clock_;

  widgets::WorkspaceView* workspace_ = nullptr;
  widgets::PostureSpaceView* postureView_ = nullptr;
  widgets::TorquePlot* torquePlot_ = nullptr;
  widgets::ErrorPlot* errorPlot_ = nullptr;
  widgets::PropertiesPanel* properties_ = nullptr;
  widgets::TransportBar* transport_ = nullptr;
  QDockWidget* postureDock_ = nullptr;
  QDockWidget* torqueDock_ = nullptr;
  QDockWidget* errorDock_ = nullptr;
  QDockWidget* propertiesDock_ = nullptr;
  QDockWidget* stabilityDock_ = nullptr;
  class StabilityDock* stability_ = nullptr;  ///< the Stability dock's map (app/gui/stability_dock.hpp)

  QAction* newAction_ = nullptr;
  QAction* openAction_ = nullptr;
  QAction* saveAction_ = nullptr;
  QAction* saveAsAction_ = nullptr;
  QAction* quitAction_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QAction* deleteAction_ = nullptr;
  QAction* duplicateAction_ = nullptr;
  QAction* addCircleAction_ = nullptr;
  QAction* addBoxAction_ = nullptr;
  QAction* addPolygonAction_ = nullptr;
  QAction* compareAction_ = nullptr;
  QAction* fitAction_ = nullptr;
  QActionGroup* controllerGroup_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* exportMenu_ = nullptr;
  PathPlanningController* planning_ = nullptr;
  PlotExporter* plotExporter_ = nullptr;

  QLabel* statusTime_ = nullptr;
  QLabel* statusSpeed_ = nullptr;
  QLabel* statusFps_ = nullptr;
  QLabel* statusPosture_ = nullptr;
  QLabel* statusTip_ = nullptr;
  QLabel* statusContact_ = nullptr;
  QLabel* statusStability_ = nullptr;
  QProgressBar* progress_ = nullptr;

  std::shared_ptr<const SimulationResult> result_;
  /// Collision world of the scene on display, for the contacts at the playback time.
  std::optional<World> displayWorld_;
  std::unique_ptr<WorldWorkspace> displayWorkspace_;
  std::optional<WorldReport> displayReport_;
  bool fitPending_ = true;
  int selectedWaypoint_ = -1;
  /// α0 [rad] and half-width [rad] of the obstacle map last asked for.
  double mapAlpha0_ = 0.0;
  double mapExtent_ = 0.0;
  bool mapRequested_ = false;

  /// The Shift-drag of a waypoint tip in progress: start posture, curve end, α0 interval.
  struct WaypointSwing {
    int dragId = 0;
    Posture start = Posture::Zero();
    Eigen::Vector2d tip = Eigen::Vector2d::Zero();  ///< relative to the base [m]
    Alpha0Range range;
    IkBranch branch = IkBranch::Plus;
  };
  WaypointSwing swing_;

  long framesDrawn_ = 0;
  std::deque<qint64> frameTimes_;  ///< ms timestamps of the frames of the last second
};

}  // namespace posturelab::gui
