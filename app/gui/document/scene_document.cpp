// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/scene_document.hpp"

#include <algorithm>
#include <utility>

#include "posturelab/sim/scene_timing.hpp"

namespace posturelab::gui {

SceneDocument::SceneDocument(QObject* parent) : QObject(parent), file_(Scene::paperDefaults()) {
  connect(&undoStack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

void SceneDocument::reset(const SceneFile& file, const QString& filePath) {
  file_ = file;
  recovered_ = false;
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
  recovered_ = false;
  undoStack_.setClean();
  if (pathChanged) emit filePathChanged(filePath_);
}

void SceneDocument::markRecovered() {
  recovered_ = true;
  undoStack_.resetClean();  // no index is clean: modified, whatever is undone
  emit modifiedChanged(true);
}

void SceneDocument::setObstacle(int index, const Obstacle& obstacle) {
  auto& obstacles = file_.scene.obstacles;
  if (index < 0 || index >= static_cast<int>(obstacles.size())) return;
  Obstacle& replaced = obstacles[static_cast<std::size_t>(index)];
  const ObstacleId id = replaced.id;
  replaced = obstacle;
  replaced.id = id;
  emit sceneChanged(SceneChange::Obstacles);
}

void SceneDocument::insertObstacle(int index, const Obstacle& obstacle) {
  auto& obstacles = file_.scene.obstacles;
  index = std::clamp(index, 0, static_cast<int>(obstacles.size()));
  Obstacle inserted = obstacle;
  // An id is one obstacle's (and its unknown keys are): a copy of one in the scene is new.
  const auto taken = [&](const Obstacle& other) { return other.id == inserted.id; };
  if (inserted.id != ObstacleId::None && std::any_of(obstacles.begin(), obstacles.end(), taken))
    inserted.id = ObstacleId::None;
  obstacles.insert(obstacles.begin() + index, std::move(inserted));
  emit sceneChanged(SceneChange::Obstacles);
}

void SceneDocument::removeObstacle(int index) {
  auto& obstacles = file_.scene.obstacles;
  if (index < 0 || index >= static_cast<int>(obstacles.size())) return;
  // Its unknown keys stay in file_.extras under its id: undo brings the obstacle back with them.
  obstacles.erase(obstacles.begin() + index);
  emit sceneChanged(SceneChange::Obstacles);
}

void SceneDocument::setWaypoint(int k, const Posture& waypoint) {
  if (k < 0 || k >= static_cast<int>(file_.scene.path.waypoints.size())) return;
  file_.scene.path.waypoints[static_cast<std::size_t>(k)] = waypoint;
  retimePath();
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::insertWaypoint(int k, const Posture& waypoint) {
  auto& waypoints = file_.scene.path.waypoints;
  k = std::clamp(k, 0, static_cast<int>(waypoints.size()));
  waypoints.insert(waypoints.begin() + k, waypoint);
  retimePath();
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::removeWaypoint(int k) {
  auto& waypoints = file_.scene.path.waypoints;
  if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
  waypoints.erase(waypoints.begin() + k);
  retimePath();
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::moveWaypoint(int from, int to) {
  auto& waypoints = file_.scene.path.waypoints;
  const int count = static_cast<int>(waypoints.size());
  if (from < 0 || from >= count || to < 0 || to >= count || from == to) return;
  const Posture moved = waypoints[static_cast<std::size_t>(from)];
  waypoints.erase(waypoints.begin() + from);
  waypoints.insert(waypoints.begin() + to, moved);
  retimePath();
  emit sceneChanged(SceneChange::Path);
}

void SceneDocument::retimePath() {
  // A time-optimal scene's duration is the retimed T of its path (about 2 ms at the default
  // grid: every drag frame); a path the motors cannot time keeps the last T, and the run says why.
  if (file_.scene.timing.profile != TimingProfile::TimeOptimal) return;
  if (auto resolved = withResolvedTiming(file_.scene)) file_.scene.timing.duration = resolved->timing.duration;
}

void SceneDocument::replaceScene(const Scene& scene, SceneChanges what) {
  file_.scene = scene;
  emit sceneChanged(what);
}

}  // namespace posturelab::gui
