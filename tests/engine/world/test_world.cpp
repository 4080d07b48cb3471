// SPDX-License-Identifier: GPL-3.0-or-later
// World: overlap and clearance queries against closed forms; polygon splitting and refusal;
// self-contact; allocation-free queries.
#include <cmath>
#include <numbers>
#include <random>

#include <QtTest>

#include "posturelab/world/convex_decomposition.hpp"
#include "posturelab/world/world.hpp"
#include "support/allocation_counter.hpp"

using namespace posturelab;

namespace {

/// b2Distance works in single precision: ≈ 1e-7 relative on coordinates of order 1 m.
constexpr double kClearanceTolerance = 1e-6;  // [m]
constexpr double kAreaTolerance = 1e-12;      // [m²]
constexpr double kPi = std::numbers::pi;

double pointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

// Closed form: distance between two segments (0 if they cross).
double segmentSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                      const Eigen::Vector2d& d) {
  if (segmentsCross(a, b, c, d)) return 0.0;
  return std::min({pointSegment(a, c, d), pointSegment(b, c, d), pointSegment(c, a, b), pointSegment(d, a, b)});
}

bool insideConvexCcw(const PolygonVertices& poly, const Eigen::Vector2d& p) {
  for (std::size_t k = 0; k < poly.size(); ++k) {
    if (cross(poly[(k + 1) % poly.size()] - poly[k], p - poly[k]) < 0) return false;
  }
  return true;
}

// Closed form: distance from a segment to a convex polygon (0 if they meet).
double segmentPolygon(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const PolygonVertices& poly) {
  if (insideConvexCcw(poly, a) || insideConvexCcw(poly, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < poly.size(); ++k) {
    best = std::min(best, segmentSegment(a, b, poly[k], poly[(k + 1) % poly.size()]));
  }
  return best;
}

Obstacle circle(Eigen::Vector2d c, double r) { return Obstacle{CircleObstacle{c, r}, ""}; }
Obstacle box(Eigen::Vector2d c, Eigen::Vector2d size, double angle) {
  return Obstacle{BoxObstacle{c, size, angle}, ""};
}
Obstacle polygon(PolygonVertices points, std::string name = "") {
  return Obstacle{PolygonObstacle{std::move(points)}, std::move(name)};
}

WorldDefinition definitionOf(std::vector<Obstacle> obstacles, Eigen::VectorXd lengths,
                             std::optional<double> width = std::nullopt) {
  WorldDefinition definition;
  definition.obstacles = std::move(obstacles);
  definition.linkLengths = std::move(lengths);
  definition.linkWidth = width;
  return definition;
}

World makeWorld(std::vector<Obstacle> obstacles, Eigen::VectorXd lengths, double width,
                Eigen::Vector2d base = Eigen::Vector2d::Zero(), double scale = 1.0) {
  WorldDefinition definition;
  definition.obstacles = std::move(obstacles);
  definition.linkLengths = std::move(lengths);
  definition.linkWidth = width;
  definition.base = base;
  definition.lengthScale = scale;
  auto world = World::create(definition);
  if (!world) qFatal("%s", world.error().c_str());
  return *world;
}

double clearanceOfOneLink(const World& world, double angle) {
  WorldWorkspace ws(world);
  WorldReport report = world.makeReport();
  Eigen::VectorXd q(1);
  q << angle;
  world.query(q, ws, report);
  return report.linkClearance[0];
}

double polygonArea(const std::vector<PolygonVertices>& parts) {
  double area = 0;
  for (const auto& part : parts) area += 0.5 * signedDoubleArea(part);
  return area;
}

void checkParts(const std::vector<PolygonVertices>& parts) {
  for (const auto& part : parts) {
    QVERIFY(part.size() >= 3 && part.size() <= 8);
    QVERIFY(isConvexCounterClockwise(part));
  }
}

}  // namespace

class TestWorld : public QObject {
  Q_OBJECT

