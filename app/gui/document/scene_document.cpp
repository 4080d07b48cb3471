// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/scene_document.hpp"

#include <algorithm>
#include <utility>

namespace posturelab::gui {

SceneDocument::SceneDocument(QObject* parent) : QObject(parent), scene_(Scene::paperDefaults()) {
  connect(&undoStack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

void SceneDocument::reset(const Scene& scene, const QString& filePath) {
  scene_ = scene;
  undoStack_.clear();
  undoStack_.setClean();
  const bool pathChanged = filePath != filePath_;
  filePath_ = filePath;
  if (pathChanged) emit filePathChanged(filePath_);
  emit modifiedChanged(false);
  emit sceneReplaced();
  emit sceneChanged(SceneChange::Everything);
}

void SceneDocument::markSaved(const QString& filePath) {
  const bool pathChanged = filePath != filePath_;
  filePath_ = filePath;
  undoStack_.setClean();
  if (pathChanged) emit filePathChanged(filePath_);
}

void SceneDocument::setObstacle(int index, const Obstacle& obstacle) {
  if (index < 0 || index >= static_cast<int>(scene_.obstacles.size())) return;
  scene_.obstacles[static_cast<std::size_t>(index)] = obstacle;
  emit sceneChanged(SceneChange::Obstacles);
}

void SceneDocument::insertObstacle(int index, const Obstacle& obstacle) {
  const int count = static_cast<int>(scene_.obstacles.size());
  index = std::clamp(index, 0, count);
  scene_.obstacles.insert(scene_.obstacles.begin() + index, obstacle);
  // Unknown keys stay with their obstacle: the extras list shifts with it.
  if (index < static_cast<int>(scene_.obstacleExtra.size()))
    scene_.obstacleExtra.insert(scene_.obstacleExtra.begin() + index, ExtraKeys{});
  emit sceneChanged(SceneChange::Obstacles);
}

void SceneDocument::removeObstacle(int index) {
  if (index < 0 || index >= static_cast<int>(scene_.obstacles.size())) return;
  scene_.obstacles.erase(scene_.obstacles.begin() + index);
  if (index < static_cast<int>(scene_.obstacleExtra.size()))
    scene_.obstacleExtra.erase(scene_.obstacleExtra.begin() + index);
  emit sceneChanged(SceneChange::Obstacles);
}

void SceneDocument::setWaypoint(int k, const Posture& waypoint) {
  if (k < 0 || k >= static_cast<int>(scene_.path.waypoints.size())) return;
  scene_.path.waypoints[static_cast<std::size_t>(k)] = waypoint;
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::insertWaypoint(int k, const Posture& waypoint) {
  auto& waypoints = scene_.path.waypoints;
  k = std::clamp(k, 0, static_cast<int>(waypoints.size()));
  waypoints.insert(waypoints.begin() + k, waypoint);
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::removeWaypoint(int k) {
  auto& waypoints = scene_.path.waypoints;
  if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
  waypoints.erase(waypoints.begin() + k);
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::moveWaypoint(int from, int to) {
  auto& waypoints = scene_.path.waypoints;
  const int count = static_cast<int>(waypoints.size());
  if (from < 0 || from >= count || to < 0 || to >= count || from == to) return;
  const Posture moved = waypoints[static_cast<std::size_t>(from)];
  waypoints.erase(waypoints.begin() + from);
  waypoints.insert(waypoints.begin() + to, moved);
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::replaceScene(const Scene& scene, SceneChanges what) {
  scene_ = scene;
  emit sceneChanged(what);
}

}  // namespace posturelab::gui
