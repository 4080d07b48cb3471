// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/plane_math.hpp"
#include "posturelab/core/number_text.hpp"
#include "posturelab/planning/tip_path_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include "posturelab/core/message_text.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/world/obstacle_geometry.hpp"
#include "posturelab/world/self_clearance.hpp"
#include "posturelab/world/world.hpp"

namespace posturelab {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Largest change of the direction β and of the amplitude A between neighbouring stations [rad].
constexpr double kMaxDirectionStep = 0.03;
constexpr double kMaxAmplitudeStep = 0.03;
/// Smallest workspace step between stations [m] (stations are not halved below it).
constexpr double kMinStationStep = 1e-4;
/// Most stations of one call (memory: stations × 2·samples candidates).
constexpr std::size_t kMaxStations = 200000;
/// The second pass keeps gaps ≥ this fraction of the widest path's bottleneck.
constexpr double kBottleneckFraction = 0.95;
/// Dense check of the spline: tip step [m] and posture step [rad] between samples.
constexpr double kCheckTipStep = 0.25e-3;
constexpr double kCheckPostureStep = 0.002;
/// Knot spans shorter than this in the workspace [m] are not split further.
constexpr double kMinSpanLength = 1e-5;
/// Most knots the refinement may add.
constexpr int kMaxInsertions = 20000;
/// Reach: a point at d ≤ ℓ·(1 + kReachSlack) is inside the reach (rounding).
constexpr double kReachSlack = 1e-12;
/// |a1| below this [rad] counts as neither branch when branch changes are listed.
constexpr double kBranchEpsilon = 1e-9;

std::string pointText(const Eigen::Vector2d& p) { return "(" + formatNumber(p.x()) + ", " + formatNumber(p.y()) + ")"; }

bool insidePiece(const ConvexPiece& piece, const Eigen::Vector2d& p) {
  if (piece.isCircle) return (p - piece.center).norm() < piece.radius;
  const std::size_t count = piece.vertices.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d edge = piece.vertices[(i + 1) % count] - piece.vertices[i];
    const Eigen::Vector2d toPoint = p - piece.vertices[i];
    if (edge.x() * toPoint.y() - edge.y() * toPoint.x() <= 0.0) return false;  // counter-clockwise
  }
  return true;
}

/// One place on the polyline where the family of postures is sampled.
struct Station {
  int segment = 0;          ///< 0-based segment it lies on (the last point: the last segment)
  double t = 0.0;           ///< position on the segment, 0…1
  Eigen::Vector2d tip;      ///< relative to the base [m]
  double direction = 0.0;   ///< β, unwrapped along the polyline [rad]
  double amplitude = 0.0;   ///< A = J0⁻¹(d/ℓ) [rad]
  int point = -1;           ///< the given point it is (0-based), or −1
  double u() const { return segment + t; }
};

/// The room of one posture: least gap to obstacles and to itself, and whether it touches.
struct Room {
  double gap = -kInfinity;  ///< min(obstacle clearance, self clearance) [m]; −∞ when there is no posture
  bool contact = true;      ///< touches an obstacle or itself
};

/// The arm among the scene's obstacles: tip, room and reasons for one posture.
class Arm {
 public:
  Arm(const World& world, const PostureJacobian& map, double clearance, const std::atomic<bool>* cancel)
      : world_(world), map_(map), clearance_(clearance), cancel_(cancel), ws_(world), q_(map.links()),
        joints_(2, map.links() + 1), report_(world.makeReport()) {}

  Room room(const Posture& lambda) {
    map_.jointAngles(lambda, q_);
    const WorldSummary summary = world_.summarize(q_, ws_);
    jointPositions(map_.linkLengths(), q_, Eigen::Vector2d::Zero(), joints_);
    // NaN when cancelled (the caller sees the cancel after this candidate).
    const double self = selfClearance(joints_, world_.linkRadius(0), cancel_);
    Room room;
    room.gap = std::min(summary.clearance, self);
    room.contact = summary.obstacleHit || summary.selfContact || self <= 0.0;
    return room;
  }
  bool free(const Room& room) const { return !room.contact && room.gap >= clearance_; }

