// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"
#include "posturelab/world/box2d_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <box2d/box2d.h>

#include "posturelab/world/obstacle_geometry.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab {
namespace {

constexpr uint16 kObstacleCategory = 0x0001;
constexpr uint16 kLinkCategory = 0x0002;

b2Vec2 toBox2d(const Eigen::Vector2d& v, double scale) {
  return b2Vec2(static_cast<float>(v.x() * scale), static_cast<float>(v.y() * scale));
}

}  // namespace

struct Box2dPlant::Impl {
  ArmModel model;
  std::vector<ConvexPiece> pieces;
  Eigen::Vector2d base;
  double width = 0.0;
  Box2dPlantOptions options;

  std::unique_ptr<b2World> world;
  b2Body* obstacleBody = nullptr;
  std::vector<b2Body*> bodies;           ///< link i, base to tip
  std::vector<b2RevoluteJoint*> joints;  ///< joint i: ground–link 1, then link i−1–link i
  Eigen::VectorXd q, qd, torque;
  std::vector<ContactPoint> contacts;  ///< of the last Box2D step (see box2d_plant.hpp)

  Impl(ArmModel m) : model(std::move(m)) {}
  void build(const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::VectorXd>& qd0);
  void readState();
  void readContacts(double h);
};

void Box2dPlant::Impl::build(const Eigen::Ref<const Eigen::VectorXd>& q0,
                             const Eigen::Ref<const Eigen::VectorXd>& qd0) {
  const double s = options.lengthScale;
  const int n = model.links();
  bodies.clear();
  joints.clear();
  contacts.clear();
  world = std::make_unique<b2World>(b2Vec2(0.0f, static_cast<float>(-model.gravity() * s)));
  world->SetAllowSleeping(false);
  world->SetWarmStarting(options.warmStarting);
  world->SetContinuousPhysics(true);

  // Box2D's origin is the arm base: coordinates stay small, float keeps its precision.
  b2BodyDef groundDef;
  b2Body* ground = world->CreateBody(&groundDef);
  b2BodyDef obstacleDef;
  obstacleBody = world->CreateBody(&obstacleDef);
  for (const ConvexPiece& piece : pieces) {
    b2FixtureDef fixture;
    fixture.filter.categoryBits = kObstacleCategory;
    fixture.filter.maskBits = kLinkCategory;
    fixture.userData.pointer = static_cast<uintptr_t>(piece.obstacle) + 1;  // 0 would mean "none"
    if (piece.isCircle) {
      b2CircleShape circle;
      circle.m_p = toBox2d(piece.center - base, s);
      circle.m_radius = static_cast<float>(piece.radius * s);
      fixture.shape = &circle;
      obstacleBody->CreateFixture(&fixture);
    } else {
      std::array<b2Vec2, b2_maxPolygonVertices> vertices;
      for (std::size_t k = 0; k < piece.vertices.size(); ++k) vertices[k] = toBox2d(piece.vertices[k] - base, s);
      b2PolygonShape polygon;
      polygon.Set(vertices.data(), static_cast<int32>(piece.vertices.size()));
      fixture.shape = &polygon;
      obstacleBody->CreateFixture(&fixture);
    }
  }

  // Link i: origin at joint i, θ_i = q_1 + … + q_i, ω_i = q̇_1 + … + q̇_i.
  const float halfWidth = static_cast<float>(0.5 * width * s);
  double theta = 0.0;
  double omega = 0.0;
  Eigen::Vector2d joint = Eigen::Vector2d::Zero();     // [m], relative to the base
  Eigen::Vector2d jointVelocity = Eigen::Vector2d::Zero();  // [m/s]
  b2Body* previous = ground;
  for (int i = 0; i < n; ++i) {
    theta += q0[i];
    omega += qd0[i];
    const double length = model.lengths()[i];
    const Eigen::Vector2d axis(std::cos(theta), std::sin(theta));
    const Eigen::Vector2d normal(-axis.y(), axis.x());
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = toBox2d(joint, s);
    def.angle = static_cast<float>(theta);
    // v_com = v_joint + ω × (R(θ)·(c, 0))
    const double com = model.comOffsets()[i];
    def.linearVelocity = toBox2d(jointVelocity + omega * com * normal, s);
    def.angularVelocity = static_cast<float>(omega);
    def.bullet = false;
    def.userData.pointer = static_cast<uintptr_t>(i) + 1;  // link i + 1; the ground has 0
    b2Body* body = world->CreateBody(&def);

    b2FixtureDef fixture;
    fixture.density = 1.0f;
    fixture.filter.categoryBits = kLinkCategory;
    fixture.filter.maskBits = options.selfCollision ? (kObstacleCategory | kLinkCategory) : kObstacleCategory;
    b2PolygonShape box;
    const float scaledLength = static_cast<float>(length * s);
    box.SetAsBox(0.5f * scaledLength, std::max(halfWidth - b2_polygonRadius, 0.5f * halfWidth),
                 b2Vec2(0.5f * scaledLength, 0.0f), 0.0f);
    fixture.shape = &box;
    body->CreateFixture(&fixture);
    b2CircleShape disc;
    disc.m_radius = halfWidth;
    disc.m_p.Set(0.0f, 0.0f);
    fixture.shape = &disc;
    body->CreateFixture(&fixture);
    disc.m_p.Set(scaledLength, 0.0f);
    body->CreateFixture(&fixture);
    // I about the body origin = s²·I_com + m·(s·c)²  (I' = s²·I)
    b2MassData mass;
    mass.mass = static_cast<float>(model.masses()[i]);
    mass.center.Set(static_cast<float>(com * s), 0.0f);
    mass.I = static_cast<float>(s * s * (model.inertias()[i] + model.masses()[i] * com * com));
    body->SetMassData(&mass);

    b2RevoluteJointDef jointDef;
    jointDef.Initialize(previous, body, toBox2d(joint, s));
    jointDef.collideConnected = false;
    joints.push_back(static_cast<b2RevoluteJoint*>(world->CreateJoint(&jointDef)));
    bodies.push_back(body);

    // next joint: p_{i+1} = p_i + L_i·axis, v_{i+1} = v_i + ω_i × (L_i·axis)
    jointVelocity += omega * length * normal;
    joint += length * axis;
    previous = body;
  }
  readState();
}

