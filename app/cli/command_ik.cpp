// SPDX-License-Identifier: GPL-3.0-or-later
#include <ostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli.hpp"
#include "app/cli/json_output.hpp"
#include "engine/kinematics/forward_kinematics.hpp"
#include "engine/kinematics/inverse_kinematics.hpp"
#include "engine/kinematics/posture_jacobian.hpp"
#include "engine/kinematics/serpenoid_curve.hpp"

namespace posturelab::cli {
namespace {

int badInput(std::ostream& err, const std::string& reason) {
  err << "posturelab-cli ik: " << reason << "\n";
  return kExitBadInput;
}

}  // namespace

int commandIk(const std::vector<std::string>& words, std::ostream& out, std::ostream& err) {
  const auto args = Arguments::parse(words, {{"--links", 1}, {"--link-length", 1}, {"--x", 1},
                                             {"--y", 1}, {"--alpha0", 1}, {"--branch", 1},
                                             {"--exact-tip", 0}});
  if (!args) return badInput(err, args.error());
  if (!args->positional().empty()) return badInput(err, "unexpected argument '" + args->positional().front() + "'");
  const auto arm = equalLinkArm(*args);
  if (!arm) return badInput(err, arm.error());
  const auto x = args->number("--x");
  if (!x) return badInput(err, x.error());
  const auto y = args->number("--y");
  if (!y) return badInput(err, y.error());
  const auto alpha0 = args->number("--alpha0");
  if (!alpha0) return badInput(err, alpha0.error());
  IkBranch branch = IkBranch::Plus;
  if (args->has("--branch")) {
    const std::string& word = args->values("--branch").front();
    if (word == "-") branch = IkBranch::Minus;
    else if (word != "+") return badInput(err, "--branch: expected + or -, got '" + word + "'");
  }

  const PostureJacobian map(arm->links, arm->linkLength);
  const Eigen::Vector2d target(*x, *y);
  const auto range = reachableAlpha0(target, map.curveLength());
  if (!range) {
    err << "posturelab-cli ik: " << range.error() << "\n";
    return kExitFailure;
  }
  nlohmann::json document;
  Posture lambda;
  if (args->has("--exact-tip")) {
    const auto solution = inverseKinematicsTipExact(map, target, *alpha0, branch);
    if (!solution) {
      err << "posturelab-cli ik: " << solution.error() << "\n";
      return kExitFailure;
    }
    lambda = solution->posture;
    document["closed_form"] = {{"a1", solution->closedForm[kA1]}, {"a2", solution->closedForm[kA2]}};
    document["posture_shift"] = solution->postureShift;
    document["tip_error"] = solution->tipError;
  } else {
    const auto closedForm = inverseKinematics(target, *alpha0, map.curveLength(), branch);
    if (!closedForm) {
      err << "posturelab-cli ik: " << closedForm.error() << "\n";
      return kExitFailure;
    }
    lambda = *closedForm;
  }
  const Eigen::VectorXd q = map.jointAngles(lambda);
  document["a1"] = lambda[kA1];
  document["a2"] = lambda[kA2];
  document["alpha0"] = lambda[kAlpha0];
  document["alpha0_range"] = nlohmann::json::array({range->lo, range->hi});
  document["q"] = vectorJson(q);
  document["tip"] = pointJson(tipPosition(map.linkLengths(), q));
  document["curve_end"] = pointJson(serpenoidEndPoint(lambda, map.curveLength()));
  printJson(out, document);
  return kExitOk;
}

}  // namespace posturelab::cli