  /// Tip relative to the base [m].
  Eigen::Vector2d tip(const Posture& lambda) {
    map_.jointAngles(lambda, q_);
    return tipPosition(map_.linkLengths(), q_);
  }

  /// Why λ is not free, in words.
  std::string reason(const Posture& lambda, const std::vector<Obstacle>& obstacles) {
    map_.jointAngles(lambda, q_);
    world_.query(q_, ws_, report_);
    if (!report_.obstacleContacts.empty()) {
      const ObstacleContact c = report_.obstacleContacts.front();
      const std::string& name = obstacles[static_cast<std::size_t>(c.obstacle)].name;
      return "link " + std::to_string(c.link + 1) + " touches obstacle " + std::to_string(c.obstacle + 1) +
             (name.empty() ? "" : " ('" + printableText(name) + "')");
    }
    if (!report_.selfContacts.empty())
      return "links " + std::to_string(report_.selfContacts.front().linkA + 1) + " and " +
             std::to_string(report_.selfContacts.front().linkB + 1) + " touch each other";
    const Room r = room(lambda);
    return "the roomiest posture keeps only " + formatNumber(r.gap) + " m from the obstacles and itself (clearance " +
           formatNumber(clearance_) + " m asked)";
  }

  const PostureJacobian& map() const { return map_; }

 private:
  const World& world_;
  const PostureJacobian& map_;
  double clearance_;
  const std::atomic<bool>* cancel_;  ///< the request's cancel flag, or null
  WorldWorkspace ws_;
  Eigen::VectorXd q_;
  Eigen::Matrix2Xd joints_;
  WorldReport report_;
};

/// One sampled posture of a station's family.
struct Candidate {
  Posture lambda = Posture::Zero();
  Room room;
  bool exists = false;  ///< the tip-exact IK converged
  bool free = false;
};

/// A knot of the output path.
struct Node {
  Posture lambda = Posture::Zero();
  int segment = 0;
  double t = 0.0;
  double phi = 0.0;  ///< angle on the family circle [rad]
  Eigen::Vector2d tip;  ///< relative to the base [m]
  double u() const { return segment + t; }
};

/// Lexicographic cost of a partial path: branch changes first, then the smoothness/room sum.
struct PathCost {
  int changes = std::numeric_limits<int>::max();
  double value = kInfinity;
  bool operator<(const PathCost& other) const {
    return changes != other.changes ? changes < other.changes : value < other.value;
  }
  bool reachable() const { return changes != std::numeric_limits<int>::max(); }
};

struct SpanCheck {
  bool bad = false;
  double deviation = 0.0;  ///< largest tip distance from the segment [m]
  double gap = kInfinity;  ///< least room [m]
  bool contact = false;
  Posture worst = Posture::Zero();  ///< the posture of the first failure
  Eigen::Vector2d worstTip = Eigen::Vector2d::Zero();
};

class Tracker {
 public:
  Tracker(const Scene& scene, const TipPathRequest& request, const World& world, const PostureJacobian& map)
      : scene_(scene), request_(request), map_(map), arm_(world, map, request.clearance, request.control.cancel),
        ell_(map.curveLength()), width_(2.0 * world.linkRadius(0)),
        count_(2 * request.samples) {}

  Result<TipPathResult> run() {
    const auto started = Clock::now();
    for (std::size_t i = 0; i < request_.points.size(); ++i)
      relative_.push_back(request_.points[i] - scene_.arm.base);
    if (auto bad = buildStations(); !bad.empty()) return fail(bad);
    if (auto bad = sampleCandidates(); !bad.empty()) return fail(bad);
    if (auto bad = choose(); !bad.empty()) return fail(bad);
    if (auto bad = refine(); !bad.empty()) return fail(bad);
    TipPathResult result = measure();
    if (cancelled()) return fail(FailureKind::Cancelled, cancelledMessage());  // measure()'s checks stopped early
    report(1.0);
    result.planSeconds = std::chrono::duration<double>(Clock::now() - started).count();
    return result;
  }

