// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/presenters/scene_presenter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/gui/document/waypoint_selection.hpp"
#include "app/gui/runners/obstacle_map_runner.hpp"
#include "posturelab/control/posture_path.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/trace_series.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

ScenePresenter::ScenePresenter(const SceneDocument* document, WaypointSelection* selection,
                               ObstacleMapRunner* obstacleMap, widgets::WorkspaceView* workspace,
                               widgets::PostureSpaceView* postureSpace, QObject* parent)
    : QObject(parent), document_(document), selection_(selection), obstacleMap_(obstacleMap),
      workspace_(workspace), postureSpace_(postureSpace) {
  connect(selection_, &WaypointSelection::selected, this, &ScenePresenter::showSelection);
  connect(obstacleMap_, &ObstacleMapRunner::finished, postureSpace_,
          &widgets::PostureSpaceView::setObstacleMap);
  connect(obstacleMap_, &ObstacleMapRunner::failed, this,
          [this](const QString& failure) { emit message(tr("Obstacle map: %1").arg(failure)); });
}

void ScenePresenter::showScene(SceneChanges what) {
  const Scene& scene = document_->scene();
  workspace_->setObstacles(scene.obstacles);
  workspace_->setLinkWidth(scene.arm.effectiveWidth());
  if (workspace_->selectedObstacle() >= static_cast<int>(scene.obstacles.size()))
    workspace_->setSelectedObstacle(-1);

  // The posture space shows the path: an obstacle edit leaves it as it is.
  if (what != SceneChanges(SceneChange::Obstacles)) {
    postureSpace_->setWaypoints(scene.path.waypoints);
    const PosturePath path(scene.path.waypoints, scene.path.interpolation);
    std::vector<Posture> samples(kPathSamples);
    for (int k = 0; k < kPathSamples; ++k)
      samples[static_cast<std::size_t>(k)] = path.eta(k / (kPathSamples - 1.0));
    postureSpace_->setPath(samples);
    selection_->refresh();
  }
  requestObstacleMap(what & (SceneChange::Obstacles | SceneChange::Other));
}

void ScenePresenter::showSelection(int k, bool changed) {
  postureSpace_->setSelectedWaypoint(k);
  const Scene& scene = document_->scene();
  if (k < 0)
    workspace_->setWaypointGhost(-1, {});
  else
    workspace_->setWaypointGhost(k, widgets::postureJoints(scene.path.waypoints[static_cast<std::size_t>(k)],
                                                           scene.linkLengths(), scene.arm.base));
  if (changed) requestObstacleMap(false);
}

void ScenePresenter::requestObstacleMap(bool sceneChanged) {
  const Scene& scene = document_->scene();
  const auto& waypoints = scene.path.waypoints;
  if (waypoints.empty()) return;
  const int selected = selection_->current();
  const int k = selected >= 0 ? selected : 0;
  double extent = kMapMinExtent;
  for (const Posture& w : waypoints)
    extent = std::max({extent, kMapMargin * std::abs(w[kA1]), kMapMargin * std::abs(w[kA2])});
  const double alpha0 = waypoints[static_cast<std::size_t>(k)][kAlpha0];
  // Only a new scene or a new slice (α0, extent) needs a new map.
  if (!sceneChanged && mapRequested_ && alpha0 == mapAlpha0_ && extent == mapExtent_) return;
  mapRequested_ = true;
  mapAlpha0_ = alpha0;
  mapExtent_ = extent;
  obstacleMap_->request(scene, alpha0, extent);
}

}  // namespace posturelab::gui
