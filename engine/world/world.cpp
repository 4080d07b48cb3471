// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"
#include "posturelab/world/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/model/scene.hpp"

// Note on threads: b2Distance increments the diagnostic globals b2_gjkCalls / b2_gjkIters /
// b2_gjkMaxIters without synchronisation. Nothing here reads them; concurrent queries race
// only on those counters, never on the geometry (every proxy and cache is local).

namespace posturelab {
namespace {

/// One convex piece as Box2D sees it: vertices in Box2D units, relative to the arm base.
struct Piece {
  std::array<b2Vec2, b2_maxPolygonVertices> vertices{};
  int count = 0;       ///< 1 for a disc (its centre), else the polygon's vertex count
  double radius = 0;   ///< disc radius [m]; 0 for polygons (no skin)
  Eigen::Vector4d box; ///< min x, min y, max x, max y of the piece [m], relative to the base
  int obstacle = 0;
};

// Gap between two axis-aligned boxes [m]; 0 when they overlap. A lower bound of the distance
// between anything inside them.
double boxGap(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const double dx = std::max({0.0, b[0] - a[2], a[0] - b[2]});
  const double dy = std::max({0.0, b[1] - a[3], a[1] - b[3]});
  return std::hypot(dx, dy);
}

// The boxes are apart (boxGap(a, b) > 0) — without the square root: apart on x or on y.
bool boxesApart(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return b[0] > a[2] || a[0] > b[2] || b[1] > a[3] || a[1] > b[3];
}

// Distance between the cores (radius-free convex hulls) of two vertex sets [Box2D units].
double coreDistance(const b2Vec2* a, int countA, const b2Vec2* b, int countB) {
  b2DistanceInput input;
  input.proxyA.Set(a, countA, 0.0f);
  input.proxyB.Set(b, countB, 0.0f);
  input.transformA.SetIdentity();
  input.transformB.SetIdentity();
  input.useRadii = false;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  return output.distance;
}

}  // namespace

struct World::Impl {
  Eigen::VectorXd lengths;
  Eigen::VectorXd radius;  ///< capsule radius per link [m]
  double maxRadius = 0.0;  ///< radius.maxCoeff() [m]
  Eigen::Vector2d base;
  double scale = 1.0;
  int obstacleCount = 0;
  std::vector<ConvexPiece> convex;
  std::vector<Piece> pieces;

  // Fills ws.joints_ (relative to the base) and ws.linkBox_ for q.
  void place(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws) const;
  // The segment of link i in Box2D units.
  std::array<b2Vec2, 2> segment(const WorldWorkspace& ws, int i) const;
  // Surface gap [m] between link i and piece p, 0 if touching or overlapping.
  double gap(const std::array<b2Vec2, 2>& link, int i, const Piece& p) const {
    const double core = coreDistance(link.data(), 2, p.vertices.data(), p.count) / scale;
    return std::max(0.0, core - radius[i] - p.radius);
  }
  bool selfTouch(const WorldWorkspace& ws, int i, int j) const;
  // ws.joints_ = joints; ws.nearPieces_ = the pieces whose box meets the arm's box (the union
  // of the link boxes: every link box lies inside it, so a piece outside meets no link box).
  // Returns false when no piece is near.
  bool placeAt(const Eigen::Ref<const Eigen::Matrix2Xd>& joints, WorldWorkspace& ws) const;
  // The box of link i's capsule (ws.joints_ placed): min x, min y, max x, max y [m].
  Eigen::Vector4d linkBox(const WorldWorkspace& ws, Eigen::Index i) const {
    const Eigen::Vector2d lo = ws.joints_.col(i).cwiseMin(ws.joints_.col(i + 1)).array() - radius[i];
    const Eigen::Vector2d hi = ws.joints_.col(i).cwiseMax(ws.joints_.col(i + 1)).array() + radius[i];
    Eigen::Vector4d box;
    box << lo, hi;
    return box;
  }
  // Any two non-adjacent links touch (ws placed): sweep and prune along the axis the link
  // boxes spread most on, so an arm that does not fold on itself costs O(n log n), not O(n²).
  bool anySelfTouch(WorldWorkspace& ws) const;
};

bool World::Impl::anySelfTouch(WorldWorkspace& ws) const {
  const int n = static_cast<int>(lengths.size());
  if (n < 3) return false;
  const Eigen::Matrix4Xd& box = ws.linkBox_;
  const double spreadX = box.row(2).maxCoeff() - box.row(0).minCoeff();
  const double spreadY = box.row(3).maxCoeff() - box.row(1).minCoeff();
  const int lo = spreadX >= spreadY ? 0 : 1;  // row of the box's low end on the sweep axis
  const int hi = lo + 2;
  std::vector<int>& order = ws.sweepOrder_;
  std::vector<int>& active = ws.sweepActive_;
  order.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return box(lo, a) < box(lo, b); });
  active.clear();
  for (const int link : order) {
    const double start = box(lo, link);
    for (std::size_t k = 0; k < active.size();) {
      const int other = active[k];
      if (box(hi, other) < start) {  // ends before this link starts: done with it
        active[k] = active.back();
        active.pop_back();
        continue;
      }
      if (std::abs(other - link) >= 2 && selfTouch(ws, std::min(link, other), std::max(link, other))) return true;
      ++k;
    }
    active.push_back(link);
  }
  return false;
}