 private:
  bool cancelled() const { return request_.control.cancelled(); }
  void report(double fraction) const { request_.control.reportFraction(fraction); }
  static std::string cancelledMessage() { return "track-tip: cancelled"; }

  /// "point 3 (x, y)" or "segment 2 (points 2 → 3) near (x, y)", 1-based, world coordinates.
  std::string where(int segment, double t, const Eigen::Vector2d& tipRelative) const {
    const Eigen::Vector2d world = tipRelative + scene_.arm.base;
    if (t == 0.0) return "point " + std::to_string(segment + 1) + " " + pointText(world);
    if (t == 1.0) return "point " + std::to_string(segment + 2) + " " + pointText(world);
    return "segment " + std::to_string(segment + 1) + " (points " + std::to_string(segment + 1) + " → " +
           std::to_string(segment + 2) + ") near " + pointText(world);
  }

  Station stationAt(int segment, double t, double previousDirection) const {
    Station s;
    s.segment = segment;
    s.t = t;
    const Eigen::Vector2d& a = relative_[static_cast<std::size_t>(segment)];
    const Eigen::Vector2d& b = relative_[static_cast<std::size_t>(segment) + 1];
    s.tip = t == 1.0 ? b : a + t * (b - a);
    const double d = s.tip.norm();
    const double beta = d > 0.0 ? std::atan2(s.tip.y(), s.tip.x()) : previousDirection;
    s.direction = previousDirection + wrapAngle(beta - previousDirection);
    const auto amplitude = restrictedInverseJ0(std::min(d / ell_, 1.0));
    s.amplitude = amplitude ? *amplitude : 0.0;
    return s;
  }

  std::string buildStations() {
    const auto& points = request_.points;
    const std::size_t m = points.size();
    auto pieces = convexPieces(scene_.obstacles);
    if (!pieces) return "track-tip: " + pieces.error();
    for (std::size_t i = 0; i < m; ++i) {
      const std::string name = "point " + std::to_string(i + 1) + " " + pointText(points[i]);
      if (!points[i].allFinite()) return "track-tip: point " + std::to_string(i + 1) + " is not finite";
      if (i + 1 < m && (points[i + 1] - points[i]).norm() == 0.0)
        return "track-tip: points " + std::to_string(i + 1) + " and " + std::to_string(i + 2) + " coincide";
      const double d = relative_[i].norm();
      if (d > ell_ * (1.0 + kReachSlack))
        return "track-tip: " + name + ": outside the reach: " + formatNumber(d) + " m from the base, arm length " +
               formatNumber(ell_) + " m";
      for (const ConvexPiece& piece : *pieces) {
        if (!insidePiece(piece, points[i])) continue;
        const std::string& obstacle = scene_.obstacles[static_cast<std::size_t>(piece.obstacle)].name;
        return "track-tip: " + name + ": lies inside obstacle " + std::to_string(piece.obstacle + 1) +
               (obstacle.empty() ? "" : " ('" + printableText(obstacle) + "')");
      }
    }
    const Eigen::Vector2d& first = relative_.front();
    double direction = first.norm() > 0.0 ? std::atan2(first.y(), first.x()) : 0.0;
    for (std::size_t i = 0; i + 1 < m; ++i) {
      const int segment = static_cast<int>(i);
      const double length = (relative_[i + 1] - relative_[i]).norm();
      Station s = stationAt(segment, 0.0, direction);
      s.point = segment;
      stations_.push_back(s);
      double t = 0.0;
      while (t < 1.0) {
        double step = std::min(request_.stationSpacing / length, 1.0 - t);
        Station next;
        for (;;) {
          // The last step lands on the next point exactly (it starts the next segment).
          const double tNext = t + step >= 1.0 - 1e-9 ? 1.0 : t + step;
          next = stationAt(segment, tNext, stations_.back().direction);
          const bool tooFar = std::abs(next.direction - stations_.back().direction) > kMaxDirectionStep ||
                              std::abs(next.amplitude - stations_.back().amplitude) > kMaxAmplitudeStep;
          if (!tooFar || step * length <= kMinStationStep) break;
          step *= 0.5;
        }
        t = next.t;
        if (t < 1.0) stations_.push_back(next);
        direction = next.direction;
        if (stations_.size() > kMaxStations)
          return "track-tip: the tip path needs more than " + std::to_string(kMaxStations) +
                 " stations (it is too long or passes too close to the base)";
      }
    }
    Station last = stationAt(static_cast<int>(m) - 2, 1.0, direction);
    last.point = static_cast<int>(m) - 1;
    stations_.push_back(last);
    return {};
  }

