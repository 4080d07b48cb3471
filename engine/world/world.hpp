// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The collision world: the scene's static obstacles and the arm's links as shapes, and the
/// questions a controller, a map or a GUI asks of a joint vector q (or of a posture λ through
/// q = Jλ·λ): which links touch which obstacles, which non-adjacent links touch each other,
/// and how much room (clearance) every link has. Box2D 2.4's GJK distance routine (b2Distance)
/// answers every pair; Box2D stays inside world.cpp.
///
/// Shapes:
/// - link i is a capsule: the segment from joint i to joint i+1 swept by a disc of radius
///   w/2, w the link width (scene key arm.width, default L_1/4). Box2D's distance routines
///   treat a 2-vertex proxy with a radius as exactly that capsule. Adjacent links always
///   overlap at their common joint and are never reported; links i and j with |i − j| ≥ 2
///   touching is self-contact.
/// - obstacles are discs and convex polygons of ≤ 8 vertices (engine/world/obstacle_geometry.hpp),
///   with NO skin: Box2D's b2PolygonShape carries a radius b2_polygonRadius = 2·b2_linearSlop
///   = 1 cm, which on an 8 cm link would make every polygon 1 cm fatter (12% of a link). The
///   query proxies are built from the raw vertices with radius 0, so a clearance is the true
///   Euclidean gap (tests/test_world.cpp checks closed forms to kClearanceTolerance).
///
/// Length scale: queries run in metres (lengthScale = 1), relative to the arm base. Box2D's
/// length tuning (0.1–10 m, b2_linearSlop) matters for its contact solver, not for b2Distance,
/// whose only absolute threshold is FLT_EPSILON² on the search direction; its precision is
/// single-precision float, relative: ≈ 1e-7 × the coordinates, i.e. ≈ 1e-7 m here, the same
/// at any scale (measured in test_world: max clearance error vs closed forms, scale 1 and 10).
/// The option exists to measure that; the Box2D plant scales its own world (box2d_plant.hpp).
///
/// Clearance of a link: the surface-to-surface distance [m] from its capsule to the nearest
/// obstacle, 0 when touching or overlapping, +∞ when there are no obstacles (never NaN).
///
/// Threads: World is immutable and may be shared; each thread needs its own WorldWorkspace.
/// No query allocates while its contacts fit the room makeReport() reserved (4 a link and at
/// least 4096 of each kind, or every pair when there are fewer); a folded arm that touches more
/// makes the report's vectors grow.

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "posturelab/model/obstacle.hpp"
#include "posturelab/world/obstacle_geometry.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/plant/contact.hpp"

namespace posturelab {

struct Scene;

/// What the world is built from.
struct WorldDefinition {
  std::vector<Obstacle> obstacles;
  Eigen::VectorXd linkLengths;                      ///< L_i [m] > 0, size n ≥ 1
  std::optional<double> linkWidth;                  ///< capsule diameter w [m] > 0; default L_1/4
  Eigen::Vector2d base = Eigen::Vector2d::Zero();   ///< joint 1 in the world [m]
  double lengthScale = 1.0;                         ///< Box2D units per metre (see this file's description) > 0
};

/// Link `link` (0-based) touches or overlaps obstacle `obstacle` (0-based, scene order).
struct ObstacleContact {
  int link = 0;
  int obstacle = 0;
  bool operator==(const ObstacleContact&) const = default;
};

/// Links `linkA` < `linkB` − 1 (0-based, non-adjacent) touch or overlap.
struct SelfContact {
  int linkA = 0;
  int linkB = 0;
  bool operator==(const SelfContact&) const = default;
};

/// Everything World::query finds for one joint vector. Make it with World::makeReport().
struct WorldReport {
  std::vector<ObstacleContact> obstacleContacts;  ///< sorted by link, then obstacle; each pair once
  std::vector<SelfContact> selfContacts;          ///< sorted by linkA, then linkB
  Eigen::VectorXd linkClearance;                  ///< [m], size n (see @file)
  /// Any contact at all.
  bool collides() const { return !obstacleContacts.empty() || !selfContacts.empty(); }
  /// min_i linkClearance_i [m]; +∞ without obstacles.
  double minClearance() const {
    return linkClearance.size() ? linkClearance.minCoeff() : std::numeric_limits<double>::infinity();
  }
};

/// The short answer a map cell or a monitor needs.
struct WorldSummary {
  bool obstacleHit = false;  ///< some link touches some obstacle
  bool selfContact = false;  ///< some pair of non-adjacent links touches
  double clearance = std::numeric_limits<double>::infinity();  ///< min over links [m]
};

class World;

/// Per-thread scratch buffers of World's queries.
class WorldWorkspace {
 public:
  explicit WorldWorkspace(const World& world);

