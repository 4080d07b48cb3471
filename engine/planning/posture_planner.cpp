// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"
#include "posturelab/planning/posture_planner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <sstream>

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "posturelab/core/message_text.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/world/world.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace posturelab {
namespace {

using Clock = std::chrono::steady_clock;
using Rng = std::mt19937_64;


std::string formatPosture(const Posture& lambda) {
  return "(" + formatNumber(lambda[0]) + ", " + formatNumber(lambda[1]) + ", " +
         formatNumber(lambda[2]) + ")";
}

Posture postureOf(const ob::State* state) {
  const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1], v[2]};
}

void setState(ob::State* state, const Posture& lambda) {
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < 3; ++i) v[i] = lambda[i];
}

/// The posture space (a1, a2, α0) as OMPL sees it. Its default projection (for KPIECE's grid)
/// is the fixed orthogonal projection on (a1, a2) instead of OMPL's random linear one for
/// three dimensions, so every planner's cells are the same from run to run.
class PostureStateSpace : public ob::RealVectorStateSpace {
 public:
  PostureStateSpace() : ob::RealVectorStateSpace(3) {}
  void registerProjections() override {
    registerDefaultProjection(
        std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(this, std::vector<unsigned int>{0, 1}));
  }
};

/// Thrown out of a validity check once the time limit has passed or the caller cancelled;
/// caught by planPosturePath, which then fails naming the phase it was in.
struct PlanStopped {};

/// The validity test of @file, with its own scratch buffers (one checker per planning call).
/// Every check first asks `stop` (time limit, cancel): the limit covers the whole plan, not
/// only OMPL's search.
class PostureValidity {
 public:
  PostureValidity(const World& world, const PostureJacobian& map, double margin, std::function<bool()> stop)
      : world_(world), map_(map), margin_(margin), ws_(world), stop_(std::move(stop)) {}

  bool stopRequested() const { return stop_ && stop_(); }
  WorldSummary summary(const Posture& lambda) const {
    if (stopRequested()) throw PlanStopped{};
    return world_.summarize(map_, lambda, ws_);
  }
  bool valid(const Posture& lambda) const { return validSummary(summary(lambda)); }
  bool validSummary(const WorldSummary& s) const {
    return !s.obstacleHit && !s.selfContact && s.clearance >= margin_;
  }
  /// Every posture of the straight segment a → b at a step ≤ `step` [rad] is valid.
  bool segmentValid(const Posture& a, const Posture& b, double step) const {
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 1; k <= pieces; ++k)
      if (!valid(a + (b - a) * (static_cast<double>(k) / pieces))) return false;
    return true;
  }
  /// Why λ is not valid, in words, for messages.
  std::string reason(const Posture& lambda, const std::vector<Obstacle>& obstacles) const {
    WorldReport report = world_.makeReport();
    world_.query(map_, lambda, ws_, report);
    if (!report.obstacleContacts.empty()) {
      const ObstacleContact c = report.obstacleContacts.front();
      const std::string& name = obstacles[static_cast<std::size_t>(c.obstacle)].name;
      return "link " + std::to_string(c.link + 1) + " touches obstacle " +
             std::to_string(c.obstacle + 1) + (name.empty() ? "" : " ('" + printableText(name) + "')");
    }
    if (!report.selfContacts.empty())
      return "links " + std::to_string(report.selfContacts.front().linkA + 1) + " and " +
             std::to_string(report.selfContacts.front().linkB + 1) + " touch each other";
    return "a link is closer than the clearance margin " + formatNumber(margin_) +
           " m to an obstacle (clearance " + formatNumber(report.minClearance()) + " m)";
  }

 private:
  const World& world_;
  const PostureJacobian& map_;
  double margin_;
  mutable WorldWorkspace ws_;
  std::function<bool()> stop_;
};