void World::Impl::place(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws) const {
  jointPositions(lengths, q, Eigen::Vector2d::Zero(), ws.joints_);
  const Eigen::Index n = lengths.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d lo = ws.joints_.col(i).cwiseMin(ws.joints_.col(i + 1)).array() - radius[i];
    const Eigen::Vector2d hi = ws.joints_.col(i).cwiseMax(ws.joints_.col(i + 1)).array() + radius[i];
    ws.linkBox_.col(i) << lo, hi;
  }
}

std::array<b2Vec2, 2> World::Impl::segment(const WorldWorkspace& ws, int i) const {
  return {b2Vec2(static_cast<float>(ws.joints_(0, i) * scale), static_cast<float>(ws.joints_(1, i) * scale)),
          b2Vec2(static_cast<float>(ws.joints_(0, i + 1) * scale),
                 static_cast<float>(ws.joints_(1, i + 1) * scale))};
}

bool World::Impl::selfTouch(const WorldWorkspace& ws, int i, int j) const {
  if (boxGap(ws.linkBox_.col(i), ws.linkBox_.col(j)) > 0.0) return false;
  const std::array<b2Vec2, 2> a = segment(ws, i);
  const std::array<b2Vec2, 2> b = segment(ws, j);
  // capsules touch iff the segments are within r_i + r_j
  return coreDistance(a.data(), 2, b.data(), 2) / scale <= radius[i] + radius[j];
}

WorldWorkspace::WorldWorkspace(const World& world)
    : q_(world.links()), joints_(2, world.links() + 1), linkBox_(4, world.links()) {
  sweepOrder_.reserve(static_cast<std::size_t>(world.links()));
  sweepActive_.reserve(static_cast<std::size_t>(world.links()));
  nearPieces_.reserve(world.pieces().size());
}

bool World::Impl::placeAt(const Eigen::Ref<const Eigen::Matrix2Xd>& joints, WorldWorkspace& ws) const {
  if (joints.data() != ws.joints_.data()) ws.joints_ = joints;
  ws.nearPieces_.clear();
  if (pieces.empty()) return false;
  // Arm box: the joints' extent widened by the largest capsule radius, in one pass over the
  // joints (not radius.maxCoeff() and two rowwise reductions: three passes).
  const double* joint = ws.joints_.data();  // column-major: (x_i, y_i) pairs
  double minX = joint[0], maxX = joint[0], minY = joint[1], maxY = joint[1];
  for (Eigen::Index i = 1; i < ws.joints_.cols(); ++i) {
    const double x = joint[2 * i], y = joint[2 * i + 1];
    minX = std::min(minX, x);
    maxX = std::max(maxX, x);
    minY = std::min(minY, y);
    maxY = std::max(maxY, y);
  }
  const double r = maxRadius;
  const Eigen::Vector4d arm(minX - r, minY - r, maxX + r, maxY + r);
  for (std::size_t k = 0; k < pieces.size(); ++k)
    if (!boxesApart(arm, pieces[k].box)) ws.nearPieces_.push_back(static_cast<int>(k));
  return !ws.nearPieces_.empty();
}

