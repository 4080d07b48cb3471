// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The properties panel and the Simulation ▸ Controller actions over the document: shows the
/// scene's settings, the selected obstacle and waypoint and the stability estimate; turns the
/// panel's edits into undo commands (an edit the scene refuses changes nothing and is reported).

#include <QObject>
#include <QString>

#include "posturelab/core/posture.hpp"
#include "posturelab/model/obstacle.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/scene_edit.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "widgets/properties_panel.hpp"

class QActionGroup;

namespace posturelab::widgets {
class WorkspaceView;
}

namespace posturelab::gui {

class SceneDocument;
struct SimulationResult;

/// The panel's values from a scene.
widgets::PropertiesValues propertiesOf(const Scene& scene);
/// A controller's name for people ("Open loop").
QString controllerLabel(ControllerType type);

/// Document ↔ properties panel, and the controller choice.
class PropertiesPresenter : public QObject {
  Q_OBJECT
 public:
  /// `workspace` tells which obstacle is selected.
  PropertiesPresenter(SceneDocument* document, widgets::PropertiesPanel* panel,
                      const widgets::WorkspaceView* workspace, QObject* parent = nullptr);

  /// One checkable action per controller (the scene's is checked); triggering one sets it.
  QActionGroup* controllerActions() const { return controllers_; }
  /// Simulation ▸ Fastest timing: the time-optimal profile within the scene's motor limits, one
  /// undo step (refused with the reason in the status bar when the scene has no limit).
  QAction* fastestTimingAction() const { return fastestTiming_; }

 public slots:
  /// The scene changed: the settings and the selected obstacle's details.
  void showScene();
  /// Obstacle `index` is selected (−1 or beyond the scene: none).
  void showObstacle(int index);
  /// Waypoint k is selected (−1: none).
  void showWaypoint(int k);
  /// The stability estimate of the run on display.
  void showResult(const posturelab::gui::SimulationResult& result);
  /// Makes `type` the scene's controller (one undo step).
  void setController(posturelab::ControllerType type);
  /// Sets the scene's control step dt [s] (one undo step; refused with a message when invalid).
  void setTimeStep(double dt);

 signals:
  /// A one-line message for the status bar (an edit that was refused).
  void message(const QString& text);

 private:
  /// One typed edit from the panel (merge key: see PropertiesPanel) as one undo step.
  void edit(const posturelab::SceneEdit& change, int mergeKey);

  SceneDocument* document_;
  widgets::PropertiesPanel* panel_;
  const widgets::WorkspaceView* workspace_;
  QActionGroup* controllers_;
  QAction* fastestTiming_;
};

}  // namespace posturelab::gui