class ValidityChecker : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si, const PostureValidity& validity)
      : ob::StateValidityChecker(si), validity_(validity) {}
  bool isValid(const ob::State* state) const override {
    // Past the limit every state is invalid (no exception through OMPL); its termination
    // condition ends the search at the next iteration.
    if (validity_.stopRequested()) return false;
    return si_->satisfiesBounds(state) && validity_.valid(postureOf(state));
  }

 private:
  const PostureValidity& validity_;
};

/// Uniform, near and Gaussian samples of the box from our seeded generator.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, const PostureBounds& bounds, Rng& rng)
      : ob::StateSampler(space), bounds_(bounds), rng_(rng) {}
  void sampleUniform(ob::State* state) override {
    Posture lambda;
    for (int i = 0; i < 3; ++i)
      lambda[i] = std::uniform_real_distribution<double>(bounds_.lo[i], bounds_.hi[i])(rng_);
    setState(state, lambda);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const Posture centre = postureOf(near);
    Posture lambda;
    for (int i = 0; i < 3; ++i) {
      const double lo = std::max(bounds_.lo[i], centre[i] - distance);
      const double hi = std::min(bounds_.hi[i], centre[i] + distance);
      lambda[i] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng_) : lo;
    }
    setState(state, lambda);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    const Posture centre = postureOf(mean);
    Posture lambda;
    for (int i = 0; i < 3; ++i)
      lambda[i] = std::clamp(std::normal_distribution<double>(centre[i], stdDev)(rng_),
                             bounds_.lo[i], bounds_.hi[i]);
    setState(state, lambda);
  }

 private:
  PostureBounds bounds_;
  Rng& rng_;
};

/// The tip goal: a finite, shuffled set of collision-free postures of the family reaching
/// the tip; sampleGoal cycles through it.
class TipGoalRegion : public ob::GoalSampleableRegion {
 public:
  TipGoalRegion(const ob::SpaceInformationPtr& si, std::vector<Posture> postures)
      : ob::GoalSampleableRegion(si), postures_(std::move(postures)) {
    setThreshold(1e-9);
  }
  double distanceGoal(const ob::State* state) const override {
    const Posture lambda = postureOf(state);
    double best = std::numeric_limits<double>::infinity();
    for (const Posture& goal : postures_) best = std::min(best, (goal - lambda).norm());
    return best;
  }
  void sampleGoal(ob::State* state) const override {
    setState(state, postures_[next_++ % postures_.size()]);
  }
  unsigned int maxSampleCount() const override { return static_cast<unsigned int>(postures_.size()); }

 private:
  std::vector<Posture> postures_;
  mutable std::size_t next_ = 0;
};

bool pointInPiece(const ConvexPiece& piece, const Eigen::Vector2d& p) {
  if (piece.isCircle) return (p - piece.center).norm() <= piece.radius;
  const std::size_t count = piece.vertices.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d edge = piece.vertices[(i + 1) % count] - piece.vertices[i];
    const Eigen::Vector2d toPoint = p - piece.vertices[i];
    // Counter-clockwise polygon: the point is inside when it is left of every edge.
    if (edge.x() * toPoint.y() - edge.y() * toPoint.x() < 0.0) return false;
  }
  return true;
}

ob::PlannerPtr makePlanner(PlannerAlgorithm algorithm, const ob::SpaceInformationPtr& si) {
  switch (algorithm) {
    case PlannerAlgorithm::Rrt: return std::make_shared<og::RRT>(si);
    case PlannerAlgorithm::RrtStar: return std::make_shared<og::RRTstar>(si);
    case PlannerAlgorithm::Prm: return std::make_shared<og::PRM>(si);
    case PlannerAlgorithm::Kpiece: return std::make_shared<og::KPIECE1>(si);
    case PlannerAlgorithm::RrtConnect: break;
  }
  return std::make_shared<og::RRTConnect>(si);
}

