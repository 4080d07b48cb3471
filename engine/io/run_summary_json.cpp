// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/run_summary_json.hpp"

#include <nlohmann/json.hpp>

namespace posturelab {

std::string runSummaryToJson(const std::string& scene, const std::string& name,
                             const std::vector<const SimulationRun*>& runs) {
  nlohmann::ordered_json document;
  document["format"] = "posturelab-summary";
  document["version"] = 1;
  document["scene"] = scene;
  document["name"] = name;
  document["runs"] = nlohmann::ordered_json::array();
  for (const SimulationRun* run : runs) {
    nlohmann::ordered_json entry;
    entry["controller"] = std::string(toString(run->controller));
    entry["plant"] = toString(run->plant);
    entry["status"] = std::string(toString(run->outcome.status));
    entry["steps"] = run->steps;
    entry["duration"] = run->duration;
    entry["max_posture_error"] = run->summary.maxPostureError;
    entry["rms_posture_error"] = run->summary.rmsPostureError;
    entry["max_tip_error"] = run->summary.maxTipError;
    entry["rms_tip_error"] = run->summary.rmsTipError;
    entry["max_abs_torque"] = run->summary.maxAbsTorque;
    entry["sim_seconds"] = run->simSeconds;
    if (run->spectralRadius)
      entry["spectral_radius"] = *run->spectralRadius;
    else
      entry["spectral_radius"] = nullptr;
    entry["integrator"] = std::string(toString(run->integrator));
    if (run->spectralRadius)
      entry["stability"] = std::string(toString(run->stabilityLabel));
    else
      entry["stability"] = nullptr;
    if (run->pathStability) {
      entry["path_spectral_radius"] = run->pathStability->spectralRadius;
      entry["path_spectral_radius_time"] = run->pathStability->time;
    } else {
      entry["path_spectral_radius"] = nullptr;
      entry["path_spectral_radius_time"] = nullptr;
    }
    entry["dt"] = run->dt;
    entry["control_substeps"] = run->controlSubsteps;
    entry["max_contact_force"] = run->summary.maxContactForce;
    entry["contact_time"] = run->summary.contactTime;
    if (run->saturatedSteps) entry["saturated_steps"] = *run->saturatedSteps;
    if (run->maxTorqueRatio) entry["max_torque_ratio"] = *run->maxTorqueRatio;
    if (!run->outcome.message.empty()) entry["message"] = run->outcome.message;
    if (!run->outcome.hint.empty()) entry["hint"] = run->outcome.hint;
    if (!run->stabilityNote.empty() || !run->pathStabilityNote.empty()) {
      const std::string separator = run->stabilityNote.empty() || run->pathStabilityNote.empty() ? "" : "; ";
      entry["stability_warning"] = run->stabilityNote + separator + run->pathStabilityNote;
    }
    document["runs"].push_back(std::move(entry));
  }
  return document.dump(2) + "\n";
}

}  // namespace posturelab
