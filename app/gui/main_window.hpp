// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workbench's main window: the workspace view in the centre with the transport bar under
/// it; docks for the posture space, the torque and error plots and the properties; menus,
/// toolbar and a status bar. It only creates the parts and wires them: the document and its
/// file actions (app/gui/document), the runners (app/gui/runners), the presenters that show
/// the scene and the result on display (app/gui/presenters) and the tools that turn the views'
/// intents into undo commands (app/gui/tools). File dialogs call openFile / saveFileAs, which
/// tests call directly.

#include <memory>

#include <QMainWindow>
#include <QString>

#include "app/gui/document/scene_document.hpp"
#include "app/gui/document/waypoint_selection.hpp"
#include "app/gui/presenters/playback_clock.hpp"
#include "app/gui/runners/obstacle_map_runner.hpp"
#include "app/gui/runners/simulation_runner.hpp"

class QAction;
class QDockWidget;
class QMenu;

namespace posturelab::widgets {
class ErrorPlot;
class PostureSpaceView;
class PropertiesPanel;
class TorquePlot;
class TransportBar;
class WorkspaceView;
}  // namespace posturelab::widgets

namespace posturelab::gui {

class BackgroundWorkBar;
class HelpMenu;
class ObstacleTool;
class PathPlanningController;
class TipPathTool;
class PlaybackPresenter;
class PlotExporter;
class PropertiesPresenter;
class SceneFileController;
class Autosaver;
class ScenePresenter;
class StatusBarPresenter;
class WaypointTipTool;
class WaypointTool;

/// Longest sleep of MainWindow::waitUntilIdle between two checks of its condition [ms].
inline constexpr int kIdlePollMilliseconds = 5;

/// Shares of the window the right dock area (posture space, properties…) takes in width and
/// the bottom one (torques, errors) in height when the window is first shown.
inline constexpr double kRightDockShare = 0.375;
inline constexpr double kBottomDockShare = 0.36;
/// Widest the right dock area starts [px].
inline constexpr int kRightDockWidest = 480;
/// A window first shown shorter than this stacks the torque and error docks as tabs, each the
/// bottom area's whole width, instead of side by side [px]: side by side at 1280×720 each plot
/// was ≈ 400 px wide and its legend took the height of its axes.
inline constexpr int kTabbedPlotsBelowHeight = 900;

/// The PostureLab main window.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // ---- documents (the dialogs call these; tests too) ----

  /// Shows `file` (a scene, with the unknown keys of its file) as an unmodified document from
  /// `filePath` (empty: untitled).
  void setScene(const SceneFile& file, const QString& filePath);
  /// Loads a scene file. On failure the current scene stays, a message box (non-blocking) and
  /// the status bar say why, and false is returned. Does not ask about unsaved changes.
  bool openFile(const QString& path);
  /// Writes the scene atomically to `path` and makes it the document's file.
  bool saveFileAs(const QString& path);
  /// Save to the current file (asks for a name when there is none).
  bool save();
  /// Shows `file`, recovered from an autosave of `originalFile` (empty: untitled), as a
  /// modified document marked "(recovered)" whose undo history starts here, and autosaves it
  /// at once under this session.
  void recoverScene(const SceneFile& file, const QString& originalFile);

  // ---- state, for tests and scripts ----

