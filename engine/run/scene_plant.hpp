// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The plant factory (engine/plant/plant_factory.hpp) that knows every kind of plant: the rigid
/// plant (engine/plant/rigid_plant.hpp) and the Box2D plant (engine/world/box2d_plant.hpp).
/// runScene hands it to every run it starts.

#include <memory>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/plant/plant.hpp"

namespace posturelab {

/// A plant of `type` for the scene: makeRigidPlant(scene) or makeBox2dPlant(scene).
Result<std::unique_ptr<Plant>> makeScenePlant(const Scene& scene, PlantType type);

}  // namespace posturelab
