// SPDX-License-Identifier: GPL-3.0-or-later
// The Box2D plant: contacts stop the arm, collisions are reported, the paper scene runs and
// feedforward beats PD on it and stays within ≈ 2e-5 rad at 1 ms (asserted), runs are
// deterministic (bit for bit), joints hold together; one cold step gives the exact
// acceleration; and a fidelity sweep against the exact rigid plant over Box2D's settings,
// each number printed with qInfo and asserted against its measured bound.
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

#include <QtTest>

#include "posturelab/world/box2d_plant.hpp"
#include "posturelab/plant/rigid_plant.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/world_collision_monitor.hpp"

using namespace posturelab;

namespace {

/// Box2D lets bodies sink b2_linearSlop = 5 mm (Box2D units) into each other: 0.5 mm at s = 10.
constexpr double kContactPenetration = 1e-3;  // [m]
/// The Box2D joints stay together to this [m] over the paper run (measured ≈ 1e-6).
constexpr double kJointGapTolerance = 1e-4;
/// The paper scene under feedforward with the controller at 1 ms on the Box2D plant stays
/// within this of its path [rad] (the claim ≈ 2e-5 rad; measured 2.09e-5).
constexpr double kBox2dFeedforwardErrorAt1ms = 3e-5;

std::unique_ptr<Box2dPlant> box2dPlant(const Scene& scene, const Box2dPlantOptions& options = {}) {
  auto model = scene.plantArmModel();
  if (!model) qFatal("%s", model.error().c_str());
  auto plant = Box2dPlant::create(*model, scene.obstacles, scene.arm.base, scene.arm.effectiveWidth(), options);
  if (!plant) qFatal("%s", plant.error().c_str());
  return std::move(*plant);
}

SimulationRun run(const Scene& scene, ControllerType controller, Plant* plant, CollisionMonitor* monitor = nullptr) {
  SimulationOptions options;
  options.plant = plant;
  options.collisions = monitor;
  auto result = simulate(scene, controller, options);
  if (!result) qFatal("%s", result.error().c_str());
  return std::move(*result);
}

Scene paperWithoutObstacles() {
  Scene scene = Scene::paperDefaults();
  scene.obstacles.clear();
  return scene;
}

// max(worst, x) that keeps a NaN (std::max(worst, NaN) is worst): a NaN anywhere fails every
// bound below
double maxKeepingNan(double worst, double x) { return x <= worst ? worst : x; }

// max over rows and joints of |q_a − q_b|
double maxJointDeviation(const Trace& a, const Trace& b) {
  double worst = 0;
  const int rows = std::min(a.rows(), b.rows());
  for (int k = 0; k < rows; ++k) {
    for (int i = 0; i < a.links(); ++i) {
      worst = maxKeepingNan(worst, std::abs(a.value(k, a.column(JointGroup::Q, i)) - b.value(k, b.column(JointGroup::Q, i))));
    }
  }
  return worst;
}

struct Replay {
  double deviationAt1s = 0;   ///< max_i |Δq_i| at t = 1 s [rad]
  double deviationAt2s = 0;   ///< at t = 2 s
  double maxDeviation = 0;    ///< over the whole run
  double maxJointGap = 0;     ///< [m]
};

// Feeds the torque history of `trace` (rows 0 … N−1, each held for dt) to the Box2D plant and
// to the exact rigid plant (RK4, 20 substeps) from the same start, and compares q.
Replay replay(const Scene& scene, const Trace& trace, Box2dPlant& box2d, double dt) {
  auto model = scene.plantArmModel();
  RigidPlant exact(*model, IntegratorType::Rk4, 20);
  const int n = trace.links();
  Eigen::VectorXd q0(n), qd0(n), tau(n);
  for (int i = 0; i < n; ++i) {
    q0[i] = trace.value(0, trace.column(JointGroup::Q, i));
    qd0[i] = trace.value(0, trace.column(JointGroup::Qdot, i));
  }
  exact.reset(q0, qd0);
  box2d.reset(q0, qd0);
  Replay result;
  for (int k = 0; k + 1 < trace.rows(); ++k) {
    for (int i = 0; i < n; ++i) tau[i] = trace.value(k, trace.column(JointGroup::Tau, i));
    exact.step(tau, dt);
    box2d.step(tau, dt);
    double deviation = 0;
    for (int i = 0; i < n; ++i) deviation = maxKeepingNan(deviation, std::abs(exact.q()[i] - box2d.q()[i]));
    const double t = (k + 1) * dt;
    if (std::abs(t - 1.0) < 0.5 * dt) result.deviationAt1s = deviation;
    if (std::abs(t - 2.0) < 0.5 * dt) result.deviationAt2s = deviation;
    result.maxDeviation = maxKeepingNan(result.maxDeviation, deviation);
    result.maxJointGap = maxKeepingNan(result.maxJointGap, box2d.maxJointGap());
  }
  return result;
}

}  // namespace