/// The collision-free postures of the family reaching `tip` (relative to the base) [m].
std::vector<Posture> goalFamily(const PostureJacobian& map, const Eigen::Vector2d& tip,
                                const Alpha0Range& range, const PlanRequest& request,
                                const PostureValidity& validity) {
  std::vector<Posture> found;
  const int samples = std::max(1, request.goalSamples);
  for (int k = 0; k < samples; ++k) {
    // Interior α0 only: at the interval's ends a1 = 0 and both branches coincide.
    const double alpha0 = range.lo + (range.hi - range.lo) * (k + 0.5) / samples;
    for (const IkBranch branch : {IkBranch::Plus, IkBranch::Minus}) {
      const auto solution = inverseKinematicsTipExact(map, tip, alpha0, branch);
      if (!solution.ok()) continue;
      const Posture& lambda = solution->posture;
      if ((lambda.array() < request.bounds.lo.array()).any() ||
          (lambda.array() > request.bounds.hi.array()).any())
        continue;
      if (validity.valid(lambda)) found.push_back(lambda);
    }
  }
  return found;
}

/// Greedy shortcut: from each kept vertex, jump to the farthest vertex a valid segment reaches.
std::vector<Posture> shortcut(const std::vector<Posture>& path, const PostureValidity& validity,
                              double step) {
  std::vector<Posture> kept{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t next = i + 1;
    for (std::size_t j = path.size() - 1; j > i + 1; --j) {
      if (validity.segmentValid(path[i], path[j], step)) {
        next = j;
        break;
      }
    }
    kept.push_back(path[next]);
    i = next;
  }
  return kept;
}

/// Samples the interpolated path at a posture-space step ≤ `step`; returns the first invalid
/// z (or a negative number) and the smallest clearance seen [m].
std::pair<double, double> firstInvalid(const PosturePath& path, const PostureValidity& validity,
                                       double step) {
  double length = 0.0;
  const auto& points = path.knotPostures();
  for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
  // A natural spline is longer than its chords; sample twice as densely as the chords need.
  const int samples = std::max(2, static_cast<int>(std::ceil(2.0 * length / step)) + 1);
  double minClearance = std::numeric_limits<double>::infinity();
  for (int s = 0; s < samples; ++s) {
    const double z = static_cast<double>(s) / (samples - 1);
    const WorldSummary summary = validity.summary(path.eta(z));
    minClearance = std::min(minClearance, summary.clearance);
    if (!validity.validSummary(summary)) return {z, minClearance};
  }
  return {-1.0, minClearance};
}

void widen(PostureBounds& bounds, const Posture& lambda) {
  bounds.lo = bounds.lo.cwiseMin(lambda);
  bounds.hi = bounds.hi.cwiseMax(lambda);
}

}  // namespace

void seedPlannerProcess(std::uint64_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
}

namespace {

Result<PlanResult> planWithin(const Scene& scene, const PlanRequest& request, Clock::time_point started,
                              const std::function<bool()>& stop, std::string& phase);

}  // namespace

Result<PlanResult> planPosturePath(const Scene& scene, const PlanRequest& request) {
  const auto started = Clock::now();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  if (!(request.timeLimit > 0.0) || !std::isfinite(request.timeLimit))
    return fail("plan: the time limit must be a positive number of seconds");
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                      std::min(request.timeLimit, 1e9)));
  auto cancelled = [&] { return request.control.cancelled(); };
  const std::function<bool()> stop = [&] { return cancelled() || Clock::now() >= deadline; };
  std::string phase = "setting up";
  try {
    return planWithin(scene, request, started, stop, phase);
  } catch (const PlanStopped&) {
    if (cancelled()) return fail(FailureKind::Cancelled, "plan: cancelled");
    return fail("plan: stopped at the time limit of " + formatNumber(request.timeLimit) + " s while " + phase +
                "; try a longer --time-limit" + (scene.links() > 1000 ? " or fewer links" : ""));
  }
}

