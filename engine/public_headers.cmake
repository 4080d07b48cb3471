# SPDX-License-Identifier: GPL-3.0-or-later
# The engine's public headers: what `cmake --install` puts under <prefix>/include/posturelab/
# (a consumer writes #include <posturelab/sim/simulation.hpp>) and what the API documentation
# shows. Every other engine header is internal: the engine's own sources (and this repository's
# fronts) may include it, nothing installed does. The list is closed under includes: a public
# header includes only public ones (ctest -R engine_public_headers_closed,
# tests/engine/check_public_headers.cmake). Paths are relative to engine/.
set(POSTURELAB_PUBLIC_HEADERS
  core/atomic_file.hpp core/large_block_allocator.hpp core/message_text.hpp core/number_text.hpp
  core/plane_math.hpp core/posture.hpp core/result.hpp core/run_control.hpp
  model/arm_model.hpp model/model_path.hpp model/obstacle.hpp model/scene.hpp model/scene_check.hpp
  model/scene_edit.hpp model/simulation_settings.hpp
  kinematics/forward_kinematics.hpp kinematics/inverse_kinematics.hpp
  kinematics/posture_jacobian.hpp kinematics/serpenoid_curve.hpp
  dynamics/bias_forces.hpp dynamics/dynamics_workspace.hpp dynamics/energy.hpp
  dynamics/forward_dynamics.hpp dynamics/inverse_dynamics.hpp dynamics/mass_matrix.hpp
  control/controller.hpp control/desired_trajectory.hpp control/feedforward_torque.hpp
  control/posture_path.hpp control/tabulated_timing.hpp control/time_optimal_scaling.hpp
  control/time_point.hpp control/time_scaling.hpp
  plant/collision_monitor.hpp plant/contact.hpp plant/integrator.hpp plant/plant.hpp
  plant/plant_factory.hpp plant/rigid_plant.hpp
  world/box2d_plant.hpp world/obstacle_geometry.hpp world/world.hpp
  world/world_collision_monitor.hpp
  sim/discarding_trace_sink.hpp sim/path_stability.hpp sim/run_memory.hpp sim/scene_stability.hpp
  sim/scene_timing.hpp sim/simulation.hpp sim/stability_estimate.hpp sim/stability_map.hpp sim/trace.hpp
  run/run_scene.hpp run/run_scene_cache.hpp
  io/mjcf_export.hpp io/replay_report.hpp io/run_summary_json.hpp io/scene_file.hpp io/scene_json.hpp
  io/scene_validation.hpp io/tip_path_csv.hpp io/trace_csv.hpp io/urdf_export.hpp
  batch/sweep_grid.hpp batch/sweep_runner.hpp batch/sweep_spec.hpp batch/sweep_table.hpp
  planning/obstacle_map.hpp planning/posture_planner.hpp planning/tip_path_tracker.hpp
)
