// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Obstacle editing in the workspace: drags (move, resize, rotate, move a vertex: one undo step
/// per drag), Add circle / box / polygon at the centre of the view, Delete and Duplicate.

#include <QObject>
#include <QString>

#include "posturelab/model/obstacle.hpp"

class QAction;

namespace posturelab::widgets {
class WorkspaceView;
}

namespace posturelab::gui {

class SceneDocument;

/// Workspace obstacle intents → undo commands.
class ObstacleTool : public QObject {
  Q_OBJECT
 public:
  /// Offset of a duplicated obstacle from the original [m] (right and down).
  static constexpr double kDuplicateOffset = 0.04;

  ObstacleTool(SceneDocument* document, widgets::WorkspaceView* workspace, QObject* parent = nullptr);

  QAction* addCircleAction() const { return addCircle_; }
  QAction* addBoxAction() const { return addBox_; }
  QAction* addPolygonAction() const { return addPolygon_; }

  /// Adds `obstacle` at the end (undo text `text`) and selects it.
  void add(const Obstacle& obstacle, const QString& text);
  /// Deletes the selected obstacle; false when none is selected.
  bool deleteSelected();
  /// Duplicates the selected obstacle, shifted by kDuplicateOffset, and selects the copy.
  void duplicateSelected();

 signals:
  /// The tool selected obstacle `index` (−1: none) in the workspace.
  void obstacleSelected(int index);

 private:
  void onDragged(int index, const Obstacle& before, const Obstacle& after, bool finished, int dragId);

  SceneDocument* document_;
  widgets::WorkspaceView* workspace_;
  QAction* addCircle_;
  QAction* addBox_;
  QAction* addPolygon_;
};

}  // namespace posturelab::gui
