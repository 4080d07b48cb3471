// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The document's scene in the workspace and the posture space: obstacles, the path and its
/// waypoints, the selected waypoint (marker and workspace ghost), and the obstacle map of the
/// selected waypoint's α0 slice, asked for again only when the scene or the slice changed.

#include <QObject>
#include <QString>

#include "app/gui/document/scene_document.hpp"

namespace posturelab::widgets {
class PostureSpaceView;
class WorkspaceView;
}  // namespace posturelab::widgets

namespace posturelab::gui {

class ObstacleMapRunner;
class WaypointSelection;

/// Document and selection → workspace and posture-space views, and the obstacle map.
class ScenePresenter : public QObject {
  Q_OBJECT
 public:
  /// Points on the drawn posture path.
  static constexpr int kPathSamples = 200;
  /// Smallest half-width of the obstacle map over a1 and a2 [rad], and its margin around the path.
  static constexpr double kMapMinExtent = 1.5;
  static constexpr double kMapMargin = 1.25;

  ScenePresenter(const SceneDocument* document, WaypointSelection* selection,
                 ObstacleMapRunner* obstacleMap, widgets::WorkspaceView* workspace,
                 widgets::PostureSpaceView* postureSpace, QObject* parent = nullptr);

 public slots:
  /// The scene changed (`what`): views, the selection (kept, clamped to the path) and the map.
  void showScene(posturelab::gui::SceneChanges what);

 signals:
  /// A one-line message for the status bar (the obstacle map failed).
  void message(const QString& text);

 private:
  void showSelection(int k, bool changed);
  /// Asks for the map of the selected waypoint's α0 slice if the scene or the slice changed.
  void requestObstacleMap(bool sceneChanged);

  const SceneDocument* document_;
  WaypointSelection* selection_;
  ObstacleMapRunner* obstacleMap_;
  widgets::WorkspaceView* workspace_;
  widgets::PostureSpaceView* postureSpace_;
  /// α0 [rad] and half-width [rad] of the obstacle map last asked for.
  double mapAlpha0_ = 0.0;
  double mapExtent_ = 0.0;
  bool mapRequested_ = false;
};

}  // namespace posturelab::gui