void Box2dPlant::Impl::readContacts(double h) {
  contacts.clear();
  const double s = options.lengthScale;
  for (b2Contact* c = world->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    b2Fixture* fixtureA = c->GetFixtureA();
    b2Fixture* fixtureB = c->GetFixtureB();
    const bool obstacleIsA = fixtureA->GetBody() == obstacleBody;
    const bool obstacleIsB = fixtureB->GetBody() == obstacleBody;
    if (obstacleIsA == obstacleIsB) continue;  // link–link: internal to the arm
    b2Fixture* obstacle = obstacleIsA ? fixtureA : fixtureB;
    b2Body* link = (obstacleIsA ? fixtureB : fixtureA)->GetBody();
    const b2Manifold* manifold = c->GetManifold();
    b2WorldManifold worldManifold;
    c->GetWorldManifold(&worldManifold);
    // Box2D's normal points from A to B; the push on the link points away from the obstacle.
    const double sign = obstacleIsA ? 1.0 : -1.0;
    const Eigen::Vector2d normal(sign * worldManifold.normal.x, sign * worldManifold.normal.y);
    for (int k = 0; k < manifold->pointCount; ++k) {
      const double impulse = manifold->points[k].normalImpulse;  // p' = s·p [Box2D units]
      if (!(impulse > 0.0)) continue;
      ContactPoint point;
      point.link = static_cast<int>(link->GetUserData().pointer) - 1;
      point.obstacle = static_cast<int>(obstacle->GetUserData().pointer) - 1;
      point.point = base + Eigen::Vector2d(worldManifold.points[k].x, worldManifold.points[k].y) / s;
      point.normal = normal;
      point.normalForce = impulse / (s * h);  // F = p/h = p'/(s·h) [N]
      contacts.push_back(point);
    }
  }
}

void Box2dPlant::Impl::readState() {
  // q_1 = θ_1, q_i = θ_i − θ_{i−1}; q̇ likewise
  double previousAngle = 0.0;
  double previousRate = 0.0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const double angle = bodies[i]->GetAngle();
    const double rate = bodies[i]->GetAngularVelocity();
    q[static_cast<Eigen::Index>(i)] = angle - previousAngle;
    qd[static_cast<Eigen::Index>(i)] = rate - previousRate;
    previousAngle = angle;
    previousRate = rate;
  }
}

