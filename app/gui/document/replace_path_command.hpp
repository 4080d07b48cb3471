// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One undoable edit that replaces the whole posture path (waypoints and interpolation) —
/// what "Plan path" produces.

#include <vector>

#include <QUndoCommand>

#include "posturelab/core/posture.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab::gui {

class SceneDocument;

/// Replaces the scene's waypoints [rad] and interpolation; undo puts the old ones back.
class ReplacePathCommand : public QUndoCommand {
 public:
  ReplacePathCommand(SceneDocument* document, std::vector<Posture> waypoints,
                     PathInterpolation interpolation, const QString& text);
  void undo() override;
  void redo() override;

 private:
  void apply(const std::vector<Posture>& waypoints, PathInterpolation interpolation);
  SceneDocument* document_;
  std::vector<Posture> before_, after_;
  PathInterpolation interpolationBefore_, interpolationAfter_;
};

}  // namespace posturelab::gui
