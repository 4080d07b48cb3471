// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/plant/plant_factory.hpp"

#include <string>

#include "posturelab/plant/rigid_plant.hpp"

namespace posturelab {

Result<std::unique_ptr<Plant>> makeRigidPlantOnly(const Scene& scene, PlantType type) {
  if (type != PlantType::Rigid)
    return fail("the " + std::string(toString(type)) +
                " plant is built by runScene (engine/run/run_scene.hpp); this run was given no factory for it");
  return makeRigidPlant(scene);
}

}  // namespace posturelab
