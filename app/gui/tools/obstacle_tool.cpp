// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tools/obstacle_tool.hpp"

#include <QAction>
#include <QUndoStack>

#include "app/gui/document/obstacle_edit.hpp"
#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_document.hpp"
#include "app/gui/tool_icons.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

ObstacleTool::ObstacleTool(SceneDocument* document, widgets::WorkspaceView* workspace, QObject* parent)
    : QObject(parent),
      document_(document),
      workspace_(workspace),
      addCircle_(new QAction(toolIcon(ToolIcon::AddCircle), tr("Add &circle"), this)),
      addBox_(new QAction(toolIcon(ToolIcon::AddBox), tr("Add &box"), this)),
      addPolygon_(new QAction(toolIcon(ToolIcon::AddPolygon), tr("Add &polygon"), this)) {
  addCircle_->setToolTip(tr("Add a circular obstacle at the centre of the view"));
  connect(addCircle_, &QAction::triggered, this, [this] {
    const QPointF c = workspace_->viewCentre();
    add(Obstacle{CircleObstacle{{c.x(), c.y()}, 0.05}, {}}, tr("Add circle"));
  });
  addBox_->setToolTip(tr("Add a box obstacle at the centre of the view"));
  connect(addBox_, &QAction::triggered, this, [this] {
    const QPointF c = workspace_->viewCentre();
    add(Obstacle{BoxObstacle{{c.x(), c.y()}, {0.1, 0.06}, 0.0}, {}}, tr("Add box"));
  });
  addPolygon_->setToolTip(tr("Add a triangular obstacle at the centre of the view"));
  connect(addPolygon_, &QAction::triggered, this, [this] {
    const Eigen::Vector2d c(workspace_->viewCentre().x(), workspace_->viewCentre().y());
    PolygonObstacle triangle;
    triangle.points = {c + Eigen::Vector2d(-0.05, -0.04), c + Eigen::Vector2d(0.05, -0.04),
                       c + Eigen::Vector2d(0.0, 0.05)};
    add(Obstacle{triangle, {}}, tr("Add polygon"));
  });

  using widgets::WorkspaceView;
  connect(workspace_, &WorkspaceView::obstacleDragged, this, &ObstacleTool::onDragged);
  connect(workspace_, &WorkspaceView::deleteObstacleRequested, this, [this](int index) {
    if (index >= 0 && index < static_cast<int>(document_->scene().obstacles.size()))
      document_->undoStack()->push(new DeleteObstacleCommand(document_, index));
  });
  connect(workspace_, &WorkspaceView::duplicateObstacleRequested, this, [this](int) { duplicateSelected(); });
}

void ObstacleTool::onDragged(int index, const Obstacle& before, const Obstacle& after, bool, int dragId) {
  const auto& obstacles = document_->scene().obstacles;
  if (index < 0 || index >= static_cast<int>(obstacles.size())) return;
  const Obstacle& current = obstacles[static_cast<std::size_t>(index)];
  document_->undoStack()->push(new ObstacleEditCommand(document_, index, current, after,
                                                       classifyObstacleEdit(before, after), dragId));
}

void ObstacleTool::add(const Obstacle& obstacle, const QString& text) {
  const int index = static_cast<int>(document_->scene().obstacles.size());
  document_->undoStack()->push(new AddObstacleCommand(document_, index, obstacle, text));
  workspace_->setSelectedObstacle(index);
  emit obstacleSelected(index);
}

bool ObstacleTool::deleteSelected() {
  const int index = workspace_->selectedObstacle();
  if (index < 0 || index >= static_cast<int>(document_->scene().obstacles.size())) return false;
  document_->undoStack()->push(new DeleteObstacleCommand(document_, index));
  workspace_->setSelectedObstacle(-1);
  emit obstacleSelected(-1);
  return true;
}

void ObstacleTool::duplicateSelected() {
  const auto& obstacles = document_->scene().obstacles;
  const int index = workspace_->selectedObstacle();
  if (index < 0 || index >= static_cast<int>(obstacles.size())) return;
  Obstacle copy = shiftedObstacle(obstacles[static_cast<std::size_t>(index)],
                                  Eigen::Vector2d(kDuplicateOffset, -kDuplicateOffset));
  if (!copy.name.empty()) copy.name += " copy";
  add(copy, tr("Duplicate obstacle"));
}

}  // namespace posturelab::gui