 private slots:
  void linkVersusCircleMatchesClosedForm() {
    const double length = 0.8;
    const double width = 0.2;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-0.6, 1.4);
    std::uniform_real_distribution<double> radius(0.02, 0.3);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    double worst = 0;
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Vector2d base(coord(rng) * 0.2, coord(rng) * 0.2);
      const Eigen::Vector2d center(coord(rng), coord(rng));
      const double r = radius(rng);
      const double theta = angle(rng);
      World world = makeWorld({circle(center, r)}, Eigen::VectorXd::Constant(1, length), width, base);
      const Eigen::Vector2d tip = base + length * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      // clearance = max(0, dist(c, segment) − r − w/2)
      const double expected = std::max(0.0, pointSegment(center, base, tip) - r - width / 2);
      const double got = clearanceOfOneLink(world, theta);
      worst = std::max(worst, std::abs(got - expected));
      QVERIFY2(std::abs(got - expected) < kClearanceTolerance, qPrintable(QString::number(got - expected)));
    }
    qInfo("link vs circle: max |clearance − closed form| = %.3g m over 500 cases", worst);
  }

  void linkVersusAxisAlignedAndRotatedBox() {
    const double length = 0.08;
    const double width = 0.02;
    // box above the straight link: clearance = h − b/2 − w/2
    World above = makeWorld({box({0.04, 0.05}, {0.03, 0.02}, 0.0)}, Eigen::VectorXd::Constant(1, length), width);
    QVERIFY(std::abs(clearanceOfOneLink(above, 0.0) - (0.05 - 0.01 - 0.01)) < kClearanceTolerance);
    // a square turned 45° points a corner at the link: lowest corner at d − s/√2
    const double s = 0.02;
    const double d = 0.04;
    World diamond = makeWorld({box({0.04, d}, {s, s}, kPi / 4)}, Eigen::VectorXd::Constant(1, length), width);
    QVERIFY(std::abs(clearanceOfOneLink(diamond, 0.0) - (d - s / std::sqrt(2.0) - width / 2)) < kClearanceTolerance);

    // random rotated boxes against the closed-form segment–polygon distance
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coord(-0.1, 0.2);
    std::uniform_real_distribution<double> side(0.005, 0.08);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    double worst = 0;
    for (int trial = 0; trial < 500; ++trial) {
      const BoxObstacle b{{coord(rng), coord(rng)}, {side(rng), side(rng)}, angle(rng)};
      auto pieces = convexPieces({Obstacle{b, ""}});
      QVERIFY(pieces.ok());
      const double theta = angle(rng);
      World world = makeWorld({Obstacle{b, ""}}, Eigen::VectorXd::Constant(1, length), width);
      const Eigen::Vector2d tip = length * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      const double expected =
          std::max(0.0, segmentPolygon(Eigen::Vector2d::Zero(), tip, pieces->front().vertices) - width / 2);
      const double got = clearanceOfOneLink(world, theta);
      worst = std::max(worst, std::abs(got - expected));
      QVERIFY2(std::abs(got - expected) < kClearanceTolerance, qPrintable(QString::number(got - expected)));
    }
    qInfo("link vs rotated box: max |clearance − closed form| = %.3g m over 500 cases", worst);
  }

  void boxCornersAreWhereTheAngleSays() {
    auto pieces = convexPieces({box({1.0, 2.0}, {2.0, 1.0}, kPi / 2)});
    QVERIFY(pieces.ok());
    QCOMPARE(pieces->size(), std::size_t{1});
    // turned by 90°: extent 1 along x, 2 along y
    for (const Eigen::Vector2d& v : pieces->front().vertices) {
      QVERIFY(std::abs(std::abs(v.x() - 1.0) - 0.5) < 1e-12);
      QVERIFY(std::abs(std::abs(v.y() - 2.0) - 1.0) < 1e-12);
    }
  }

  void clearanceFallsToZeroAtTouching() {
    const double length = 0.08;
    const double width = 0.02;
    const double r = 0.03;
    double previous = std::numeric_limits<double>::infinity();
    for (double gap : {0.02, 0.01, 1e-3, 1e-4, 1e-5, 0.0}) {
      // circle above the middle of the link: centre height = w/2 + r + gap
      World world = makeWorld({circle({0.04, width / 2 + r + gap}, r)}, Eigen::VectorXd::Constant(1, length), width);
      const double c = clearanceOfOneLink(world, 0.0);
      QVERIFY(std::abs(c - gap) < kClearanceTolerance);
      QVERIFY(c < previous);
      previous = c;
    }
    World overlapping = makeWorld({circle({0.04, width / 2 + r - 1e-3}, r)}, Eigen::VectorXd::Constant(1, length), width);
    WorldWorkspace ws(overlapping);
    WorldReport report = overlapping.makeReport();
    overlapping.query(Eigen::VectorXd::Zero(1), ws, report);
    QCOMPARE_EQ(report.linkClearance[0], 0.0);
    QCOMPARE(report.obstacleContacts.size(), std::size_t{1});
    QVERIFY(overlapping.firstObstacleContact(Eigen::VectorXd::Zero(1), ws).has_value());
    World apart = makeWorld({circle({0.04, width / 2 + r + 1e-4}, r)}, Eigen::VectorXd::Constant(1, length), width);
    WorldWorkspace wsApart(apart);
    QVERIFY(!apart.firstObstacleContact(Eigen::VectorXd::Zero(1), wsApart).has_value());
  }

  void concaveLShapeIsSplitAndItsNotchIsFree() {
    const PolygonVertices l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    auto parts = convexDecomposition(l);
    QVERIFY(parts.ok());
    QVERIFY(parts->size() >= 2);
    checkParts(*parts);
    QVERIFY(std::abs(polygonArea(*parts) - 3.0) < kAreaTolerance);
    // clockwise input gives the same area
    PolygonVertices reversed(l.rbegin(), l.rend());
    auto partsReversed = convexDecomposition(reversed);
    QVERIFY(partsReversed.ok());
    QVERIFY(std::abs(polygonArea(*partsReversed) - 3.0) < kAreaTolerance);

    // a link in the notch (inside the convex hull, outside the L): clearance to the inner edges
    const double width = 0.1;
    World world = makeWorld({polygon(l, "L")}, Eigen::VectorXd::Constant(1, 0.6), width, {1.2, 1.5});
    // nearest: the inner vertical edge x = 1 at 0.2, minus w/2
    QVERIFY(std::abs(clearanceOfOneLink(world, 0.0) - (0.2 - width / 2)) < kClearanceTolerance);
    // pointing down into the lower arm of the L: a contact, reported as obstacle 0
    WorldWorkspace ws(world);
    Eigen::VectorXd down(1);
    down << -kPi / 2;
    auto contact = world.firstObstacleContact(down, ws);
    QVERIFY(contact.has_value());
    QCOMPARE(contact->obstacle, 0);
  }

  void twelveGonIsSplitIntoBox2dSizedParts() {
    const double radius = 0.1;
    PolygonVertices gon;
    for (int k = 0; k < 12; ++k) gon.emplace_back(radius * std::cos(2 * kPi * k / 12), radius * std::sin(2 * kPi * k / 12));
    auto parts = convexDecomposition(gon);
    QVERIFY(parts.ok());
    QVERIFY(parts->size() >= 2);
    checkParts(*parts);
    // area of the regular 12-gon: ½·12·R²·sin(2π/12) = 3R²
    QVERIFY(std::abs(polygonArea(*parts) - 3 * radius * radius) < kAreaTolerance);
    // a vertical link at x = X beside the vertex (R, 0): clearance = X − R − w/2
    const double width = 0.02;
    const double x = 0.15;
    World world = makeWorld({polygon(gon)}, Eigen::VectorXd::Constant(1, 0.08), width, {x, -0.04});
    QVERIFY(std::abs(clearanceOfOneLink(world, kPi / 2) - (x - radius - width / 2)) < kClearanceTolerance);
    // a small convex polygon is kept whole
    auto triangle = convexDecomposition({{0, 0}, {1, 0}, {0, 1}});
    QVERIFY(triangle.ok());
    QCOMPARE(triangle->size(), std::size_t{1});
  }

  void selfIntersectingPolygonIsRefused() {
    auto bowtie = convexDecomposition({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
    QVERIFY(!bowtie.ok());
    QVERIFY2(bowtie.error().find("self-intersecting") != std::string::npos, bowtie.error().c_str());
    auto world = World::create(definitionOf({polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "bowtie")}, Eigen::VectorXd::Constant(2, 0.08)));
    QVERIFY(!world.ok());
    QVERIFY2(world.error().find("obstacle 1 (\"bowtie\")") != std::string::npos, world.error().c_str());
    QVERIFY(!convexDecomposition({{0, 0}, {1, 0}, {2, 0}}).ok());          // zero area
    QVERIFY(!convexDecomposition({{0, 0}, {1, 0}}).ok());                  // too few
    QVERIFY(!convexDecomposition({{0, 0}, {2, 0}, {1, 0}, {1, 1}}).ok());  // folds back
    auto badCircle = World::create(definitionOf({circle({0, 0}, -0.1)}, Eigen::VectorXd::Constant(2, 0.08)));
    QVERIFY(!badCircle.ok());
    QVERIFY2(badCircle.error().find("radius") != std::string::npos, badCircle.error().c_str());
    QVERIFY(!World::create(definitionOf({}, Eigen::VectorXd::Constant(2, -1.0))).ok());
    QVERIFY(!World::create(definitionOf({}, Eigen::VectorXd::Constant(2, 0.08), 0.0)).ok());
  }

  void foldedArmTouchesItself() {
    const double length = 0.08;
    const double width = 0.02;
    World world = makeWorld({}, Eigen::VectorXd::Constant(3, length), width);
    WorldWorkspace ws(world);
    WorldReport report = world.makeReport();
    Eigen::VectorXd straight = Eigen::VectorXd::Zero(3);
    world.query(straight, ws, report);
    QVERIFY(report.selfContacts.empty());
    QVERIFY(std::isinf(report.minClearance()));
    Eigen::VectorXd folded(3);
    folded << 0.0, 2.8, 2.8;  // link 3 comes back across link 1
    world.query(folded, ws, report);
    QCOMPARE(report.selfContacts.size(), std::size_t{1});
    QCOMPARE(report.selfContacts.front(), (SelfContact{0, 2}));
    QVERIFY(world.summarize(folded, ws).selfContact);

    // random postures: self-contact iff the closed-form segment distance of links 1, 3 ≤ w
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    Eigen::Matrix2Xd joints(2, 4);
    int contacts = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      Eigen::VectorXd q(3);
      q << angle(rng), angle(rng), angle(rng);
      double theta = 0;
      joints.col(0).setZero();
      for (int i = 0; i < 3; ++i) {
        theta += q[i];
        joints.col(i + 1) = joints.col(i) + length * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      }
      const double d = segmentSegment(joints.col(0), joints.col(1), joints.col(2), joints.col(3));
      if (std::abs(d - width) < kClearanceTolerance) continue;  // too close to call in float
      world.query(q, ws, report);
      QCOMPARE(!report.selfContacts.empty(), d < width);
      contacts += d < width;
    }
    QVERIFY(contacts > 10);  // the sample did exercise both outcomes
  }

  void summaryAndFirstContactAgreeWithFullQuery() {
    const PolygonVertices l{{0.3, -0.1}, {0.5, -0.1}, {0.5, 0.0}, {0.4, 0.0}, {0.4, 0.1}, {0.3, 0.1}};
    World world = makeWorld({circle({0.3, 0.25}, 0.05), box({0.5, -0.2}, {0.1, 0.06}, 0.3), polygon(l)},
                            Eigen::VectorXd::Constant(10, 0.08), 0.02);
    WorldWorkspace ws(world);
    WorldReport report = world.makeReport();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-0.8, 0.8);
    int hits = 0;
    for (int trial = 0; trial < 1000; ++trial) {
      Eigen::VectorXd q(10);
      for (int i = 0; i < 10; ++i) q[i] = angle(rng);
      world.query(q, ws, report);
      const WorldSummary summary = world.summarize(q, ws);
      QCOMPARE(summary.obstacleHit, !report.obstacleContacts.empty());
      QCOMPARE(summary.selfContact, !report.selfContacts.empty());
      QCOMPARE(summary.clearance, report.minClearance());
      const auto first = world.firstObstacleContact(q, ws);
      QCOMPARE(first.has_value(), !report.obstacleContacts.empty());
      if (first) QCOMPARE(*first, report.obstacleContacts.front());
      for (int i = 0; i < 10; ++i) {
        const bool linkHit = std::any_of(report.obstacleContacts.begin(), report.obstacleContacts.end(),
                                         [i](const ObstacleContact& c) { return c.link == i; });
        QCOMPARE(linkHit, report.linkClearance[i] == 0.0);
      }
      hits += summary.obstacleHit;
    }
    QVERIFY(hits > 10 && hits < 990);
  }

  void postureQueryUsesTheCurve() {
    World world = makeWorld({circle({0.4, 0.0}, 0.02)}, Eigen::VectorXd::Constant(10, 0.08), 0.02);
    PostureJacobian map(10, 0.08);
    WorldWorkspace ws(world);
    QVERIFY(world.summarize(map, Posture::Zero(), ws).obstacleHit);
    QVERIFY(!world.summarize(map, Posture(0.0, 0.0, 0.5), ws).obstacleHit);
  }

  void lengthScaleDoesNotChangeTheAnswer() {
    // float precision is relative: scaling by 10 leaves the clearance error where it was, and
    // the same queries give the same clearance at both scales
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> coord(-0.2, 0.9);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    double worst[2] = {0, 0};
    double worstBetween = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::Vector2d center(coord(rng), coord(rng));
      const double theta = angle(rng);
      const Eigen::Vector2d tip = 0.8 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      const double expected = std::max(0.0, pointSegment(center, Eigen::Vector2d::Zero(), tip) - 0.05 - 0.01);
      double clearance[2] = {0, 0};
      for (int s = 0; s < 2; ++s) {
        World world = makeWorld({circle(center, 0.05)}, Eigen::VectorXd::Constant(1, 0.8), 0.02, {0, 0}, s ? 10.0 : 1.0);
        clearance[s] = clearanceOfOneLink(world, theta);
        worst[s] = std::max(worst[s], std::abs(clearance[s] - expected));
      }
      worstBetween = std::max(worstBetween, std::abs(clearance[1] - clearance[0]));
      QVERIFY2(std::abs(clearance[1] - clearance[0]) <= kClearanceTolerance, qPrintable(QString::number(trial)));
    }
    qInfo("max |clearance − closed form| = %.3g m at scale 1, %.3g m at scale 10; max |scale 10 − scale 1| = %.3g m",
          worst[0], worst[1], worstBetween);
    QVERIFY(worst[0] < kClearanceTolerance);
    QVERIFY(worst[1] < kClearanceTolerance);
  }

  void queriesDoNotAllocate() {
    World world = makeWorld({circle({0.3, 0.25}, 0.05), box({0.5, -0.2}, {0.1, 0.06}, 0.3)},
                            Eigen::VectorXd::Constant(10, 0.08), 0.02);
    PostureJacobian map(10, 0.08);
    WorldWorkspace ws(world);
    WorldReport report = world.makeReport();
    Eigen::VectorXd q = Eigen::VectorXd::Constant(10, 0.3);
    const long before = testing::heapAllocations.load();
    world.query(q, ws, report);
    world.query(map, Posture(0.6, -0.3, 0.5), ws, report);
    const WorldSummary s = world.summarize(map, Posture(0.6, -0.3, 0.5), ws);
    const auto contact = world.firstObstacleContact(q, ws);
    QCOMPARE(testing::heapAllocations.load() - before, 0L);
    Q_UNUSED(s);
    Q_UNUSED(contact);
  }

  void aReportOfTheLongestArmKeepsBoundedRoom() {
    // The scene limit, 100000 links: room for every pair of links would be 5e9 contacts (40 GB,
    // std::bad_alloc on the workbench's GUI thread, monkey seed 23); it keeps 4 per link.
    constexpr int n = 100000;
    const World longest = makeWorld({circle({0.3, 0.25}, 0.05)}, Eigen::VectorXd::Constant(n, 1e-5), 4e-6);
    const WorldReport room = longest.makeReport();
    QVERIFY(room.selfContacts.capacity() <= std::size_t{4} * n);
    QVERIFY(room.obstacleContacts.capacity() <= std::size_t{4} * n);
    QCOMPARE(room.linkClearance.size(), Eigen::Index{n});
    // More contacts than the room are still all reported (the vector grows): 300 links with
    // every joint but the first turned by π run back and forth over one stretch, each
    // overlapping every link but its neighbours, about 300²/2 pairs for a room of 4096.
    constexpr int folded = 300;
    const World arm = makeWorld({}, Eigen::VectorXd::Constant(folded, 0.01), 0.004);
    WorldReport report = arm.makeReport();
    QVERIFY(report.selfContacts.capacity() <= std::size_t{4096});
    WorldWorkspace ws(arm);
    Eigen::VectorXd q = Eigen::VectorXd::Constant(folded, kPi);
    q[0] = 0.0;
    arm.query(q, ws, report);
    QVERIFY2(report.selfContacts.size() > std::size_t{4096}, qPrintable(QString::number(report.selfContacts.size())));
  }
};

QTEST_APPLESS_MAIN(TestWorld)
#include "test_world.moc"
