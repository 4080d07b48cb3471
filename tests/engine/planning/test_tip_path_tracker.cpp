// SPDX-License-Identifier: GPL-3.0-or-later
// Tip path tracking through the redundancy: a path through tight-passage's gap, one that must
// swing α0 round an obstacle, refusals naming the point or segment, the 1e-6 m and 2 mm bounds
// measured densely along the resulting spline (independently of the tracker's own check), and
// the output scene validating.
#include <QtTest>

#include <atomic>
#include <string>
#include <vector>

#include "posturelab/control/posture_path.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/planning/tip_path_tracker.hpp"
#include "posturelab/run/run_scene.hpp"
#include "posturelab/world/self_clearance.hpp"
#include "posturelab/world/world.hpp"
#include "support/scene_files.hpp"

using namespace posturelab;

namespace {

/// The bounds: at the given points (tip-exact IK) and between them.
constexpr double kPointBound = 1e-6;
constexpr double kPolylineBound = 0.002;
/// Samples per knot span of the independent check (the tracker checks at ≤ 0.25 mm tip steps).
constexpr int kSamplesPerSpan = 400;

Scene loadScene(const char* file) { return testing::sceneFile(file); }

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// What an independent dense walk along the result's spline finds.
struct Walk {
  double maxPointError = 0.0;   ///< [m] at the knots of the given points
  double maxDeviation = 0.0;    ///< [m] from the segment between the bracketing points
  double minObstacleGap = std::numeric_limits<double>::infinity();  ///< [m]
  double minSelfGap = std::numeric_limits<double>::infinity();      ///< [m]
  int collisions = 0;           ///< samples touching an obstacle or itself
  double alpha0Lo = 1e9, alpha0Hi = -1e9;
};

Walk walk(const Scene& scene, const std::vector<Eigen::Vector2d>& points, const TipPathResult& result) {
  Walk w;
  const auto world = World::fromScene(scene);
  if (!world) qFatal("%s", world.error().c_str());
  WorldWorkspace ws(*world);
  const PostureJacobian map(scene.linkLengths());
  const PosturePath path(result.waypoints, result.interpolation);
  const auto& knots = path.knots();
  if (knots.size() != result.waypoints.size()) qFatal("duplicate knots");
  Eigen::Matrix2Xd joints;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int knot = result.pointWaypoints[i];
    const Eigen::Vector2d tip =
        tipPosition(scene.linkLengths(), map.jointAngles(path.eta(knots[static_cast<std::size_t>(knot)])), scene.arm.base);
    w.maxPointError = std::max(w.maxPointError, (tip - points[i]).norm());
  }
  for (std::size_t segment = 0; segment + 1 < points.size(); ++segment) {
    const int first = result.pointWaypoints[segment], last = result.pointWaypoints[segment + 1];
    for (int knot = first; knot < last; ++knot) {
      const double z0 = knots[static_cast<std::size_t>(knot)], z1 = knots[static_cast<std::size_t>(knot) + 1];
      for (int s = 0; s <= kSamplesPerSpan; ++s) {
        const Posture lambda = path.eta(z0 + (z1 - z0) * s / kSamplesPerSpan);
        const Eigen::VectorXd q = map.jointAngles(lambda);
        jointPositions(scene.linkLengths(), q, scene.arm.base, joints);
        w.maxDeviation =
            std::max(w.maxDeviation, distanceToSegment(joints.col(joints.cols() - 1), points[segment], points[segment + 1]));
        const WorldSummary summary = world->summarize(q, ws);
        if (summary.obstacleHit || summary.selfContact) ++w.collisions;
        w.minObstacleGap = std::min(w.minObstacleGap, summary.clearance);
        w.minSelfGap = std::min(w.minSelfGap, selfClearance(joints, 0.5 * scene.arm.effectiveWidth()));
        w.alpha0Lo = std::min(w.alpha0Lo, lambda[kAlpha0]);
        w.alpha0Hi = std::max(w.alpha0Hi, lambda[kAlpha0]);
      }
    }
  }
  return w;
}

/// Every bound of the issue, asserted on an independent walk; returns the walk for more checks.
Walk checkBounds(const Scene& scene, const std::vector<Eigen::Vector2d>& points, const TipPathResult& result,
                 double clearance) {
  const Walk w = walk(scene, points, result);
  if (w.maxPointError > kPointBound) qWarning("point error %g m", w.maxPointError);
  if (w.maxDeviation > kPolylineBound) qWarning("polyline deviation %g m", w.maxDeviation);
  if (w.collisions > 0) qWarning("%d colliding samples", w.collisions);
  if (w.minObstacleGap < clearance) qWarning("obstacle gap %g m", w.minObstacleGap);
  return w;
}

#define VERIFY_BOUNDS(w, clearance)                        \
  do {                                                     \
    QVERIFY((w).maxPointError <= kPointBound);             \
    QVERIFY((w).maxDeviation <= kPolylineBound);           \
    QCOMPARE((w).collisions, 0);                           \
    QVERIFY((w).minObstacleGap >= (clearance) - 1e-6);     \
    QVERIFY((w).minSelfGap >= (clearance) - 1e-6);         \
  } while (false)

