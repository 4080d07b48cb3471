// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/run/scene_plant.hpp"

#include "posturelab/plant/rigid_plant.hpp"
#include "posturelab/world/box2d_plant.hpp"

namespace posturelab {

Result<std::unique_ptr<Plant>> makeScenePlant(const Scene& scene, PlantType type) {
  switch (type) {
    case PlantType::Box2d:
      return makeBox2dPlant(scene);
    case PlantType::Rigid:
      break;
  }
  return makeRigidPlant(scene);
}

}  // namespace posturelab
