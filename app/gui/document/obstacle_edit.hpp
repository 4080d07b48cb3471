// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What an obstacle edit is (move, resize, rotate, move one polygon vertex), told from the
/// obstacle before and after it, and the obstacle translated (Duplicate).

#include <Eigen/Core>

#include "app/gui/document/scene_commands.hpp"
#include "posturelab/model/obstacle.hpp"

namespace posturelab::gui {

/// Which kind of edit turned `before` into `after` (its undo text and merge id): a changed
/// circle radius or box size is a resize, a changed box angle a rotation, a polygon whose
/// vertices did not all shift by the same vector had one vertex moved; anything else a move.
ObstacleEditKind classifyObstacleEdit(const Obstacle& before, const Obstacle& after);

/// The obstacle translated by `offset` [m].
Obstacle shiftedObstacle(Obstacle obstacle, const Eigen::Vector2d& offset);

}  // namespace posturelab::gui