 private:
  friend class World;
  Eigen::VectorXd q_;         ///< q = Jλ·λ for posture queries [rad]
  Eigen::Matrix2Xd joints_;   ///< joint positions relative to the base [m]
  Eigen::Matrix4Xd linkBox_;  ///< per link: min x, min y, max x, max y of the capsule [m]
  std::vector<int> sweepOrder_;   ///< links sorted along the sweep axis (self-contact test)
  std::vector<int> sweepActive_;  ///< links whose box still overlaps the sweep position
  std::vector<int> nearPieces_;   ///< pieces whose box meets the whole arm's box (contact queries)
};

/// Obstacles and link shapes of one scene; see @file.
class World {
 public:
  /// Validates and builds; a bad obstacle (message names it, 1-based), a non-positive link
  /// length or width, a non-finite base or scale are refused.
  static Result<World> create(const WorldDefinition& definition);
  /// From a scene: its obstacles, link lengths, arm.width (default L_1/4) and arm.base.
  static Result<World> fromScene(const Scene& scene);

  int links() const;
  int obstacles() const;
  /// The convex pieces the obstacles were split into, world coordinates [m].
  const std::vector<ConvexPiece>& pieces() const;
  /// Capsule radius of link i (0-based) [m] (w/2).
  double linkRadius(int link) const;
  const Eigen::VectorXd& linkLengths() const;
  const Eigen::Vector2d& base() const;

  /// A report sized for this world (allocates; do it once, outside the hot path).
  WorldReport makeReport() const;

  /// All contacts and every link's clearance for joint angles q [rad], size n.
  void query(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws, WorldReport& report) const;
  /// Same for the posture λ (q = Jλ·λ); `map` must have n links.
  void query(const PostureJacobian& map, const Posture& lambda, WorldWorkspace& ws, WorldReport& report) const;

  /// Obstacle hit, self-contact and the smallest clearance, for q [rad] (cheaper than query).
  WorldSummary summarize(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws) const;
  WorldSummary summarize(const PostureJacobian& map, const Posture& lambda, WorldWorkspace& ws) const;

  /// The first link (from the base) touching an obstacle, with the lowest-numbered obstacle it
  /// touches; nullopt if none. Stops at the first hit: what a collision monitor calls each step.
  std::optional<ObstacleContact> firstObstacleContact(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                      WorldWorkspace& ws) const;

  /// The same for an arm already placed: `joints` are its joint positions relative to the base
  /// [m], 2×(n+1), column 0 zero (jointPositions(L, q, 0), or ArmPose::joints, which shares them
  /// with the tip error). The answer is firstObstacleContact's for that q; no allocation.
  /// Culled by bounds before Box2D is asked: a piece whose box misses the box of the whole arm
  /// is never looked at, and link i meets b2Distance only where its capsule's box meets a piece's.
  std::optional<ObstacleContact> firstObstacleContactAt(const Eigen::Ref<const Eigen::Matrix2Xd>& joints,
                                                        WorldWorkspace& ws) const;

  /// Every touching or overlapping (link, convex piece) pair at q [rad] as a contact point,
  /// replacing `out`'s contents, sorted by link: from the closest points a (on the link's
  /// segment) and b (on the piece's core) of GJK, the normal n = (a − b)/|a − b| (from the
  /// obstacle into the link) and the point b + r_piece·n on the obstacle's surface; when the
  /// cores themselves intersect, the point is a and the normal zero. normalForce is 0 (a
  /// geometric overlap has no force). Allocates only if `out` lacks capacity.
  void obstacleContactPoints(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws,
                             std::vector<ContactPoint>& out) const;
  /// The same for an arm already placed (`joints` as for firstObstacleContactAt).
  void obstacleContactPointsAt(const Eigen::Ref<const Eigen::Matrix2Xd>& joints, WorldWorkspace& ws,
                               std::vector<ContactPoint>& out) const;

 private:
  struct Impl;
  explicit World(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace posturelab
