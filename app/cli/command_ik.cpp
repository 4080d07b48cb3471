// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli ik: inverse kinematics of the serpenoid arm (JSON on stdout).
#include <memory>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/json_output.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"

namespace posturelab::cli {
namespace {

struct IkOptions {
  EqualLinkArm arm;
  double x = 0.0;             ///< target tip x [m]
  double y = 0.0;             ///< target tip y [m]
  double alpha0 = 0.0;        ///< α0 held [rad]
  std::string branch = "+";   ///< sign of a1: "+" or "-"
  bool exactTip = false;      ///< refine (a1, a2) until the discrete arm's tip is on the target
};

int runIk(const IkOptions& options, const CommandIo& io) {
  if (auto arm = checkEqualLinkArm(options.arm); !arm) {
    io.err << "posturelab-cli ik: " << arm.error() << "\n";
    return kExitBadInput;
  }
  const IkBranch branch = options.branch == "-" ? IkBranch::Minus : IkBranch::Plus;
  const PostureJacobian map(options.arm.links, options.arm.linkLength);
  const Eigen::Vector2d target(options.x, options.y);
  const auto range = reachableAlpha0(target, map.curveLength());
  if (!range) {
    io.err << "posturelab-cli ik: " << range.error() << "\n";
    return exitCodeOf(range.errorKind());
  }
  nlohmann::json document;
  Posture lambda;
  if (options.exactTip) {
    const auto solution = inverseKinematicsTipExact(map, target, options.alpha0, branch);
    if (!solution) {
      io.err << "posturelab-cli ik: " << solution.error() << "\n";
      return exitCodeOf(solution.errorKind());
    }
    lambda = solution->posture;
    document["closed_form"] = {{"a1", solution->closedForm[kA1]}, {"a2", solution->closedForm[kA2]}};
    document["posture_shift"] = solution->postureShift;
    document["tip_error"] = solution->tipError;
  } else {
    const auto closedForm = inverseKinematics(target, options.alpha0, map.curveLength(), branch);
    if (!closedForm) {
      io.err << "posturelab-cli ik: " << closedForm.error() << "\n";
      return exitCodeOf(closedForm.errorKind());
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
  if (auto finite = checkFiniteJson(document); !finite) {
    io.err << "posturelab-cli ik: the answer is not finite (" << finite.error() << ")\n";
    return kExitFailure;
  }
  printJson(io.out, document);
  return kExitOk;
}

}  // namespace

CommandAction defineIk(CLI::App& command) {
  auto options = std::make_shared<IkOptions>();
  addEqualLinkArmOptions(command, options->arm);
  command.add_option("--x", options->x, "target tip x [m]")
      ->option_text("X")
      ->required()
      ->check(numberBetween(-kMaxSceneExtent, kMaxSceneExtent, "m"));
  command.add_option("--y", options->y, "target tip y [m]")
      ->option_text("Y")
      ->required()
      ->check(numberBetween(-kMaxSceneExtent, kMaxSceneExtent, "m"));
  command.add_option("--alpha0", options->alpha0, "base inclination α0 held [rad]")
      ->option_text("A")
      ->required()
      ->check(numberBetween(-kMaxPostureMagnitude, kMaxPostureMagnitude, "rad"));
  command.add_option("--branch", options->branch, "sign of a1, + or - (the two mirror solutions)")
      ->option_text("+|-")
      ->default_str("+")
      ->check(oneOf({"+", "-"}, "branch"));
  command.add_flag("--exact-tip", options->exactTip,
                   "refine (a1, a2), α0 held, so that the discrete arm's tip is on the target "
                   "(without it: the paper's closed form (5), whose curve end is on the target)");
  command.footer(
      "Prints {\"a1\", \"a2\", \"alpha0\", \"alpha0_range\": [lo, hi], \"q\": [n], \"tip\": "
      "[x, y], \"curve_end\": [x, y]}; exit 1 if the target is out of reach for this α0.");
  return [options](const CommandIo& io) { return runIk(*options, io); };
}

}  // namespace posturelab::cli
