// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// How a run gets its plant: a factory asked once per run with the scene and the kind of plant
/// it is to drive. simulate() (engine/sim/simulation.hpp) takes one; runScene
/// (engine/run/run_scene.hpp) hands it the factory that knows every kind (rigid and Box2D), so that
/// sim/ never sees Box2D.

#include <functional>
#include <memory>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/plant/plant.hpp"

namespace posturelab {

/// Builds a plant of `type` for the scene's arm (Scene::plantArmModel; a plant that simulates
/// contact also takes the scene's obstacles), or the one-line reason it cannot.
using PlantFactory = std::function<Result<std::unique_ptr<Plant>>(const Scene& scene, PlantType type)>;

/// The factory a run uses when it is given none: the rigid plant (makeRigidPlant); any other
/// kind is refused with a message that names it and runScene, which can build it.
Result<std::unique_ptr<Plant>> makeRigidPlantOnly(const Scene& scene, PlantType type);

}  // namespace posturelab