/// Walls around a tip corridor, for the α0 swing: see swingsAlpha0RoundAnObstacle.
Obstacle circle(const char* name, Eigen::Vector2d center, double radius) {
  Obstacle o;
  o.shape = CircleObstacle{center, radius};
  o.name = name;
  return o;
}

}  // namespace

class TestTipPathTracker : public QObject {
  Q_OBJECT
 private slots:
  void threadsTightPassagesGap() {
    const Scene scene = loadScene("tight-passage.json");
    // The tip enters the gap between the jaws (x = 0.36 m, |y| ≤ 0.03 m) and comes out beyond.
    const std::vector<Eigen::Vector2d> points{{0.22, 0.0}, {0.36, 0.0}, {0.46, 0.0}};
    TipPathRequest request;
    request.points = points;
    request.clearance = 0.003;
    const auto result = trackTipPath(scene, request);
    QVERIFY2(result.ok(), result.error().c_str());
    const Walk w = checkBounds(scene, points, *result, request.clearance);
    VERIFY_BOUNDS(w, request.clearance);
    QCOMPARE(result->pointWaypoints.size(), points.size());
    QVERIFY(result->maxPolylineDeviation <= kPolylineBound);
    QVERIFY(result->maxPointError <= kPointBound);
    qInfo("tight passage: %zu waypoints, %d stations, min clearance %.4f m (walk %.4f), alpha0 %.3f..%.3f, %.3f s",
          result->waypoints.size(), result->stations, result->minClearance, w.minObstacleGap, result->alpha0Range.lo,
          result->alpha0Range.hi, result->planSeconds);

    // The output scene: the input with its path replaced validates and round-trips.
    Scene tracked = scene;
    tracked.path.waypoints = result->waypoints;
    tracked.path.interpolation = result->interpolation;
    const auto valid = validateScene(tracked);
    QVERIFY2(valid.ok(), valid.error().c_str());
    const auto reparsed = parseScene(sceneToJson(tracked));
    QVERIFY2(reparsed.ok(), reparsed.error().c_str());
    QVERIFY(*reparsed == tracked);
  }

  void swingsAlpha0RoundAnObstacle() {
    // A straight tip path right of the base; a disc between the base and the path's middle.
    // Without the disc the arm goes the easy way; with it α0 has to swing round the disc.
    Scene open = loadScene("paper.json");
    open.obstacles.clear();
    const std::vector<Eigen::Vector2d> points{{0.45, 0.35}, {0.45, 0.0}, {0.45, -0.35}};
    TipPathRequest request;
    request.points = points;
    const auto free = trackTipPath(open, request);
    QVERIFY2(free.ok(), free.error().c_str());

    Scene blocked = open;
    // Where the unobstructed arm passes when its tip is at the middle point.
    const PostureJacobian map(open.linkLengths());
    const Posture freeMiddle = free->waypoints[static_cast<std::size_t>(free->pointWaypoints[1])];
    Eigen::Matrix2Xd joints;
    jointPositions(open.linkLengths(), map.jointAngles(freeMiddle), open.arm.base, joints);
    blocked.obstacles.push_back(circle("blocker", joints.col(4), 0.04));
    // And where its mirror image (same α0, the other branch) would pass: α0 itself must move.
    const auto mirror = inverseKinematicsTipExact(map, points[1] - open.arm.base, freeMiddle[kAlpha0],
                                                  freeMiddle[kA1] > 0.0 ? IkBranch::Minus : IkBranch::Plus);
    QVERIFY2(mirror.ok(), mirror.error().c_str());
    jointPositions(open.linkLengths(), map.jointAngles(mirror->posture), open.arm.base, joints);
    blocked.obstacles.push_back(circle("mirror blocker", joints.col(4), 0.04));
    const auto swung = trackTipPath(blocked, request);
    QVERIFY2(swung.ok(), swung.error().c_str());
    const Walk w = checkBounds(blocked, points, *swung, request.clearance);
    VERIFY_BOUNDS(w, request.clearance);
    // The unobstructed path would hit the disc: the redundancy had to be used.
    const Walk through = walk(blocked, points, *free);
    QVERIFY(through.collisions > 0);
    const Posture swungMiddle = swung->waypoints[static_cast<std::size_t>(swung->pointWaypoints[1])];
    const double largestShift = std::abs(swungMiddle[kAlpha0] - freeMiddle[kAlpha0]);
    qInfo("swing: alpha0 %.3f..%.3f (free %.3f..%.3f), alpha0 shift at the middle point %.3f rad, %zu waypoints, %zu branch changes, %.3f s",
          swung->alpha0Range.lo, swung->alpha0Range.hi, free->alpha0Range.lo, free->alpha0Range.hi, largestShift,
          swung->waypoints.size(), swung->branchChanges.size(), swung->planSeconds);
    QVERIFY(largestShift > 0.2);

    // The tracked scene runs: feedforward keeps the actual tip near the drawn path, PD does not.
    Scene tracked = blocked;
    tracked.path.waypoints = swung->waypoints;
    tracked.path.interpolation = swung->interpolation;
    QVERIFY(validateScene(tracked).ok());
    const auto feedforward = runScene(tracked, ControllerType::Feedforward);
    const auto pd = runScene(tracked, ControllerType::Pd);
    QVERIFY2(feedforward.ok() && pd.ok(), feedforward.ok() ? pd.error().c_str() : feedforward.error().c_str());
    qInfo("swing run: max tip error feedforward %.3g m (%s), pd %.3g m (%s)", feedforward->summary.maxTipError,
          std::string(toString(feedforward->outcome.status)).c_str(), pd->summary.maxTipError,
          std::string(toString(pd->outcome.status)).c_str());
    QVERIFY(feedforward->outcome.status == RunStatus::Ok);
    QVERIFY(feedforward->summary.maxTipError < 1e-3);
    QVERIFY(feedforward->summary.maxTipError < 0.2 * pd->summary.maxTipError);
  }