  /// The posture of the family at `tip` with circle angle φ, made tip-exact; nullopt if none.
  std::optional<Posture> familyPosture(const Eigen::Vector2d& tip, double direction, double amplitude,
                                       double phi) const {
    const double alpha0 = direction - amplitude * std::cos(phi);
    const IkBranch branch = std::sin(phi) >= 0.0 ? IkBranch::Plus : IkBranch::Minus;
    const auto solution = inverseKinematicsTipExact(map_, tip, alpha0, branch);
    if (!solution) return std::nullopt;
    return solution->posture;
  }

  double phiOf(int k) const { return 2.0 * kPi * (k + 0.5) / count_; }
  bool plusBranch(int k) const { return k < request_.samples; }

  std::string sampleCandidates() {
    candidates_.assign(stations_.size() * static_cast<std::size_t>(count_), Candidate{});
    for (std::size_t j = 0; j < stations_.size(); ++j) {
      if (cancelled()) return cancelledMessage();
      const Station& s = stations_[j];
      for (int k = 0; k < count_; ++k) {
        // Each room() is O(n²) (self-clearance): on a big arm one candidate takes seconds, so
        // room() itself stops at a cancel and the cancel is seen per candidate (a closing
        // workbench waits for this thread: 150 s at 100000 links, monkey seed 23).
        if (cancelled()) return cancelledMessage();
        Candidate& c = candidate(j, k);
        const auto lambda = familyPosture(s.tip, s.direction, s.amplitude, phiOf(k));
        if (!lambda) continue;
        c.exists = true;
        c.lambda = *lambda;
        c.room = arm_.room(c.lambda);
        c.free = arm_.free(c.room);
      }
      if (j % 16 == 0) report(0.6 * static_cast<double>(j) / static_cast<double>(stations_.size()));
    }
    return {};
  }

  Candidate& candidate(std::size_t station, int k) {
    return candidates_[station * static_cast<std::size_t>(count_) + static_cast<std::size_t>(k)];
  }

  double stepLength(std::size_t j) const { return (stations_[j].tip - stations_[j - 1].tip).norm(); }

  /// Neighbouring stations may be joined when the posture moves by at most this [rad]: the
  /// motion of the family plus two grid cells of the circle.
  double maxJump(std::size_t j) const {
    const double amplitude = std::max(stations_[j].amplitude, stations_[j - 1].amplitude);
    return 0.15 + 2.0 * std::sqrt(2.0) * (2.0 * kPi / count_) * amplitude;
  }

  bool joinable(std::size_t j, int from, int to) {
    return (candidate(j, to).lambda - candidate(j - 1, from).lambda).norm() <= jumpLimit_[j];
  }

  /// Widest path: the largest achievable smallest gap over the stations, with candidates of the
  /// branches in `mask` (1: +, 2: −, 3: both); −∞ when no free path exists.
  double widestPath(int mask) {
    const auto allowed = [&](std::size_t j, int k) {
      const Candidate& c = candidate(j, k);
      return c.free && (mask & (plusBranch(k) ? 1 : 2)) != 0;
    };
    std::vector<double> previous(static_cast<std::size_t>(count_)), current(previous.size());
    for (int k = 0; k < count_; ++k) previous[static_cast<std::size_t>(k)] = allowed(0, k) ? candidate(0, k).room.gap : -kInfinity;
    for (std::size_t j = 1; j < stations_.size(); ++j) {
      for (int k = 0; k < count_; ++k) {
        double best = -kInfinity;
        if (allowed(j, k))
          for (int from = 0; from < count_; ++from)
            if (previous[static_cast<std::size_t>(from)] > best && joinable(j, from, k))
              best = previous[static_cast<std::size_t>(from)];
        current[static_cast<std::size_t>(k)] = std::min(best, candidate(j, k).room.gap);
      }
      std::swap(previous, current);
    }
    return *std::max_element(previous.begin(), previous.end());
  }

