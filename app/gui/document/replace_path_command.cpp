// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/replace_path_command.hpp"

#include "app/gui/document/scene_document.hpp"

namespace posturelab::gui {

ReplacePathCommand::ReplacePathCommand(SceneDocument* document, std::vector<Posture> waypoints,
                                       PathInterpolation interpolation, const QString& text)
    : QUndoCommand(text),
      document_(document),
      before_(document->scene().path.waypoints),
      after_(std::move(waypoints)),
      interpolationBefore_(document->scene().path.interpolation),
      interpolationAfter_(interpolation) {}

void ReplacePathCommand::undo() { apply(before_, interpolationBefore_); }
void ReplacePathCommand::redo() { apply(after_, interpolationAfter_); }

void ReplacePathCommand::apply(const std::vector<Posture>& waypoints, PathInterpolation interpolation) {
  Scene scene = document_->scene();
  scene.path.waypoints = waypoints;
  scene.path.interpolation = interpolation;
  document_->replaceScene(scene, SceneChange::Path);
}

}  // namespace posturelab::gui
