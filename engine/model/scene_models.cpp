// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/model/scene_models.hpp"

#include <utility>

namespace posturelab {

Result<SceneModels> buildSceneModels(const Scene& scene) {
  auto controller = scene.armModel();
  if (!controller) return controller.failure();
  auto plant = scene.plantArmModel();
  if (!plant) return plant.failure();
  auto gains = scene.controllerSettings();
  if (!gains) return gains.failure();
  return SceneModels{std::move(controller).value(), std::move(plant).value(), std::move(gains).value()};
}

}  // namespace posturelab