  /// Why no free path exists: the first station that cannot be reached, and why.
  std::string diagnoseBlocked() {
    std::vector<char> previous(static_cast<std::size_t>(count_)), current(previous.size());
    for (std::size_t j = 0; j < stations_.size(); ++j) {
      bool any = false;
      for (int k = 0; k < count_; ++k) {
        bool reach = candidate(j, k).free;
        if (reach && j > 0) {
          reach = false;
          for (int from = 0; from < count_ && !reach; ++from)
            reach = previous[static_cast<std::size_t>(from)] && joinable(j, from, k);
        }
        current[static_cast<std::size_t>(k)] = reach;
        any = any || reach;
      }
      if (!any) return blockedAt(j);
      std::swap(previous, current);
    }
    return "track-tip: no free path found";  // not reached: widestPath found none
  }

  std::string blockedAt(std::size_t j) {
    const Station& s = stations_[j];
    const std::string place = where(s.segment, s.t, s.tip);
    int best = -1, anyFree = -1;
    for (int k = 0; k < count_; ++k) {
      const Candidate& c = candidate(j, k);
      if (c.free) anyFree = k;
      if (c.exists && (best < 0 || candidate(j, best).room.gap < c.room.gap)) best = k;
    }
    if (best < 0) return "track-tip: " + place + ": the tip-exact inverse kinematics finds no posture there";
    if (anyFree < 0)
      return "track-tip: " + place + ": cannot be followed without contact at clearance " +
             formatNumber(request_.clearance) + " m: no posture reaching the tip there is free (" +
             arm_.reason(candidate(j, best).lambda, scene_.obstacles) + ")";
    return "track-tip: " + place + ": cannot be followed without contact at clearance " +
           formatNumber(request_.clearance) + " m: the free postures there cannot be reached from those before it " +
           "without a jump of the posture (more than " + formatNumber(maxJump(j)) + " rad within " +
           formatNumber(stepLength(j) * 1000.0) + " mm of tip motion)";
  }

  std::string choose() {
    for (std::size_t j = 1; j < stations_.size(); ++j) jumpLimit_.push_back(maxJump(j));
    jumpLimit_.insert(jumpLimit_.begin(), 0.0);
    // A single branch when one keeps the clearance; both (and branch changes) only otherwise.
    double bottleneck = std::max(widestPath(1), widestPath(2));
    if (cancelled()) return cancelledMessage();
    if (!(bottleneck >= request_.clearance)) {
      bottleneck = widestPath(3);
      if (cancelled()) return cancelledMessage();
      if (!(bottleneck >= request_.clearance)) return diagnoseBlocked();
    }
    bottleneck_ = bottleneck;
    const double floor =
        std::isfinite(bottleneck) ? std::max(request_.clearance, kBottleneckFraction * bottleneck) : request_.clearance;
    report(0.65);

    // Lexicographic dynamic programme over (branch changes, Σ ℓ‖Δλ‖²/h + Σ (h/ℓ)(w/gap)).
    const std::size_t count = static_cast<std::size_t>(count_);
    std::vector<PathCost> previous(count), current(count);
    std::vector<int> from(stations_.size() * count, -1);
    const auto allowed = [&](std::size_t j, int k) {
      const Candidate& c = candidate(j, k);
      return c.free && c.room.gap >= floor;
    };
    const auto roomCost = [&](std::size_t j, int k) {
      const double before = j > 0 ? stepLength(j) : 0.0;
      const double after = j + 1 < stations_.size() ? stepLength(j + 1) : 0.0;
      const double gap = candidate(j, k).room.gap;
      return std::isfinite(gap) ? 0.5 * (before + after) / ell_ * (width_ / gap) : 0.0;
    };
    for (int k = 0; k < count_; ++k)
      previous[static_cast<std::size_t>(k)] = allowed(0, k) ? PathCost{0, roomCost(0, k)} : PathCost{};
    for (std::size_t j = 1; j < stations_.size(); ++j) {
      if (cancelled()) return cancelledMessage();
      const double h = stepLength(j);
      for (int k = 0; k < count_; ++k) {
        PathCost best;
        int bestFrom = -1;
        if (allowed(j, k)) {
          const Posture& lambda = candidate(j, k).lambda;
          for (int f = 0; f < count_; ++f) {
            const PathCost& p = previous[static_cast<std::size_t>(f)];
            if (!p.reachable()) continue;
            const double jump = (lambda - candidate(j - 1, f).lambda).norm();
            if (jump > jumpLimit_[j]) continue;
            const PathCost trial{p.changes + (plusBranch(f) != plusBranch(k) ? 1 : 0),
                                 p.value + ell_ * jump * jump / h};
            if (trial < best) {
              best = trial;
              bestFrom = f;
            }
          }
          if (best.reachable()) best.value += roomCost(j, k);
        }
        current[static_cast<std::size_t>(k)] = best;
        from[j * count + static_cast<std::size_t>(k)] = bestFrom;
      }
      std::swap(previous, current);
      if (j % 64 == 0) report(0.65 + 0.1 * static_cast<double>(j) / static_cast<double>(stations_.size()));
    }
    int k = static_cast<int>(std::min_element(previous.begin(), previous.end()) - previous.begin());
    if (!previous[static_cast<std::size_t>(k)].reachable()) return diagnoseBlocked();
    chosen_.assign(stations_.size(), 0);
    for (std::size_t j = stations_.size(); j-- > 0;) {
      chosen_[j] = k;
      if (j > 0) k = from[j * count + static_cast<std::size_t>(k)];
    }
    report(0.75);
    return {};
  }

