// SPDX-License-Identifier: GPL-3.0-or-later
// Contacts in a run: the blocked-arm cases of issue 13 on both plants (the Box2D solver holds
// the arm off the obstacle, so only its own contacts can report it), the contact columns and
// summary, the normal force against a static torque balance, and a contact-free run.
#include <QtTest/QtTest>

#include <cmath>

#include "posturelab/io/run_summary_json.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/io/trace_csv.hpp"
#include "posturelab/run/scene_plant.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/box2d_plant.hpp"
#include "posturelab/world/world_collision_monitor.hpp"
#include "support/scene_files.hpp"

using namespace posturelab;

static QString statusName(RunStatus status) { return QString::fromUtf8(toString(status).data()); }

namespace {

Scene paperScene() { return testing::sceneFile("paper.json"); }

/// The run as the CLI does it: the scene's obstacles as the overlap monitor, the chosen plant.
SimulationRun runOn(const Scene& scene, PlantType plant, ControllerType controller = ControllerType::Feedforward) {
  SimulationOptions options;
  options.plantType = plant;
  options.makePlant = makeScenePlant;
  std::optional<WorldCollisionMonitor> monitor;
  if (!scene.obstacles.empty()) {
    auto made = WorldCollisionMonitor::fromScene(scene);
    if (!made) qFatal("%s", made.error().c_str());
    monitor.emplace(std::move(*made));
    options.collisions = &*monitor;
  }
  auto result = simulate(scene, controller, options);
  if (!result) qFatal("simulate: %s", result.error().c_str());
  return std::move(result.value());
}

/// The paper scene with its wall moved to x = 0.427 m: the arm runs into it near the end.
Scene paperWithWallAt0427() {
  Scene scene = paperScene();
  for (Obstacle& obstacle : scene.obstacles)
    if (obstacle.name == "wall") std::get<BoxObstacle>(obstacle.shape).center.x() = 0.427;
  return scene;
}

/// The paper scene with one box across the path, centre (0.65, 0.2), 0.5 × 0.04.
Scene paperWithBoxAcrossThePath() {
  Scene scene = paperScene();
  scene.obstacles = {Obstacle{BoxObstacle{{0.65, 0.2}, {0.5, 0.04}, 0.0}, "bar"}};
  return scene;
}

int rowsInContact(const Trace& trace) {
  int rows = 0;
  for (int k = 0; k < trace.rows(); ++k) rows += trace.value(k, trace.collisionColumn()) == 1.0;
  return rows;
}

}  // namespace

class TestSimulationContacts : public QObject {
  Q_OBJECT

 private slots:
  void blockedArmIsACollisionOnBothPlants_data() {
    QTest::addColumn<int>("scene");
    QTest::addColumn<int>("plant");
    QTest::newRow("paper, wall at x = 0.427, box2d") << 0 << int(PlantType::Box2d);
    QTest::newRow("paper, wall at x = 0.427, rigid") << 0 << int(PlantType::Rigid);
    QTest::newRow("box across the path, box2d") << 1 << int(PlantType::Box2d);
    QTest::newRow("box across the path, rigid") << 1 << int(PlantType::Rigid);
  }

