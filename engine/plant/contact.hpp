// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The arm touching an obstacle, as one plant step or one trace row sees it: where, which
/// link and obstacle, which way the obstacle pushes and how hard. The Box2D plant reports what
/// its solver holds (touching manifolds with a positive normal impulse, the force that stopped
/// the arm); on the rigid plant, which lets links pass through obstacles, a CollisionMonitor
/// reports the overlaps (no force: normalForce = 0).
///
/// A run keeps every row's contacts in a ContactLog (compressed rows: only contacts are stored).

#include <span>
#include <vector>

#include <Eigen/Core>

namespace posturelab {

/// One contact point between link `link` and obstacle `obstacle`.
struct ContactPoint {
  int link = 0;      ///< 0-based link in contact (link 1 = 0)
  int obstacle = 0;  ///< 0-based obstacle, scene order
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   ///< contact point, world frame [m]
  /// Unit direction of the obstacle's push on the link (from the obstacle into the link) [-];
  /// zero when unknown (an overlap so deep that the shapes' cores intersect).
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();
  /// Magnitude of the normal force on the link at this point [N] ≥ 0; 0 on a plant without
  /// contact forces (an overlap on the rigid plant).
  double normalForce = 0.0;
};

/// Σ normalForce over the points [N]: the total normal force of the obstacles on the arm.
double totalNormalForce(std::span<const ContactPoint> contacts);
/// Number of distinct links among the points.
int linksInContact(std::span<const ContactPoint> contacts);

/// The contacts of every row of a trace: rowStart[k] … rowStart[k+1] − 1 index `points`.
class ContactLog {
 public:
  /// Room for `rows` rows (allocated now); points grow as contacts appear.
  void reserve(int rows);
  /// Appends the next row's contacts (may be empty).
  void appendRow(std::span<const ContactPoint> contacts);
  /// Number of rows appended.
  int rows() const { return static_cast<int>(rowStart_.size()) - 1; }
  /// Contacts of row k, 0 ≤ k < rows(); empty outside.
  std::span<const ContactPoint> row(int k) const;
  /// Every stored point, rows in order.
  const std::vector<ContactPoint>& points() const { return points_; }

 private:
  std::vector<ContactPoint> points_;
  std::vector<int> rowStart_{0};
};

}  // namespace posturelab