  void refusesAPointOutOfReach() {
    const Scene scene = loadScene("paper.json");
    TipPathRequest request;
    request.points = {{0.4, 0.1}, {0.5, 0.1}, {0.85, 0.0}};
    const auto result = trackTipPath(scene, request);
    QVERIFY(!result.ok());
    QVERIFY2(result.error().find("point 3") != std::string::npos, result.error().c_str());
    QVERIFY2(result.error().find("outside the reach") != std::string::npos, result.error().c_str());
    QVERIFY(result.error().find('\n') == std::string::npos);
  }

  void refusesAPointInsideAnObstacle() {
    const Scene scene = loadScene("paper.json");
    TipPathRequest request;
    request.points = {{0.4, 0.1}, {0.53, -0.19}};
    const auto result = trackTipPath(scene, request);
    QVERIFY(!result.ok());
    QVERIFY2(result.error().find("point 2") != std::string::npos, result.error().c_str());
    QVERIFY2(result.error().find("inside obstacle 2 ('wall')") != std::string::npos, result.error().c_str());
  }

  void refusesASegmentThroughAnObstacle() {
    // Segment 2 crosses the upper jaw of tight-passage.
    const Scene scene = loadScene("tight-passage.json");
    TipPathRequest request;
    request.points = {{0.25, 0.2}, {0.36, 0.15}, {0.36, -0.15}};
    const auto result = trackTipPath(scene, request);
    QVERIFY(!result.ok());
    QVERIFY2(result.error().find("segment 2") != std::string::npos, result.error().c_str());
    QVERIFY2(result.error().find("without contact") != std::string::npos, result.error().c_str());
  }

  void refusesBadRequests() {
    const Scene scene = loadScene("paper.json");
    TipPathRequest request;
    request.points = {{0.4, 0.1}};
    QVERIFY(!trackTipPath(scene, request).ok());
    request.points = {{0.4, 0.1}, {0.4, 0.1}};
    const auto same = trackTipPath(scene, request);
    QVERIFY(!same.ok());
    QVERIFY2(same.error().find("points 1 and 2 coincide") != std::string::npos, same.error().c_str());
    request.points = {{0.4, 0.1}, {std::nan(""), 0.1}};
    QVERIFY(!trackTipPath(scene, request).ok());
    request.points = {{0.4, 0.1}, {0.5, 0.1}};
    request.samples = 2;
    QVERIFY(!trackTipPath(scene, request).ok());
  }

  void cancelsAndReportsProgress() {
    const Scene scene = loadScene("paper.json");
    TipPathRequest request;
    request.points = {{0.5, 0.3}, {0.6, 0.1}};
    std::vector<double> fractions;
    request.control.progress = [&](long long done, long long total) { fractions.push_back(double(done) / double(total)); };
    const auto done = trackTipPath(scene, request);
    QVERIFY2(done.ok(), done.error().c_str());
    QVERIFY(fractions.size() >= 2);
    QCOMPARE(fractions.back(), 1.0);
    QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
    std::atomic<bool> cancel{true};
    request.control.cancel = &cancel;
    const auto cancelled = trackTipPath(scene, request);
    QVERIFY(!cancelled.ok());
    QVERIFY(cancelled.error().find("cancelled") != std::string::npos);
  }

  void staysOnOneBranchWhenItCan() {
    // An open scene: no reason to change the branch.
    Scene scene = loadScene("paper.json");
    scene.obstacles.clear();
    TipPathRequest request;
    request.points = {{0.3, 0.4}, {0.6, 0.2}, {0.5, -0.3}};
    const auto result = trackTipPath(scene, request);
    QVERIFY2(result.ok(), result.error().c_str());
    QVERIFY(result->branchChanges.empty());
    const Walk w = checkBounds(scene, request.points, *result, request.clearance);
    VERIFY_BOUNDS(w, request.clearance);
  }
};

QTEST_APPLESS_MAIN(TestTipPathTracker)
#include "test_tip_path_tracker.moc"