  /// The document's autosave (app/gui/document/autosaver.hpp).
  Autosaver* autosaver() const { return autosaver_; }
  SceneDocument* document() { return &document_; }
  PlaybackClock* clock() { return &clock_; }
  SimulationRunner* simulationRunner() { return &simulation_; }
  ObstacleMapRunner* obstacleMapRunner() { return &obstacleMap_; }
  /// The runners' progress bars and Cancel (Esc) in the status bar.
  BackgroundWorkBar* backgroundWork() const { return backgroundWork_; }
  widgets::WorkspaceView* workspaceView() const { return workspace_; }
  widgets::PostureSpaceView* postureSpaceView() const { return postureView_; }
  widgets::TorquePlot* torquePlot() const { return torquePlot_; }
  widgets::ErrorPlot* errorPlot() const { return errorPlot_; }
  widgets::PropertiesPanel* propertiesPanel() const { return properties_; }
  widgets::TransportBar* transportBar() const { return transport_; }
  /// The simulation result on display (null before the first).
  std::shared_ptr<const SimulationResult> result() const;
  /// The selected waypoint (−1: none).
  int selectedWaypoint() const { return selection_.current(); }
  /// Frames drawn so far, and the rate over the last second [frames/s].
  long framesDrawn() const;
  double framesPerSecond() const;
  QAction* compareAction() const { return compareAction_; }
  /// "Plan path" (to the last waypoint, or to a clicked tip target).
  PathPlanningController* pathPlanning() const { return planning_; }
  /// "Draw tip path" (app/gui/tools/tip_path_tool.hpp).
  TipPathTool* tipPathTool() const { return tipPath_; }
  /// File ▸ Export: the export controllers add their actions here.
  QMenu* exportMenu() const { return exportMenu_; }
  /// File ▸ Export ▸ Plots (torque and error figures to PNG, PDF, SVG).
  PlotExporter* plotExporter() const { return plotExporter_; }

  /// Runs the event loop until the simulation, the obstacle map and the phase plane are done and on display
  /// (or `timeoutMilliseconds` passed). True when idle. Sleeps between events; checks at
  /// least every kIdlePollMilliseconds.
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
  /// On the first show without a saved dock layout: the docks take a share of the window as
  /// shown (kRightDockShare of its width, kBottomDockShare of its height), so that on a
  /// 1280×720 screen the workspace keeps a usable height (the fixed 480 × 330 px of a
  /// 1600×1000 window left it ~250 px).
  void showEvent(QShowEvent* event) override;

 private:
  void createViews();
  void createParts();
  void createActions();
  void createMenus();
  void createToolBar();
  void connectParts();
  void restoreSettings();
  void saveSettings() const;
  /// True until the first showEvent has sized the docks (false from the start when the
  /// settings held a dock layout).
  bool docksUnsized_ = true;
  /// Delete: the selected obstacle, or the selected waypoint when the posture space has focus
  /// (or no obstacle is selected).
  void deleteSelection();

  SceneDocument document_;
  WaypointSelection selection_{&document_};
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
  QDockWidget* phasePlaneDock_ = nullptr;
  class PhasePlaneDock* phasePlane_ = nullptr;  ///< the time-optimal phase plane (app/gui/phase_plane_dock.hpp)

  SceneFileController* files_ = nullptr;
  Autosaver* autosaver_ = nullptr;
  PlaybackPresenter* playback_ = nullptr;
  BackgroundWorkBar* backgroundWork_ = nullptr;
  StatusBarPresenter* status_ = nullptr;
  PropertiesPresenter* propertiesPresenter_ = nullptr;
  ScenePresenter* scenePresenter_ = nullptr;
  ObstacleTool* obstacleTool_ = nullptr;
  WaypointTool* waypointTool_ = nullptr;
  WaypointTipTool* tipTool_ = nullptr;
  PathPlanningController* planning_ = nullptr;
  HelpMenu* helpMenu_ = nullptr;
  TipPathTool* tipPath_ = nullptr;
  PlotExporter* plotExporter_ = nullptr;

  QAction* quitAction_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QAction* deleteAction_ = nullptr;
  QAction* duplicateAction_ = nullptr;
  QAction* compareAction_ = nullptr;
  QAction* fitAction_ = nullptr;
  QAction* fitPostureAction_ = nullptr;  ///< View ▸ Fit posture views (Ctrl+Shift+F)
  QMenu* exportMenu_ = nullptr;
};

}  // namespace posturelab::gui