  Node stationNode(std::size_t j) {
    Node node;
    node.lambda = candidate(j, chosen_[j]).lambda;
    node.segment = stations_[j].segment;
    node.t = stations_[j].t;
    node.phi = phiOf(chosen_[j]);
    node.tip = stations_[j].tip;
    return node;
  }

  /// Checks the knot span a → a+1 of `path` densely (see @file).
  SpanCheck checkSpan(const PosturePath& path, std::size_t a, double tipStep) {
    SpanCheck check;
    const Node& start = nodes_[a];
    const Node& end = nodes_[a + 1];
    const double z0 = path.knots()[a], z1 = path.knots()[a + 1];
    const Eigen::Vector2d& p0 = relative_[static_cast<std::size_t>(start.segment)];
    const Eigen::Vector2d& p1 = relative_[static_cast<std::size_t>(start.segment) + 1];
    const double chord = (end.tip - start.tip).norm();
    const double postureChord = (end.lambda - start.lambda).norm();
    const int samples = std::clamp(
        static_cast<int>(std::ceil(std::max(chord / tipStep, postureChord / kCheckPostureStep))), 4, 200000);
    for (int s = 1; s < samples; ++s) {
      if (s % 64 == 0 && cancelled()) break;  // the caller sees the cancel and stops
      const double z = z0 + (z1 - z0) * s / samples;
      const Posture lambda = path.eta(z);
      const Eigen::Vector2d tip = arm_.tip(lambda);
      const double deviation = distanceToSegment(tip, p0, p1);
      const Room room = arm_.room(lambda);
      check.deviation = std::max(check.deviation, deviation);
      check.gap = std::min(check.gap, room.gap);
      check.contact = check.contact || room.contact;
      if (!check.bad && (deviation > request_.deviationBound || !arm_.free(room))) {
        check.bad = true;
        check.worst = lambda;
        check.worstTip = tip;
      }
    }
    return check;
  }

