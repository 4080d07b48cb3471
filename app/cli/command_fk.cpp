// SPDX-License-Identifier: GPL-3.0-or-later
#include <ostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli.hpp"
#include "app/cli/json_output.hpp"
#include "engine/kinematics/forward_kinematics.hpp"
#include "engine/kinematics/posture_jacobian.hpp"
#include "engine/kinematics/serpenoid_curve.hpp"

namespace posturelab::cli {
namespace {

int badInput(std::ostream& err, const std::string& reason) {
  err << "posturelab-cli fk: " << reason << "\n";
  return kExitBadInput;
}

}  // namespace

int commandFk(const std::vector<std::string>& words, std::ostream& out, std::ostream& err) {
  const auto args = Arguments::parse(words, {{"--links", 1}, {"--link-length", 1}, {"--posture", 3}});
  if (!args) return badInput(err, args.error());
  if (!args->positional().empty()) return badInput(err, "unexpected argument '" + args->positional().front() + "'");
  const auto arm = equalLinkArm(*args);
  if (!arm) return badInput(err, arm.error());
  Posture lambda;
  for (int k = 0; k < 3; ++k) {
    const auto value = args->number("--posture", static_cast<std::size_t>(k));
    if (!value) return badInput(err, value.error());
    lambda[k] = *value;
  }

  const PostureJacobian map(arm->links, arm->linkLength);
  const Eigen::VectorXd q = map.jointAngles(lambda);
  Eigen::Matrix2Xd joints;
  jointPositions(map.linkLengths(), q, Eigen::Vector2d::Zero(), joints);
  nlohmann::json document;
  document["q"] = vectorJson(q);
  document["joints"] = pointsJson(joints);
  document["tip"] = pointJson(joints.col(joints.cols() - 1));
  document["curve_end"] = pointJson(serpenoidEndPoint(lambda, map.curveLength()));
  printJson(out, document);
  return kExitOk;
}

}  // namespace posturelab::cli
