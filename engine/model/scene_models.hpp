// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The models a scene's closed loop is built from — the controller's arm, the simulated arm and
/// the gains — in one step, so that a run (simulate), the start-of-run stability estimate and
/// the stability maps build them one way and fail with the same first reason.

#include "posturelab/core/result.hpp"
#include "posturelab/model/arm_model.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// What Scene::armModel, Scene::plantArmModel and Scene::controllerSettings give together.
struct SceneModels {
  ArmModel controller;       ///< the controller's model of the arm (τ_ff, computed torque)
  ArmModel plant;            ///< the simulated arm (mass scale, tip payload applied)
  ControllerSettings gains;  ///< Kp [N·m/rad], Kv [N·m·s/rad], size n each
};

/// The models of a scene that validateScene accepted (the caller validates first: a run puts
/// its memory check between the two); the first reason there are none.
Result<SceneModels> buildSceneModels(const Scene& scene);

}  // namespace posturelab
