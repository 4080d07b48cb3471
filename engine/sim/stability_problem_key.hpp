// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A StabilityProblem held by value, to tell whether a later problem is the same one: what a
/// remembered stability answer is keyed by (estimateStability's start estimate, the path's
/// samples). Everything Φ depends on is compared exactly (bit for bit): both arm models by value
/// (a pointer may be reused by another model), the point (q_d, q̇_d, q̈_d), the gains, the
/// controller, the integrator, dt and the substeps. Not the cancel flag or progress.

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/sim/stability_estimate.hpp"

namespace posturelab {

/// The parts of a StabilityProblem an answer depends on, copied (see @file).
class StabilityProblemKey {
 public:
  /// Copies what `problem` asks (its models must be set: checkStabilityProblem passed).
  explicit StabilityProblemKey(const StabilityProblem& problem);
  /// Whether `problem` asks exactly what this key was made from.
  bool matches(const StabilityProblem& problem) const;

 private:
  ArmModel plant_, controller_;
  Eigen::VectorXd posture_, velocity_, acceleration_, kp_, kv_;
  ControllerType type_;
  double dt_;
  IntegratorType integrator_;
  int substeps_;
};

}  // namespace posturelab