class TestBox2dPlant : public QObject {
  Q_OBJECT

 private slots:
  void contactStopsTheArmAtAnObstacle() {
    // one link of 8 cm, width 2 cm, swung counter-clockwise by a constant torque towards a
    // disc of radius 1 cm at 6 cm from the base, at 0.8 rad: the capsule touches it at
    // θ = 0.8 − asin((r + w/2)/d)
    Scene scene = paperWithoutObstacles();
    scene.arm.definition.links.resize(1);
    scene.arm.width = 0.02;
    const double d = 0.06;
    const double r = 0.01;
    scene.obstacles = {Obstacle{CircleObstacle{{d * std::cos(0.8), d * std::sin(0.8)}, r}, "post"}};
    const double touching = 0.8 - std::asin((r + 0.01) / d);
    auto box2d = box2dPlant(scene);
    auto model = scene.plantArmModel();
    RigidPlant rigid(*model, IntegratorType::Rk4, 1);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    box2d->reset(zero, zero);
    rigid.reset(zero, zero);
    const Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 0.01);  // [N·m]
    double maxAngle = 0;
    int contactSteps = 0;
    for (int k = 0; k < 2000; ++k) {
      box2d->step(tau, 0.001);
      rigid.step(tau, 0.001);
      maxAngle = std::max(maxAngle, box2d->q()[0]);
      contactSteps += box2d->obstacleContacts() > 0;
    }
    qInfo("stopped at %.5f rad, touching angle %.5f rad, free arm reached %.3f rad", maxAngle, touching, rigid.q()[0]);
    QVERIFY(rigid.q()[0] > 1.5);  // without the obstacle the link would have swung far past it
    QVERIFY(maxAngle > touching - 0.05);
    QVERIFY(maxAngle < touching + kContactPenetration / (d - r));
    QVERIFY(contactSteps > 1000);  // it stays in contact, pushed against the post
  }

  void collisionIsReported() {
    // the paper scene with a disc placed where the arm passes at mid-path
    Scene scene = paperWithoutObstacles();
    scene.simulation.dt = 0.001;
    PostureJacobian map(scene.linkLengths());
    const Eigen::VectorXd q = map.jointAngles(scene.path.waypoints[1]);
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    double theta = 0;
    for (int i = 0; i < 6; ++i) {
      theta += q[i];
      p += 0.08 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    }
    scene.obstacles = {Obstacle{CircleObstacle{p, 0.02}, "blocker"}};
    auto monitor = WorldCollisionMonitor::fromScene(scene);
    QVERIFY(monitor.ok());
    auto box2d = box2dPlant(scene);
    const SimulationRun result = run(scene, ControllerType::Feedforward, box2d.get(), &*monitor);
    QVERIFY2(result.outcome.status == RunStatus::Collision, result.outcome.message.c_str());
    QVERIFY(result.outcome.collision.has_value());
    QCOMPARE(result.outcome.collision->obstacle, std::string("blocker"));
    QVERIFY(result.outcome.collision->link >= 1 && result.outcome.collision->link <= 6);
    int marked = 0;
    for (int k = 0; k < result.trace.rows(); ++k) marked += result.trace.value(k, result.trace.collisionColumn()) == 1.0;
    QVERIFY(marked > 0);
    qInfo("collision: first at step %d, link %d, %d rows marked; box2d arm max posture error %.3g rad",
          result.outcome.step, result.outcome.collision->link, marked, result.summary.maxPostureError);
    // the rigid arm passes through the disc, the Box2D arm is held back by it
    auto monitorRigid = WorldCollisionMonitor::fromScene(scene);
    const SimulationRun rigid = run(scene, ControllerType::Feedforward, nullptr, &*monitorRigid);
    QVERIFY2(rigid.outcome.status == RunStatus::Collision, rigid.outcome.message.c_str());
    QVERIFY(result.summary.maxPostureError > 10 * rigid.summary.maxPostureError);
  }

  void paperSceneRunsAndFeedforwardBeatsPd() {
    // the controller at the Box2D step rate (see Box2dPlantOptions): 1 ms
    Scene scene = paperWithoutObstacles();
    scene.simulation.dt = 0.001;
    auto ffPlant = box2dPlant(scene);
    auto pdPlant = box2dPlant(scene);
    const SimulationRun ff = run(scene, ControllerType::Feedforward, ffPlant.get());
    const SimulationRun pd = run(scene, ControllerType::Pd, pdPlant.get());
    const SimulationRun ffRigid = run(scene, ControllerType::Feedforward, nullptr);
    const SimulationRun pdRigid = run(scene, ControllerType::Pd, nullptr);
    QVERIFY2(ff.outcome.status == RunStatus::Ok, ff.outcome.message.c_str());
    QVERIFY2(pd.outcome.status == RunStatus::Ok, pd.outcome.message.c_str());
    qInfo("paper scene at defaults: max posture error box2d ff %.3g, pd %.3g; rigid ff %.3g, pd %.3g rad; "
          "closed-loop ff |q_box2d - q_rigid| max %.3g rad; final joint gap %.3g m",
          ff.summary.maxPostureError, pd.summary.maxPostureError, ffRigid.summary.maxPostureError,
          pdRigid.summary.maxPostureError, maxJointDeviation(ff.trace, ffRigid.trace), ffPlant->maxJointGap());
    QVERIFY(ff.summary.maxPostureError < 0.5 * pd.summary.maxPostureError);
    // the fidelity claim (simulation.hpp, SimulationOptions::controlSubsteps): at 1 ms
    // feedforward stays within ≈ 2e-5 rad on the Box2D plant (measured 2.09e-5 rad)
    QVERIFY2(ff.summary.maxPostureError < kBox2dFeedforwardErrorAt1ms,
             qPrintable(QString::number(ff.summary.maxPostureError)));
    QVERIFY(ffPlant->maxJointGap() < kJointGapTolerance);
  }

  void runsAreDeterministic() {
    const Scene scene = Scene::paperDefaults();
    auto a = box2dPlant(scene);
    auto b = box2dPlant(scene);
    const SimulationRun first = run(scene, ControllerType::Feedforward, a.get());
    const SimulationRun second = run(scene, ControllerType::Feedforward, b.get());
    // the same plant object reset and run again
    const SimulationRun third = run(scene, ControllerType::Feedforward, a.get());
    // bit for bit, as the rigid plant's (test_simulation.cpp): QCOMPARE on doubles is fuzzy
    QCOMPARE(first.trace.rows(), second.trace.rows());
    QCOMPARE(first.trace.rows(), third.trace.rows());
    QCOMPARE(first.trace.columns(), second.trace.columns());
    const std::size_t rowBytes = sizeof(double) * first.trace.columns();
    for (int k = 0; k < first.trace.rows(); ++k) {
      QVERIFY2(std::memcmp(first.trace.row(k), second.trace.row(k), rowBytes) == 0, qPrintable(QString::number(k)));
      QVERIFY2(std::memcmp(first.trace.row(k), third.trace.row(k), rowBytes) == 0, qPrintable(QString::number(k)));
    }
  }

  void badOptionsAreRefused() {
    const Scene scene = Scene::paperDefaults();
    auto model = scene.plantArmModel();
    Box2dPlantOptions bad;
    bad.lengthScale = 0;
    QVERIFY(!Box2dPlant::create(*model, {}, {0, 0}, 0.02, bad).ok());
    bad = {};
    bad.substeps = 0;
    QVERIFY(!Box2dPlant::create(*model, {}, {0, 0}, 0.02, bad).ok());
    QVERIFY(!Box2dPlant::create(*model, {}, {0, 0}, -1.0, {}).ok());
    QVERIFY(!Box2dPlant::create(*model, {Obstacle{CircleObstacle{{0, 0}, 0.0}, ""}}, {0, 0}, 0.02, {}).ok());
    auto made = makeBox2dPlant(scene);
    QVERIFY(made.ok());
    QCOMPARE((*made)->name(), std::string_view("box2d"));
  }

  void coldStepAcceleration() {
    // one step from rest: Box2D's iterative joint solver against the exact q̈ = M⁻¹τ (ABA);
    // no warm start can help the first step. Measured max |Δq̈|/max|q̈|: 1.7e-5 with Box2D's
    // default 8 velocity iterations, 1.1e-7 with 30 or more.
    const Scene scene = paperWithoutObstacles();
    auto model = scene.plantArmModel();
    const int n = model->links();
    Eigen::VectorXd tau(n);
    for (int i = 0; i < n; ++i) tau[i] = 0.01 * (i % 2 ? -1.0 : 1.0) + 0.002 * i;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const double dt = 1e-4;
    RigidPlant exact(*model, IntegratorType::Euler, 1);
    exact.reset(zero, zero);
    exact.step(tau, dt);
    const Eigen::VectorXd qddExact = exact.qd() / dt;
    QVERIFY(qddExact.cwiseAbs().maxCoeff() > 1);
    for (int iterations : {8, 30, 100, 300}) {
      Box2dPlantOptions options;
      options.velocityIterations = iterations;
      auto plant = box2dPlant(scene, options);
      plant->reset(zero, zero);
      plant->step(tau, dt);
      const Eigen::VectorXd qdd = plant->qd() / dt;
      const double relativeError = (qdd - qddExact).cwiseAbs().maxCoeff() / qddExact.cwiseAbs().maxCoeff();
      qInfo("cold step, %3d velocity iterations: base joint q̈ %.4g (exact %.4g), max |Δq̈|/max|q̈| %.3g", iterations,
            qdd[0], qddExact[0], relativeError);
      // (a NaN fails both)
      QVERIFY2(relativeError < 1e-4, qPrintable(QString::number(relativeError)));
      if (iterations >= 30) QVERIFY2(relativeError < 1e-6, qPrintable(QString::number(relativeError)));
    }
  }

  void fidelityAgainstTheRigidPlant() {
    // Same torque history into both plants (the replay, open loop), then both plants closed
    // loop, for several settings; every number against a bound about 1.5× what was measured
    // (release build, in brackets):
    // - replay at 2 s: first order in the held step, ≈ 1.4e-4 rad at 1 ms, ≈ 7e-4 at 5 ms,
    //   ≈ 1e-4 when a 5 ms torque is held over Box2D substeps (1.3e-4 / 7.5e-5). Over the whole
    //   8 s the open-loop arms part (up to 3 rad): only finite there;
    // - joints together within kJointGapTolerance (at most 5.1e-5 m, 5 ms with 8 iterations);
    // - closed loop (the controller at kBox2dControlPeriod whatever dt, SimulationOptions::
    //   controlSubsteps): feedforward within kBox2dFeedforwardErrorAt1ms (1.9e-5 – 2.1e-5) when
    //   Box2D steps once a control step, within 1.5e-4 over substeps (7.5e-5, 9.7e-5); PD at
    //   0.13 rad; the closed-loop feedforward arm within 2.5e-4 rad of the rigid one at 1 ms
    //   (1.7e-4), 1.2e-3 at 5 ms (8.1e-4).
    struct Setting {
      const char* label;
      double controlDt;  ///< [s]
      int substeps;
      int velocityIterations;
      int positionIterations;
      double scale;
      double replayAt2s;   ///< bound on the replay's |Δq| at 2 s [rad]
      double feedforward;  ///< bound on the closed-loop feedforward max posture error [rad]
      double closedLoopDeviation;  ///< bound on the closed-loop |q_box2d − q_rigid| [rad]
    };
    const Setting settings[] = {
        {"5 ms, 1 step, vel 8, pos 3, s 10", 0.005, 1, 8, 3, 10, 1e-3, kBox2dFeedforwardErrorAt1ms, 1.2e-3},
        {"5 ms, 1 step, vel 30, pos 10, s 10", 0.005, 1, 30, 10, 10, 1e-3, kBox2dFeedforwardErrorAt1ms, 1.2e-3},
        {"5 ms, 1 step, vel 100, pos 10, s 10", 0.005, 1, 100, 10, 10, 1e-3, kBox2dFeedforwardErrorAt1ms, 1.2e-3},
        {"5 ms held over 5 x 1 ms, vel 30, s 10", 0.005, 5, 30, 10, 10, 2e-4, 1.5e-4, 1.2e-3},
        {"5 ms held over 10 x 0.5 ms, vel 30, s 10", 0.005, 10, 30, 10, 10, 2e-4, 1.5e-4, 1.2e-3},
        {"1 ms control, vel 8, pos 3, s 10", 0.001, 1, 8, 3, 10, 2e-4, kBox2dFeedforwardErrorAt1ms, 2.5e-4},
        {"1 ms control, vel 30, pos 10, s 10", 0.001, 1, 30, 10, 10, 2e-4, kBox2dFeedforwardErrorAt1ms, 2.5e-4},
        {"1 ms control, vel 30, pos 10, s 1", 0.001, 1, 30, 10, 1, 2e-4, kBox2dFeedforwardErrorAt1ms, 2.5e-4},
        {"5 ms, 1 step, vel 30, pos 10, s 1", 0.005, 1, 30, 10, 1, 1e-3, kBox2dFeedforwardErrorAt1ms, 1.2e-3},
    };
    // The rigid reference depends on dt only: one run per dt.
    std::map<double, SimulationRun> rigidRuns;
    for (const Setting& setting : settings) {
      Scene scene = paperWithoutObstacles();
      scene.simulation.dt = setting.controlDt;
      Box2dPlantOptions options;
      options.substeps = setting.substeps;
      options.velocityIterations = setting.velocityIterations;
      options.positionIterations = setting.positionIterations;
      options.lengthScale = setting.scale;
      auto rigid = rigidRuns.find(setting.controlDt);
      if (rigid == rigidRuns.end()) {
        rigid = rigidRuns.emplace(setting.controlDt, run(scene, ControllerType::Feedforward, nullptr)).first;
      }
      const SimulationRun& ffRigid = rigid->second;
      auto plant = box2dPlant(scene, options);
      const Replay open = replay(scene, ffRigid.trace, *plant, setting.controlDt);
      const SimulationRun ff = run(scene, ControllerType::Feedforward, plant.get());
      auto pdPlant = box2dPlant(scene, options);
      const SimulationRun pd = run(scene, ControllerType::Pd, pdPlant.get());
      const double closedLoopDeviation = maxJointDeviation(ff.trace, ffRigid.trace);
      qInfo("%-42s | replay |dq| 1 s %.2e, 2 s %.2e, max %.2e rad, gap %.1e m | closed loop: "
            "ff %s %.2e, pd %s %.2e rad, ff |q-q_rigid| %.2e",
            setting.label, open.deviationAt1s, open.deviationAt2s, open.maxDeviation, open.maxJointGap,
            std::string(toString(ff.outcome.status)).c_str(), ff.summary.maxPostureError,
            std::string(toString(pd.outcome.status)).c_str(), pd.summary.maxPostureError, closedLoopDeviation);
      const QByteArray label(setting.label);
      QVERIFY2(open.deviationAt1s > 0 && open.deviationAt1s < open.deviationAt2s, label);
      QVERIFY2(open.deviationAt2s < setting.replayAt2s, label);
      QVERIFY2(std::isfinite(open.maxDeviation), label);
      QVERIFY2(open.maxJointGap < kJointGapTolerance, label);
      QVERIFY2(ff.outcome.status == RunStatus::Ok, label);
      QVERIFY2(pd.outcome.status == RunStatus::Ok, label);
      QVERIFY2(ff.summary.maxPostureError < setting.feedforward, label);
      QVERIFY2(pd.summary.maxPostureError > 0.1 && pd.summary.maxPostureError < 0.15, label);
      QVERIFY2(closedLoopDeviation < setting.closedLoopDeviation, label);
    }
  }
};

QTEST_APPLESS_MAIN(TestBox2dPlant)
#include "test_box2d_plant.moc"
