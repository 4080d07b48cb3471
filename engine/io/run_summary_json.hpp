// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// summary.json of a headless run (docs/design.md section 4):
///   {"format": "posturelab-summary", "version": 1, "scene": \<scene file or name\>, "name": \<scene name\>, "runs": [ {"controller", "plant",
///    "status" (ok | diverged | collision), "steps", "max_posture_error", "rms_posture_error",
///    "max_tip_error", "rms_tip_error", "max_abs_torque", "sim_seconds", "spectral_radius",
///    plus "integrator", "stability" (the label of spectral_radius: stable | marginal | unstable),
///    "path_spectral_radius" and "path_spectral_radius_time" (the largest ρ along the path and
///    its t [s]; null when not estimated), "dt", "control_substeps", "max_contact_force" (largest total normal
///    force of the obstacles on the arm [N], 0 on the rigid plant), "contact_time" (time in
///    contact [s]: dt × rows in contact), and when there is something to say "message", "hint",
///    "stability_warning"}, … ]}
/// spectral_radius is null when it was not estimated. Doubles are written round-trip exact.

#include <string>
#include <variant>
#include <vector>

#include "posturelab/core/result.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab {

/// The summary document as text (2-space indented, trailing newline).
std::string runSummaryToJson(const std::string& scene, const std::string& name,
                             const std::vector<const SimulationRun*>& runs);

}  // namespace posturelab