namespace {

Result<PlanResult> planWithin(const Scene& scene, const PlanRequest& request, Clock::time_point started,
                              const std::function<bool()>& stop, std::string& phase) {
  if (!(request.checkStep > 0.0) || !(request.clearanceMargin >= 0.0))
    return fail("plan: the check step must be > 0 and the clearance margin ≥ 0");
  if (!request.start.allFinite()) return fail("plan: the start posture is not finite");
  if (auto bounded = checkPostureMagnitude(request.start, "plan: start posture"); !bounded) return bounded.failure();

  auto world = World::fromScene(scene);
  if (!world) return fail("plan: " + world.error());
  const PostureJacobian map(scene.linkLengths());
  const PostureValidity validity(*world, map, request.clearanceMargin, stop);
  auto report = [&](double fraction) { request.control.reportFraction(fraction); };
  auto cancelled = [&] { return request.control.cancelled(); };

  phase = "checking the start posture";
  if (!validity.valid(request.start))
    return fail("plan: the start posture " + formatPosture(request.start) + " is not free: " +
                validity.reason(request.start, scene.obstacles));

  PostureBounds bounds = request.bounds;
  widen(bounds, request.start);
  PlanRequest widened = request;
  widened.bounds = bounds;

  std::vector<Posture> goals;
  phase = "checking the goal";
  if (const auto* goalPosture = std::get_if<Posture>(&request.goal)) {
    if (!goalPosture->allFinite()) return fail("plan: the goal posture is not finite");
    if (auto bounded = checkPostureMagnitude(*goalPosture, "plan: goal posture"); !bounded) return bounded.failure();
    if ((*goalPosture - request.start).norm() < kMinWaypointSpacing)
      return fail("plan: the goal posture " + formatPosture(*goalPosture) +
                  " is the start posture (the scene's first waypoint): nothing to plan");
    if (!validity.valid(*goalPosture))
      return fail("plan: the goal posture " + formatPosture(*goalPosture) + " is not free: " +
                  validity.reason(*goalPosture, scene.obstacles));
    widen(bounds, *goalPosture);
    widened.bounds = bounds;
    goals.push_back(*goalPosture);
  } else {
    const Eigen::Vector2d tipWorld = std::get<Eigen::Vector2d>(request.goal);
    if (!tipWorld.allFinite()) return fail("plan: the goal tip is not finite");
    const auto pieces = convexPieces(scene.obstacles);
    if (pieces) {
      for (const ConvexPiece& piece : *pieces) {
        if (!pointInPiece(piece, tipWorld)) continue;
        const std::string& name = scene.obstacles[static_cast<std::size_t>(piece.obstacle)].name;
        return fail("plan: the goal tip (" + formatNumber(tipWorld.x()) + ", " +
                    formatNumber(tipWorld.y()) + ") lies inside obstacle " +
                    std::to_string(piece.obstacle + 1) + (name.empty() ? "" : " ('" + printableText(name) + "')"));
      }
    }
    const Eigen::Vector2d tip = tipWorld - scene.arm.base;
    const auto range = reachableAlpha0(tip, map.curveLength());
    if (!range) return fail("plan: goal tip: " + range.error());
    goals = goalFamily(map, tip, *range, widened, validity);
    if (goals.empty())
      return fail(FailureKind::Infeasible, "plan: no collision-free posture reaches the goal tip (" +
                  formatNumber(tipWorld.x()) + ", " + formatNumber(tipWorld.y()) + "): every one of " +
                  std::to_string(2 * std::max(1, request.goalSamples)) +
                  " postures tried (α0 in [" + formatNumber(range->lo) + ", " +
                  formatNumber(range->hi) + "], both branches) collides or is closer than " +
                  formatNumber(request.clearanceMargin) + " m to an obstacle");
  }
  report(0.1);

  Rng rng(request.seed);
  std::shuffle(goals.begin(), goals.end(), rng);
  // Try the goals nearest the start first: short paths, and the direct segment may do.
  std::stable_sort(goals.begin(), goals.end(), [&](const Posture& a, const Posture& b) {
    return (a - request.start).norm() < (b - request.start).norm();
  });

  // A goal (of a tip goal's family) at the start: the arm is there already.
  if ((goals.front() - request.start).norm() < kMinWaypointSpacing)
    return fail("plan: the start posture " + formatPosture(request.start) + " already reaches the goal: nothing to plan");

  std::vector<Posture> searchPath;
  Posture goalPosture = goals.front();
  phase = "searching";
  if (validity.segmentValid(request.start, goalPosture, request.checkStep)) {
    searchPath = {request.start, goalPosture};
  } else {
    auto space = std::make_shared<PostureStateSpace>();
    ob::RealVectorBounds boxBounds(3);
    for (unsigned i = 0; i < 3; ++i) {
      boxBounds.setLow(i, bounds.lo[static_cast<int>(i)]);
      boxBounds.setHigh(i, bounds.hi[static_cast<int>(i)]);
    }
    space->setBounds(boxBounds);
    space->setStateSamplerAllocator([&bounds, &rng](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<SeededSampler>(s, bounds, rng);
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, validity));
    si->setStateValidityCheckingResolution(request.checkStep / space->getMaximumExtent());
    si->setup();

    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::RealVectorStateSpace> start(space);
    setState(start.get(), request.start);
    problem->addStartState(start);
    problem->setGoal(std::make_shared<TipGoalRegion>(si, goals));

    const ob::PlannerPtr planner = makePlanner(request.algorithm, si);
    planner->setProblemDefinition(problem);
    planner->setup();
    const ob::PlannerTerminationCondition terminate([&] { return stop(); });
    const ob::PlannerStatus status = planner->solve(terminate);
    if (cancelled()) return fail(FailureKind::Cancelled, "plan: cancelled");
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !problem->hasExactSolution())
      return fail(FailureKind::Infeasible, "plan: no collision-free path found within the time limit of " +
                  formatNumber(request.timeLimit) + " s (" + std::string(toString(request.algorithm)) +
                  "); try a longer --time-limit, a smaller clearance margin or another goal");
    auto* path = problem->getSolutionPath()->as<og::PathGeometric>();
    for (const ob::State* state : path->getStates()) searchPath.push_back(postureOf(state));
    goalPosture = searchPath.back();
  }
  report(0.7);

