// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli fk: forward kinematics of a posture (JSON on stdout).
#include <memory>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/json_output.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"

namespace posturelab::cli {
namespace {

struct FkOptions {
  EqualLinkArm arm;
  std::vector<double> posture;  ///< λ = (a1, a2, α0) [rad]
};

int runFk(const FkOptions& options, const CommandIo& io) {
  if (auto arm = checkEqualLinkArm(options.arm); !arm) {
    io.err << "posturelab-cli fk: " << arm.error() << "\n";
    return kExitBadInput;
  }
  const Posture lambda(options.posture[0], options.posture[1], options.posture[2]);
  const PostureJacobian map(options.arm.links, options.arm.linkLength);
  const Eigen::VectorXd q = map.jointAngles(lambda);
  Eigen::Matrix2Xd joints;
  jointPositions(map.linkLengths(), q, Eigen::Vector2d::Zero(), joints);
  nlohmann::json document;
  document["q"] = vectorJson(q);
  document["joints"] = pointsJson(joints);
  document["tip"] = pointJson(joints.col(joints.cols() - 1));
  document["curve_end"] = pointJson(serpenoidEndPoint(lambda, map.curveLength()));
  if (auto finite = checkFiniteJson(document); !finite) {
    io.err << "posturelab-cli fk: the answer is not finite (" << finite.error() << ")\n";
    return kExitFailure;
  }
  printJson(io.out, document);
  return kExitOk;
}

}  // namespace

CommandAction defineFk(CLI::App& command) {
  auto options = std::make_shared<FkOptions>();
  addEqualLinkArmOptions(command, options->arm);
  command.add_option("--posture", options->posture, "the posture λ = (a1, a2, α0) [rad]")
      ->option_text("A1 A2 ALPHA0")
      ->expected(3)
      ->required()
      ->check(numberBetween(-kMaxPostureMagnitude, kMaxPostureMagnitude, "rad"));
  command.footer("Prints {\"q\": [n], \"joints\": [[x, y], … n+1], \"tip\": [x, y], \"curve_end\": [x, y]}.");
  return [options](const CommandIo& io) { return runFk(*options, io); };
}

}  // namespace posturelab::cli