World::World(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Result<World> World::create(const WorldDefinition& definition) {
  const Eigen::Index n = definition.linkLengths.size();
  if (n < 1) return fail("world: the arm needs at least one link");
  for (Eigen::Index i = 0; i < n; ++i) {
    const double length = definition.linkLengths[i];
    if (!std::isfinite(length) || length <= 0.0) {
      return fail("link " + std::to_string(i + 1) + ": length must be positive and finite (got " +
                  formatNumber(length) + ")");
    }
  }
  const double width = definition.linkWidth.value_or(0.25 * definition.linkLengths[0]);
  if (!std::isfinite(width) || width <= 0.0) {
    return fail("arm width must be positive and finite (got " + formatNumber(width) + ")");
  }
  if (!definition.base.allFinite()) return fail("arm base is not finite");
  if (!std::isfinite(definition.lengthScale) || definition.lengthScale <= 0.0) {
    return fail("world length scale must be positive and finite (got " +
                formatNumber(definition.lengthScale) + ")");
  }
  auto convex = convexPieces(definition.obstacles);
  if (!convex) return convex.failure();

  auto impl = std::make_shared<Impl>();
  impl->lengths = definition.linkLengths;
  impl->radius = Eigen::VectorXd::Constant(n, 0.5 * width);
  impl->maxRadius = 0.5 * width;
  impl->base = definition.base;
  impl->scale = definition.lengthScale;
  impl->obstacleCount = static_cast<int>(definition.obstacles.size());
  impl->convex = std::move(*convex);
  impl->pieces.reserve(impl->convex.size());
  for (const ConvexPiece& c : impl->convex) {
    Piece p;
    p.obstacle = c.obstacle;
    if (c.isCircle) {
      const Eigen::Vector2d center = c.center - definition.base;
      p.count = 1;
      p.vertices[0].Set(static_cast<float>(center.x() * impl->scale), static_cast<float>(center.y() * impl->scale));
      p.radius = c.radius;
      p.box << center.array() - c.radius, center.array() + c.radius;
    } else {
      p.count = static_cast<int>(c.vertices.size());
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
      Eigen::Vector2d hi = -lo;
      for (int k = 0; k < p.count; ++k) {
        const Eigen::Vector2d v = c.vertices[k] - definition.base;
        p.vertices[k].Set(static_cast<float>(v.x() * impl->scale), static_cast<float>(v.y() * impl->scale));
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      p.box << lo, hi;
    }
    impl->pieces.push_back(p);
  }
  return World(std::move(impl));
}

Result<World> World::fromScene(const Scene& scene) {
  WorldDefinition definition;
  definition.obstacles = scene.obstacles;
  definition.linkLengths = scene.linkLengths();
  definition.linkWidth = scene.arm.width;
  definition.base = scene.arm.base;
  return create(definition);
}

int World::links() const { return static_cast<int>(impl_->lengths.size()); }
int World::obstacles() const { return impl_->obstacleCount; }
const std::vector<ConvexPiece>& World::pieces() const { return impl_->convex; }
double World::linkRadius(int link) const { return impl_->radius[link]; }
const Eigen::VectorXd& World::linkLengths() const { return impl_->lengths; }
const Eigen::Vector2d& World::base() const { return impl_->base; }

namespace {

/// The room a report keeps for contacts of one kind: all `worst` of them for short arms, and
/// for long ones 4 per link (at least kMinReservedContacts). The worst case n²/2 pairs of a
/// 100000-link arm would be 40 GB (it threw std::bad_alloc on the GUI thread: monkey seed 23);
/// a query that finds more contacts than the room grows the vector, which takes an arm folded
/// onto itself, not a run that stays clear.
constexpr std::size_t kMinReservedContacts = 4096;
std::size_t reservedContacts(std::size_t worst, int links) {
  return std::min(worst, std::max(kMinReservedContacts, 4 * static_cast<std::size_t>(links)));
}

}  // namespace

WorldReport World::makeReport() const {
  WorldReport report;
  const int n = links();
  const auto size = static_cast<std::size_t>(n);
  report.obstacleContacts.reserve(reservedContacts(size * static_cast<std::size_t>(std::max(1, obstacles())), n));
  report.selfContacts.reserve(reservedContacts(size * size / 2 + 1, n));
  report.linkClearance = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  return report;
}

void World::query(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws, WorldReport& report) const {
  const Impl& w = *impl_;
  w.place(q, ws);
  report.obstacleContacts.clear();
  report.selfContacts.clear();
  if (report.linkClearance.size() != links()) report.linkClearance.resize(links());
  const int n = links();
  for (int i = 0; i < n; ++i) {
    const std::array<b2Vec2, 2> link = w.segment(ws, i);
    double best = std::numeric_limits<double>::infinity();
    for (const Piece& p : w.pieces) {
      // boxes apart by more than the best gap so far cannot hold a nearer piece
      const double lower = boxGap(ws.linkBox_.col(i), p.box);
      if (lower > 0.0 && lower >= best) continue;
      const double g = w.gap(link, i, p);
      best = std::min(best, g);
      if (g == 0.0) {
        const ObstacleContact contact{i, p.obstacle};
        if (report.obstacleContacts.empty() || !(report.obstacleContacts.back() == contact)) {
          report.obstacleContacts.push_back(contact);
        }
      }
    }
    report.linkClearance[i] = best;
    for (int j = i + 2; j < n; ++j) {
      if (w.selfTouch(ws, i, j)) report.selfContacts.push_back({i, j});
    }
  }
}

void World::query(const PostureJacobian& map, const Posture& lambda, WorldWorkspace& ws, WorldReport& report) const {
  map.jointAngles(lambda, ws.q_);
  query(ws.q_, ws, report);
}

WorldSummary World::summarize(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws) const {
  const Impl& w = *impl_;
  w.place(q, ws);
  WorldSummary summary;
  const int n = links();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const std::array<b2Vec2, 2> link = w.segment(ws, i);
    for (const Piece& p : w.pieces) {
      const double lower = boxGap(ws.linkBox_.col(i), p.box);
      if (lower >= best) continue;  // once best = 0 every remaining pair is skipped: hit known
      best = std::min(best, w.gap(link, i, p));
    }
  }
  summary.clearance = best;
  summary.obstacleHit = !w.pieces.empty() && best == 0.0;
  summary.selfContact = w.anySelfTouch(ws);
  return summary;
}

WorldSummary World::summarize(const PostureJacobian& map, const Posture& lambda, WorldWorkspace& ws) const {
  map.jointAngles(lambda, ws.q_);
  return summarize(ws.q_, ws);
}

std::optional<ObstacleContact> World::firstObstacleContact(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                           WorldWorkspace& ws) const {
  if (impl_->pieces.empty()) return std::nullopt;
  jointPositions(impl_->lengths, q, Eigen::Vector2d::Zero(), ws.joints_);
  return firstObstacleContactAt(ws.joints_, ws);
}

std::optional<ObstacleContact> World::firstObstacleContactAt(const Eigen::Ref<const Eigen::Matrix2Xd>& joints,
                                                             WorldWorkspace& ws) const {
  const Impl& w = *impl_;
  if (!w.placeAt(joints, ws)) return std::nullopt;
  const int n = links();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d box = w.linkBox(ws, i);
    std::optional<ObstacleContact> first;
    for (const int k : ws.nearPieces_) {
      const Piece& p = w.pieces[static_cast<std::size_t>(k)];
      if (boxesApart(box, p.box)) continue;
      if (first && p.obstacle >= first->obstacle) continue;
      const std::array<b2Vec2, 2> link = w.segment(ws, i);
      if (w.gap(link, i, p) == 0.0) first = ObstacleContact{i, p.obstacle};
    }
    if (first) return first;
  }
  return std::nullopt;
}

}  // namespace posturelab