  PlanResult result;
  result.goalPosture = goalPosture;
  result.searchStates = static_cast<int>(searchPath.size());
  result.validGoalPostures = static_cast<int>(goals.size());
  phase = "shortening the path";
  result.waypoints = shortcut(searchPath, validity, request.checkStep);
  report(0.8);
  phase = "checking the spline";

  // Make the spline free: split the straight segment under the first invalid spline sample.
  for (;;) {
    if (cancelled()) return fail(FailureKind::Cancelled, "plan: cancelled");
    const PosturePath spline(result.waypoints, PathInterpolation::CubicSpline);
    const auto [z, clearance] = firstInvalid(spline, validity, request.checkStep);
    result.minClearance = clearance;
    if (z < 0.0) break;
    if (result.refinements >= request.maxRefinements) {
      result.interpolation = PathInterpolation::Linear;
      const PosturePath linear(result.waypoints, PathInterpolation::Linear);
      const auto [zLinear, clearanceLinear] = firstInvalid(linear, validity, request.checkStep);
      result.minClearance = clearanceLinear;
      if (zLinear >= 0.0) return fail(FailureKind::Infeasible, "plan: the planned path could not be made collision-free");
      break;
    }
    const auto& knots = spline.knots();
    const auto upper = std::upper_bound(knots.begin(), knots.end(), z);
    const std::size_t segment =
        std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(upper - knots.begin(), 1)) - 1,
                              result.waypoints.size() - 2);
    const Posture midpoint = 0.5 * (result.waypoints[segment] + result.waypoints[segment + 1]);
    result.waypoints.insert(result.waypoints.begin() + static_cast<std::ptrdiff_t>(segment) + 1, midpoint);
    ++result.refinements;
  }
  report(1.0);
  result.planSeconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace

}  // namespace posturelab