Box2dPlant::Box2dPlant(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Box2dPlant::~Box2dPlant() = default;

Result<std::unique_ptr<Box2dPlant>> Box2dPlant::create(const ArmModel& model, const std::vector<Obstacle>& obstacles,
                                                       const Eigen::Vector2d& base, double linkWidth,
                                                       const Box2dPlantOptions& options) {
  if (!std::isfinite(options.lengthScale) || options.lengthScale <= 0.0) {
    return fail("box2d plant: length scale must be positive and finite (got " + formatNumber(options.lengthScale) + ")");
  }
  if (options.velocityIterations < 1) return fail("box2d plant: velocity iterations must be at least 1");
  if (options.positionIterations < 0) return fail("box2d plant: position iterations must not be negative");
  if (options.substeps < 1) return fail("box2d plant: substeps must be at least 1");
  if (!std::isfinite(linkWidth) || linkWidth <= 0.0) {
    return fail("box2d plant: arm width must be positive and finite (got " + formatNumber(linkWidth) + ")");
  }
  if (!base.allFinite()) return fail("box2d plant: arm base is not finite");
  auto pieces = convexPieces(obstacles);
  if (!pieces) return pieces.failure();
  auto impl = std::make_unique<Impl>(model);
  impl->pieces = std::move(*pieces);
  impl->base = base;
  impl->width = linkWidth;
  impl->options = options;
  const int n = model.links();
  impl->q = Eigen::VectorXd::Zero(n);
  impl->qd = Eigen::VectorXd::Zero(n);
  impl->torque = Eigen::VectorXd::Zero(n);
  // Each link touches few pieces with at most b2_maxManifoldPoints points each.
  impl->contacts.reserve(static_cast<std::size_t>(n) * b2_maxManifoldPoints * 2);
  impl->build(impl->q, impl->qd);
  return std::unique_ptr<Box2dPlant>(new Box2dPlant(std::move(impl)));
}

int Box2dPlant::links() const { return impl_->model.links(); }
const Eigen::VectorXd& Box2dPlant::q() const { return impl_->q; }
const Eigen::VectorXd& Box2dPlant::qd() const { return impl_->qd; }
const Box2dPlantOptions& Box2dPlant::options() const { return impl_->options; }

void Box2dPlant::reset(const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::VectorXd>& qd0) {
  impl_->build(q0, qd0);
}

void Box2dPlant::step(const Eigen::Ref<const Eigen::VectorXd>& tau, double dt) {
  Impl& p = *impl_;
  const double s2 = p.options.lengthScale * p.options.lengthScale;
  const int n = links();
  const float h = static_cast<float>(dt / p.options.substeps);
  for (int sub = 0; sub < p.options.substeps; ++sub) {
    if (sub > 0) p.readState();
    // joint torque τ_i − b_i·q̇_i, scaled by s², on link i, its reaction on link i−1
    for (int i = 0; i < n; ++i) p.torque[i] = s2 * (tau[i] - p.model.frictions()[i] * p.qd[i]);
    for (int i = 0; i < n; ++i) {
      const double net = p.torque[i] - (i + 1 < n ? p.torque[i + 1] : 0.0);
      p.bodies[static_cast<std::size_t>(i)]->ApplyTorque(static_cast<float>(net), true);
    }
    p.world->Step(h, p.options.velocityIterations, p.options.positionIterations);
  }
  p.readState();
  p.readContacts(h);
}

std::span<const ContactPoint> Box2dPlant::contacts() const { return impl_->contacts; }

double Box2dPlant::maxJointGap() const {
  double gap = 0.0;
  for (const b2RevoluteJoint* joint : impl_->joints) {
    gap = std::max(gap, static_cast<double>((joint->GetAnchorA() - joint->GetAnchorB()).Length()));
  }
  return gap / impl_->options.lengthScale;
}

int Box2dPlant::obstacleContacts() const {
  int count = 0;
  for (const b2Contact* c = impl_->world->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const b2Body* a = c->GetFixtureA()->GetBody();
    const b2Body* b = c->GetFixtureB()->GetBody();
    if (a == impl_->obstacleBody || b == impl_->obstacleBody) count += c->GetManifold()->pointCount;
  }
  return count;
}

Result<std::unique_ptr<Plant>> makeBox2dPlant(const Scene& scene, const Box2dPlantOptions& options,
                                              bool useSceneSubsteps) {
  auto model = scene.plantArmModel();
  if (!model) return model.failure();
  Box2dPlantOptions chosen = options;
  if (useSceneSubsteps) chosen.substeps = std::max(1, scene.simulation.substeps);
  auto plant = Box2dPlant::create(*model, scene.obstacles, scene.arm.base, scene.arm.effectiveWidth(), chosen);
  if (!plant) return plant.failure();
  return std::unique_ptr<Plant>(std::move(*plant));
}

}  // namespace posturelab
