// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab.ik and fk: the serpenoid arm's kinematics with the keys of `posturelab-cli ik/fk`.
#include <cmath>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"
#include "posturelab/batch/sweep_spec.hpp"
#include "python/bindings.hpp"

namespace posturelab::python {
namespace {

/// The arm of `links` equal links of `linkLength`, checked as the command line checks it.
PostureJacobian equalLinkArm(long long links, double linkLength) {
  if (links < 1 || links > kMaxSceneLinks)
    throw py::value_error("links: must be an integer in 1 … " + std::to_string(kMaxSceneLinks) +
                          " (got " + std::to_string(links) + ")");
  if (!std::isfinite(linkLength) || linkLength <= 0.0)
    throw py::value_error("link_length: must be positive and finite (got " + shortestNumberText(linkLength) + ")");
  return PostureJacobian(static_cast<int>(links), linkLength);
}

py::array vector(const Eigen::Ref<const Eigen::VectorXd>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::array point(const Eigen::Vector2d& p) { return py::array_t<double>(2, p.data()); }

/// [[x, y], …] rows of the columns of a 2 × m matrix.
py::array points(const Eigen::Matrix2Xd& columns) {
  py::array_t<double> result({static_cast<py::ssize_t>(columns.cols()), py::ssize_t{2}});
  auto out = result.mutable_unchecked<2>();
  for (Eigen::Index j = 0; j < columns.cols(); ++j) {
    out(j, 0) = columns(0, j);
    out(j, 1) = columns(1, j);
  }
  return result;
}

}  // namespace

void bindKinematics(py::module_& module) {
  module.def(
      "ik",
      [](long long links, double linkLength, double x, double y, double alpha0, const std::string& branchName,
         bool exactTip) {
        const PostureJacobian map = equalLinkArm(links, linkLength);
        IkBranch branch = IkBranch::Plus;
        if (branchName == "-") branch = IkBranch::Minus;
        else if (branchName != "+") throw py::value_error("branch: expected '+' or '-', got '" + branchName + "'");
        const Eigen::Vector2d target(x, y);
        const auto range = reachableAlpha0(target, map.curveLength());
        if (!range) throw py::value_error(range.error());
        py::dict result;
        Posture lambda;
        if (exactTip) {
          const auto solution = inverseKinematicsTipExact(map, target, alpha0, branch);
          if (!solution) throw py::value_error(solution.error());
          lambda = solution->posture;
          py::dict closedForm;
          closedForm["a1"] = solution->closedForm[kA1];
          closedForm["a2"] = solution->closedForm[kA2];
          result["closed_form"] = closedForm;
          result["posture_shift"] = solution->postureShift;
          result["tip_error"] = solution->tipError;
        } else {
          const auto closedForm = inverseKinematics(target, alpha0, map.curveLength(), branch);
          if (!closedForm) throw py::value_error(closedForm.error());
          lambda = *closedForm;
        }
        const Eigen::VectorXd q = map.jointAngles(lambda);
        result["a1"] = lambda[kA1];
        result["a2"] = lambda[kA2];
        result["alpha0"] = lambda[kAlpha0];
        result["alpha0_range"] = point(Eigen::Vector2d(range->lo, range->hi));
        result["q"] = vector(q);
        result["tip"] = point(tipPosition(map.linkLengths(), q));
        result["curve_end"] = point(serpenoidEndPoint(lambda, map.curveLength()));
        return result;
      },
      py::arg("links"), py::arg("link_length"), py::arg("x"), py::arg("y"), py::arg("alpha0"),
      py::arg("branch") = "+", py::arg("exact_tip") = false,
      "Inverse kinematics of the serpenoid arm (paper eq. 5, 6), as posturelab-cli ik: a dict "
      "with a1, a2, alpha0, alpha0_range, q, tip, curve_end (and closed_form, posture_shift, "
      "tip_error with exact_tip). ValueError when the target cannot be reached.");

  module.def(
      "fk",
      [](long long links, double linkLength, const Eigen::Vector3d& posture) {
        const PostureJacobian map = equalLinkArm(links, linkLength);
        if (!posture.allFinite()) throw py::value_error("posture: expected 3 finite numbers (a1, a2, alpha0)");
        const Posture lambda = posture;
        const Eigen::VectorXd q = map.jointAngles(lambda);
        Eigen::Matrix2Xd joints;
        jointPositions(map.linkLengths(), q, Eigen::Vector2d::Zero(), joints);
        py::dict result;
        result["q"] = vector(q);
        result["joints"] = points(joints);
        result["tip"] = point(joints.col(joints.cols() - 1));
        result["curve_end"] = point(serpenoidEndPoint(lambda, map.curveLength()));
        return result;
      },
      py::arg("links"), py::arg("link_length"), py::arg("posture"),
      "Forward kinematics of a posture (a1, a2, alpha0), as posturelab-cli fk: a dict with q, "
      "joints (n+1 × 2), tip, curve_end.");
}

}  // namespace posturelab::python
