// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/arm_pose.hpp"

#include "posturelab/kinematics/link_directions.hpp"

namespace posturelab {

ArmPose::ArmPose(int links) : joints(Eigen::Matrix2Xd::Zero(2, links + 1)) {}

void computeArmPose(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector2d& base, ArmPose& pose) {
  const Eigen::Index n = q.size();
  if (pose.joints.cols() != n + 1) pose.joints.resize(2, n + 1);
  double* joint = pose.joints.data();  // column-major: (x_i, y_i) pairs
  joint[0] = 0.0;
  joint[1] = 0.0;
  double x = base.x();
  double y = base.y();
  forEachLinkDirection(q, [&](int i, double c, double s) {
    const double length = linkLengths[i];
    // tip: base + Σ L_i (cos θ_i, sin θ_i), summed from the base as tipPosition() does
    x += length * c;
    y += length * s;
    // p_{i+1} = p_i + L_i (cos θ_i, sin θ_i), from p_0 = 0 as jointPositions() does
    joint[2 * i + 2] = joint[2 * i] + length * c;
    joint[2 * i + 3] = joint[2 * i + 1] + length * s;
  });
  pose.tip = Eigen::Vector2d(x, y);
}

}  // namespace posturelab