  /// A knot between nodes a and a+1: the chosen station nearest the middle, or a new one halfway.
  std::optional<Node> splitNode(std::size_t a) {
    const Node& start = nodes_[a];
    const Node& end = nodes_[a + 1];
    const double middle = 0.5 * (start.u() + end.u());
    const auto lower = std::upper_bound(stations_.begin(), stations_.end(), start.u(),
                                        [](double u, const Station& s) { return u < s.u(); });
    const auto upper = std::lower_bound(stations_.begin(), stations_.end(), end.u(),
                                        [](const Station& s, double u) { return s.u() < u; });
    if (lower < upper) {
      auto best = lower;
      for (auto it = lower; it != upper; ++it)
        if (std::abs(it->u() - middle) < std::abs(best->u() - middle)) best = it;
      return stationNode(static_cast<std::size_t>(best - stations_.begin()));
    }
    if ((end.tip - start.tip).norm() < kMinSpanLength) return std::nullopt;
    Node node;
    node.segment = start.segment;
    node.t = 0.5 * (start.t + (end.segment == start.segment ? end.t : 1.0));
    const Eigen::Vector2d& p0 = relative_[static_cast<std::size_t>(node.segment)];
    const Eigen::Vector2d& p1 = relative_[static_cast<std::size_t>(node.segment) + 1];
    node.tip = p0 + node.t * (p1 - p0);
    // φ halfway round the shorter arc; β unwrapped next to the start's α0 + a2.
    node.phi = start.phi + 0.5 * wrapAngle(end.phi - start.phi);
    const double reference = start.lambda[kAlpha0] + start.lambda[kA2];
    const double beta = std::atan2(node.tip.y(), node.tip.x());
    const double direction = reference + wrapAngle(beta - reference);
    const auto amplitude = restrictedInverseJ0(std::min(node.tip.norm() / ell_, 1.0));
    if (!amplitude) return std::nullopt;
    const auto lambda = familyPosture(node.tip, direction, *amplitude, node.phi);
    if (!lambda) return std::nullopt;
    node.lambda = *lambda;
    return node;
  }

  std::string refine() {
    for (std::size_t j = 0; j < stations_.size(); ++j)
      if (stations_[j].point >= 0) nodes_.push_back(stationNode(j));
    int inserted = 0;
    for (;;) {
      if (cancelled()) return cancelledMessage();
      const PosturePath path(postures(), PathInterpolation::CubicSpline);
      if (path.knots().size() != nodes_.size())
        return "track-tip: two consecutive knots of the path coincide in posture space";
      std::vector<std::size_t> bad;
      SpanCheck firstBad;
      for (std::size_t a = 0; a + 1 < nodes_.size(); ++a) {
        const SpanCheck check = checkSpan(path, a, kCheckTipStep);
        if (!check.bad) continue;
        if (bad.empty()) firstBad = check;
        bad.push_back(a);
      }
      if (bad.empty()) break;
      for (auto it = bad.rbegin(); it != bad.rend(); ++it) {
        const std::size_t a = *it;
        auto node = splitNode(a);
        if (!node || inserted >= kMaxInsertions) {
          const SpanCheck check = checkSpan(path, a, kCheckTipStep);
          const Node& start = nodes_[a];
          const std::string place = where(start.segment, 0.5, check.worstTip);
          if (check.deviation > request_.deviationBound)
            return "track-tip: " + place + ": the tip cannot be kept within " +
                   formatNumber(request_.deviationBound * 1000.0) + " mm of the segment (" +
                   formatNumber(check.deviation * 1000.0) + " mm between knots " + std::to_string(a + 1) + " and " +
                   std::to_string(a + 2) + ")";
          return "track-tip: " + place + ": cannot be followed without contact at clearance " +
                 formatNumber(request_.clearance) + " m: " + arm_.reason(check.worst, scene_.obstacles);
        }
        nodes_.insert(nodes_.begin() + static_cast<std::ptrdiff_t>(a) + 1, *node);
        ++inserted;
      }
      report(std::min(0.99, 0.75 + 0.2 * (1.0 - std::exp(-inserted / 50.0))));
    }
    inserted_ = inserted;
    return {};
  }

  std::vector<Posture> postures() const {
    std::vector<Posture> result;
    result.reserve(nodes_.size());
    for (const Node& node : nodes_) result.push_back(node.lambda);
    return result;
  }