namespace posturelab {

void World::obstacleContactPoints(const Eigen::Ref<const Eigen::VectorXd>& q, WorldWorkspace& ws,
                                  std::vector<ContactPoint>& out) const {
  out.clear();
  if (impl_->pieces.empty()) return;
  jointPositions(impl_->lengths, q, Eigen::Vector2d::Zero(), ws.joints_);
  obstacleContactPointsAt(ws.joints_, ws, out);
}

void World::obstacleContactPointsAt(const Eigen::Ref<const Eigen::Matrix2Xd>& joints, WorldWorkspace& ws,
                                    std::vector<ContactPoint>& out) const {
  const Impl& w = *impl_;
  out.clear();
  if (!w.placeAt(joints, ws)) return;
  const int n = links();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d box = w.linkBox(ws, i);
    const std::array<b2Vec2, 2> link = w.segment(ws, i);
    for (const int k : ws.nearPieces_) {
      const Piece& p = w.pieces[static_cast<std::size_t>(k)];
      if (boxesApart(box, p.box)) continue;
      b2DistanceInput input;
      input.proxyA.Set(link.data(), 2, 0.0f);
      input.proxyB.Set(p.vertices.data(), p.count, 0.0f);
      input.transformA.SetIdentity();
      input.transformB.SetIdentity();
      input.useRadii = false;
      b2SimplexCache cache;
      cache.count = 0;
      b2DistanceOutput output;
      b2Distance(&output, &cache, &input);
      const double core = output.distance / w.scale;
      if (core - w.radius[i] - p.radius > 0.0) continue;
      const Eigen::Vector2d a(output.pointA.x / w.scale, output.pointA.y / w.scale);
      const Eigen::Vector2d b(output.pointB.x / w.scale, output.pointB.y / w.scale);
      ContactPoint contact;
      contact.link = i;
      contact.obstacle = p.obstacle;
      if (core > 0.0) {
        contact.normal = (a - b) / (a - b).norm();
        contact.point = w.base + b + p.radius * contact.normal;
      } else {
        contact.point = w.base + a;
      }
      out.push_back(contact);
    }
  }
}

}  // namespace posturelab