  void blockedArmIsACollisionOnBothPlants() {
    QFETCH(int, scene);
    QFETCH(int, plant);
    const Scene s = scene == 0 ? paperWithWallAt0427() : paperWithBoxAcrossThePath();
    const std::string obstacle = scene == 0 ? "wall" : "bar";
    const SimulationRun run = runOn(s, static_cast<PlantType>(plant));
    qInfo("%s: status %s, max tip error %.3g m, max contact force %.3g N, %.3g s in contact; %s",
          std::string(toString(run.plant)).c_str(), std::string(toString(run.outcome.status)).c_str(), run.summary.maxTipError,
          run.summary.maxContactForce, run.summary.contactTime, run.outcome.message.c_str());
    QCOMPARE(statusName(run.outcome.status), statusName(RunStatus::Collision));
    QCOMPARE(run.steps, controlSteps(s));  // a collision is a result: the run goes on
    QVERIFY(run.outcome.collision.has_value());
    QCOMPARE(run.outcome.collision->obstacle, obstacle);
    // The message names the link, the obstacle and the time.
    const QString message = QString::fromStdString(run.outcome.message);
    QVERIFY2(message.contains(QStringLiteral("link %1 ").arg(run.outcome.collision->link)), qPrintable(message));
    QVERIFY2(message.contains(QString::fromStdString(obstacle)), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("t = ")), qPrintable(message));
    QVERIFY(run.outcome.time > 0.0);
    const int rows = rowsInContact(run.trace);
    QVERIFY(rows > 0);
    QCOMPARE(run.summary.contactTime, rows * s.simulation.dt);
    QCOMPARE(run.contacts.rows(), run.trace.rows());
    // Every marked row names links in contact and has its contact points; unmarked rows none.
    for (int k = 0; k < run.trace.rows(); ++k) {
      const bool marked = run.trace.value(k, run.trace.collisionColumn()) == 1.0;
      QCOMPARE(run.trace.value(k, run.trace.contactLinksColumn()) >= 1.0, marked);
      QCOMPARE(!run.contacts.row(k).empty(), marked);
      QCOMPARE(run.trace.value(k, run.trace.contactForceColumn()), totalNormalForce(run.contacts.row(k)));
    }
    if (static_cast<PlantType>(plant) == PlantType::Box2d) {
      // The solver held the arm: real normal forces, pointing away from the obstacle.
      QVERIFY(run.summary.maxContactForce > 0.0);
      QVERIFY2(message.contains(QStringLiteral("normal force")), qPrintable(message));
      for (const ContactPoint& c : run.contacts.points()) {
        QVERIFY(c.normalForce > 0.0);
        QVERIFY(std::abs(c.normal.norm() - 1.0) < 1e-5);
      }
    } else {
      // The rigid arm passes through: overlaps, no force.
      QCOMPARE_EQ(run.summary.maxContactForce, 0.0);
    }
  }

  void contactFreeRunReportsNone_data() {
    QTest::addColumn<int>("plant");
    QTest::newRow("rigid") << int(PlantType::Rigid);
    QTest::newRow("box2d") << int(PlantType::Box2d);
  }

  void contactFreeRunReportsNone() {
    // The paper scene at 1 ms (so that the Box2D arm tracks), its obstacles clear of the arm.
    QFETCH(int, plant);
    Scene scene = paperScene();
    scene.simulation.dt = 0.001;
    const SimulationRun run = runOn(scene, static_cast<PlantType>(plant));
    QCOMPARE(statusName(run.outcome.status), statusName(RunStatus::Ok));
    QVERIFY(!run.outcome.collision.has_value());
    QCOMPARE(rowsInContact(run.trace), 0);
    QCOMPARE_EQ(run.summary.maxContactForce, 0.0);
    QCOMPARE_EQ(run.summary.contactTime, 0.0);
    QVERIFY(run.contacts.points().empty());
    for (int k = 0; k < run.trace.rows(); ++k) QCOMPARE_EQ(run.trace.value(k, run.trace.contactLinksColumn()), 0.0);
  }

  void normalForceHoldsTheStaticTorque() {
    // One link of 8 cm (width 2 cm) pushed by τ = 0.01 N·m against a disc: once at rest, the
    // obstacle's normal force balances the torque about the base, τ = |p × F| (p the contact
    // point from the base): the Box2D impulses come back in newtons whatever the length scale.
    for (double scale : {1.0, 10.0}) {
      Scene scene = paperScene();
      scene.obstacles.clear();
      scene.arm.definition.links.resize(1);
      scene.arm.width = 0.02;
      const double d = 0.06;
      scene.obstacles = {Obstacle{CircleObstacle{{d * std::cos(0.8), d * std::sin(0.8)}, 0.01}, "post"}};
      auto model = scene.plantArmModel();
      Box2dPlantOptions options;
      options.lengthScale = scale;
      auto plant = Box2dPlant::create(*model, scene.obstacles, scene.arm.base, 0.02, options);
      QVERIFY(plant.ok());
      Box2dPlant& box2d = **plant;
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
      box2d.reset(zero, zero);
      const double tau = 0.01;
      for (int k = 0; k < 3000; ++k) box2d.step(Eigen::VectorXd::Constant(1, tau), 0.001);
      const auto contacts = box2d.contacts();
      QVERIFY(!contacts.empty());
      double moment = 0.0;  // Σ (p × F)_z
      for (const ContactPoint& c : contacts) {
        QCOMPARE(c.link, 0);
        QCOMPARE(c.obstacle, 0);
        const Eigen::Vector2d force = c.normalForce * c.normal;
        moment += c.point.x() * force.y() - c.point.y() * force.x();
      }
      qInfo("scale %g: %zu points, total normal force %.5g N, moment %.5g N·m against τ = %g N·m", scale,
            contacts.size(), totalNormalForce(contacts), moment, tau);
      // The obstacle pushes back (clockwise) as hard as the motor pushes. At the plant's scale
      // 10 to 2 % (float solver, contact slop 0.5 mm); unscaled, Box2D's 5 mm slop and 1 cm
      // polygon skin are large against an 8 cm link and its contact point is off by more.
      QVERIFY(std::abs(moment + tau) < (scale == 1.0 ? 0.1 : 0.02) * tau);
      QCOMPARE(static_cast<int>(box2d.reportsContacts()), 1);
    }
  }

  void traceCsvKeepsItsColumnsAndAddsTheContactOnes() {
    const SimulationRun run = runOn(paperWithBoxAcrossThePath(), PlantType::Box2d);
    const std::string csv = traceToCsv(run.trace);
    const std::string header = csv.substr(0, csv.find('\n'));
    const std::string tail = ",tau_10,collision,contact_force,contact_links";
    QVERIFY(header.size() > tail.size() && header.compare(header.size() - tail.size(), tail.size(), tail) == 0);
    QCOMPARE(run.trace.columns(), 16 + 7 * 10 + 3);
    QCOMPARE(run.trace.collisionColumn(), 16 + 7 * 10);
    const std::string summary = runSummaryToJson("scene.json", "box", {&run});
    QVERIFY(summary.find("\"max_contact_force\"") != std::string::npos);
    QVERIFY(summary.find("\"contact_time\"") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestSimulationContacts)
#include "test_simulation_contacts.moc"