  TipPathResult measure() {
    TipPathResult result;
    std::vector<Posture> waypoints = postures();
    // α0 is defined mod 2π: shift the whole path so that it starts in (−π, π].
    const double shift = wrapAngle(waypoints.front()[kAlpha0]) - waypoints.front()[kAlpha0];
    for (Posture& lambda : waypoints) lambda[kAlpha0] += shift;
    for (Node& node : nodes_) node.lambda[kAlpha0] += shift;
    const PosturePath path(waypoints, PathInterpolation::CubicSpline);
    result.minClearance = kInfinity;
    result.alpha0Range = {kInfinity, -kInfinity};
    for (std::size_t a = 0; a + 1 < nodes_.size(); ++a) {
      const SpanCheck check = checkSpan(path, a, 0.5 * kCheckTipStep);
      result.maxPolylineDeviation = std::max(result.maxPolylineDeviation, check.deviation);
      result.minClearance = std::min(result.minClearance, check.gap);
    }
    const int samples = 20000;
    for (int s = 0; s <= samples; ++s) {
      const double alpha0 = path.eta(static_cast<double>(s) / samples)[kAlpha0];
      result.alpha0Range.lo = std::min(result.alpha0Range.lo, alpha0);
      result.alpha0Range.hi = std::max(result.alpha0Range.hi, alpha0);
    }
    for (std::size_t a = 0; a < nodes_.size(); ++a) {
      result.minClearance = std::min(result.minClearance, arm_.room(waypoints[a]).gap);
      const bool isPoint = (nodes_[a].t == 0.0) || (a + 1 == nodes_.size());
      if (isPoint) {
        const int point = a + 1 == nodes_.size() ? static_cast<int>(relative_.size()) - 1 : nodes_[a].segment;
        result.pointWaypoints.push_back(static_cast<int>(a));
        const Eigen::Vector2d tip = arm_.tip(path.eta(path.knots()[a]));
        result.maxPointError =
            std::max(result.maxPointError, (tip - relative_[static_cast<std::size_t>(point)]).norm());
      }
      if (a > 0) {
        const double before = waypoints[a - 1][kA1], here = waypoints[a][kA1];
        if (std::abs(before) > kBranchEpsilon && std::abs(here) > kBranchEpsilon && (before > 0.0) != (here > 0.0))
          result.branchChanges.push_back({nodes_[a].segment, nodes_[a].tip + scene_.arm.base});
      }
    }
    result.waypoints = std::move(waypoints);
    result.bottleneckClearance = bottleneck_;
    result.stations = static_cast<int>(stations_.size());
    result.insertedWaypoints = inserted_;
    return result;
  }

  const Scene& scene_;
  const TipPathRequest& request_;
  const PostureJacobian& map_;
  Arm arm_;
  double ell_;
  double width_;
  int count_;
  std::vector<Eigen::Vector2d> relative_;
  std::vector<Station> stations_;
  std::vector<Candidate> candidates_;
  std::vector<int> chosen_;
  std::vector<double> jumpLimit_;  ///< maxJump(j) per station (0 at the first)
  std::vector<Node> nodes_;
  double bottleneck_ = 0.0;
  int inserted_ = 0;
};

}  // namespace

Result<TipPathResult> trackTipPath(const Scene& scene, const TipPathRequest& request) {
  if (request.points.size() < 2)
    return fail("track-tip: the tip path needs at least 2 points (got " + std::to_string(request.points.size()) + ")");
  if (!(request.clearance >= 0.0) || !std::isfinite(request.clearance))
    return fail("track-tip: the clearance must be a finite number ≥ 0 m (got " + formatNumber(request.clearance) + ")");
  if (request.samples < 4 || request.samples > 4096)
    return fail("track-tip: samples must be in [4, 4096] (got " + std::to_string(request.samples) + ")");
  if (!(request.deviationBound > 0.0) || !(request.stationSpacing > 0.0) || !std::isfinite(request.deviationBound) ||
      !std::isfinite(request.stationSpacing))
    return fail("track-tip: the deviation bound and the station spacing must be positive");
  auto world = World::fromScene(scene);
  if (!world) return fail("track-tip: " + world.error());
  const auto map = PostureJacobian::create(scene.linkLengths());
  if (!map) return fail("track-tip: " + map.error());
  Tracker tracker(scene, request, *world, *map);
  return tracker.run();
}

}  // namespace posturelab
