// SPDX-License-Identifier: GPL-3.0-or-later
// The MJCF export loads in MuJoCo, and MuJoCo's inverse dynamics on it is PostureLab's RNEA.
#include <QtTest>

#include <cstring>
#include <memory>
#include <random>
#include <string>

#include <mujoco/mujoco.h>

#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "posturelab/io/mjcf_export.hpp"
#include "posturelab/io/scene_json.hpp"
#include "support/dynamics_test_arms.hpp"

using namespace posturelab;

namespace {

/// mj_inverse against inverseDynamics, relative to ‖reference‖∞ (the brief's bound).
constexpr double kRelativeTolerance = 1e-12;
constexpr int kStatesPerArm = 50;

/// An mjModel with its mjData, loaded from XML text through a virtual file system.
struct Loaded {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::string error;
  Loaded() = default;
  Loaded(const Loaded&) = delete;
  Loaded& operator=(const Loaded&) = delete;
  ~Loaded() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

std::unique_ptr<Loaded> load(const std::string& xml) {
  auto loaded = std::make_unique<Loaded>();
  auto vfs = std::make_unique<mjVFS>();  // ≈ 2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "posturelab-export.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    loaded->error = "cannot create the virtual file";
    return loaded;
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  loaded->model = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!loaded->model) loaded->error = error;
  else loaded->data = mj_makeData(loaded->model);
  return loaded;
}

/// A scene whose arm is `arm` link by link (per-link lengths, masses, centres, inertias, friction).
Scene sceneWithArm(const ArmModel& arm, bool obstacles) {
  Scene scene = testing::sceneWithArm(arm, Eigen::Vector2d(0.1, -0.2));
  if (!obstacles) {
    scene.obstacles.clear();
  }
  return scene;
}

double worstInverseError(const Scene& scene, const ArmModel& arm, std::mt19937& rng) {
  const auto xml = sceneToMjcf(scene);
  if (!xml) throw std::runtime_error(xml.error());
  auto loaded = load(*xml);
  if (!loaded->model) throw std::runtime_error("MuJoCo refused the export: " + loaded->error);
  const int n = arm.links();
  if (loaded->model->nv != n) throw std::runtime_error("the export has the wrong number of joints");
  loaded->model->opt.disableflags |= mjDSBL_CONTACT;  // random states may overlap obstacles
  DynamicsWorkspace ws(arm);
  Eigen::VectorXd tau(n);
  double worst = 0.0;
  for (int k = 0; k < kStatesPerArm; ++k) {
    const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng);
    const Eigen::VectorXd qd = testing::randomVector(n, 2.0, rng);
    const Eigen::VectorXd qdd = testing::randomVector(n, 5.0, rng);
    mjData* d = loaded->data;
    std::memcpy(d->qpos, q.data(), sizeof(double) * n);
    std::memcpy(d->qvel, qd.data(), sizeof(double) * n);
    std::memcpy(d->qacc, qdd.data(), sizeof(double) * n);
    mj_inverse(loaded->model, d);
    const Eigen::VectorXd reference = Eigen::Map<const Eigen::VectorXd>(d->qfrc_inverse, n);
    inverseDynamics(arm, ws, q, qd, qdd, tau);
    worst = std::max(worst, testing::relativeError(tau, reference));
  }
  return worst;
}

}  // namespace

/// The paper scene with `n` of its links (each as the paper's first).
Scene withLinks(int n) {
  Scene scene = Scene::paperDefaults();
  scene.arm.definition.links.resize(static_cast<std::size_t>(n), scene.arm.definition.links.front());
  return scene;
}

class TestMjcfExport : public QObject {
  Q_OBJECT
 private slots:
  void paperSceneLoadsWithItsObstacles() {
    const Scene scene = Scene::paperDefaults();
    const auto xml = sceneToMjcf(scene);
    QVERIFY2(xml, xml ? "" : xml.error().c_str());
    auto loaded = load(*xml);
    QVERIFY2(loaded->model, loaded->error.c_str());
    const mjModel* m = loaded->model;
    QCOMPARE(m->nv, 10);
    QCOMPARE(m->nbody, 11);
    QCOMPARE(m->nu, 10);
    QCOMPARE(m->opt.timestep, 0.005);
    QCOMPARE(m->opt.gravity[1], -0.0);
    // Every obstacle is a static geom of the world body (polygon parts may add more).
    int worldGeoms = 0;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == 0) ++worldGeoms;
    QVERIFY(worldGeoms >= static_cast<int>(scene.obstacles.size()));
    QCOMPARE(m->ngeom - worldGeoms, 10);  // one capsule per link
    // Link masses and inertias as the scene gives them (uniform beam m·L²/12).
    for (int i = 1; i <= 10; ++i) {
      QCOMPARE(m->body_mass[i], 0.3);
      QVERIFY(std::abs(m->body_inertia[3 * i + 2] - 0.3 * 0.08 * 0.08 / 12.0) < 1e-17);
      QVERIFY(std::abs(m->body_ipos[3 * i] - 0.04) < 1e-17);
    }
  }

  void inverseDynamicsEqualsRnea_data() {
    QTest::addColumn<int>("links");
    QTest::addColumn<double>("gravity");
    for (int n : {1, 2, 3, 10, 30, 80})
      for (double g : {0.0, 9.81}) QTest::addRow("n=%d g=%g", n, g) << n << g;
  }
  void inverseDynamicsEqualsRnea() {
    QFETCH(int, links);
    QFETCH(double, gravity);
    std::mt19937 rng(static_cast<unsigned>(links * 31 + static_cast<int>(gravity)));
    const ArmModel arm = testing::randomArm(links, gravity, rng);
    const double worst = worstInverseError(sceneWithArm(arm, links <= 10), arm, rng);
    qInfo("n = %d, g = %g: worst relative difference %.3e", links, gravity, worst);
    QVERIFY2(worst <= kRelativeTolerance, qPrintable(QString::number(worst)));
  }

  void gravityDampingAndIntegratorFollowTheScene() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.gravity = 9.81;
    for (auto& link : scene.arm.definition.links) link.friction = 0.01;
    scene.simulation.integrator = IntegratorType::Rk4;
    scene.simulation.dt = 0.002;
    auto loaded = load(*sceneToMjcf(scene));
    QVERIFY2(loaded->model, loaded->error.c_str());
    QCOMPARE(loaded->model->opt.gravity[1], -9.81);
    QCOMPARE(loaded->model->opt.integrator, static_cast<int>(mjINT_RK4));
    QCOMPARE(loaded->model->opt.timestep, 0.002);
    for (int i = 0; i < 10; ++i) QCOMPARE(loaded->model->dof_damping[i], 0.01);
  }

  void namesAreEscaped() {
    Scene scene = Scene::paperDefaults();
    scene.name = "a <b> & \"c\" -- d-";
    scene.obstacles.front().name = "x -- y";
    const auto xml = sceneToMjcf(scene);
    QVERIFY(xml);
    auto loaded = load(*xml);
    QVERIFY2(loaded->model, loaded->error.c_str());
  }

  void concavePolygonsAreSplitIntoConvexMeshes() {
    Scene scene = Scene::paperDefaults();
    PolygonObstacle ell;
    ell.points = {{0.6, 0.1}, {0.8, 0.1}, {0.8, 0.3}, {0.7, 0.3}, {0.7, 0.2}, {0.6, 0.2}};
    scene.obstacles.push_back({ell, "ell"});
    const auto xml = sceneToMjcf(scene);
    QVERIFY(xml);
    auto loaded = load(*xml);
    QVERIFY2(loaded->model, loaded->error.c_str());
    QVERIFY(loaded->model->nmesh >= 3);  // the triangle of paper.json and ≥ 2 parts of the L
  }

  void everyArmSizeLoadsOrIsRefusedUpFront() {
    // Every size MuJoCo can read loads there, with the right number of bodies; the next size
    // (and the largest the scene limits allow) is refused by export, naming the key and why.
    for (int n = 1; n <= kMaxMjcfLinks; ++n) {
      const Scene scene = withLinks(n);
      const auto xml = sceneToMjcf(scene);
      QVERIFY2(xml, xml ? "" : xml.error().c_str());
      auto loaded = load(*xml);
      QVERIFY2(loaded->model, (std::to_string(n) + " links: " + loaded->error).c_str());
      QCOMPARE(loaded->model->nbody, n + 1);
    }
    for (int n : {kMaxMjcfLinks + 1, 200}) {
      const Scene scene = withLinks(n);
      const auto xml = sceneToMjcf(scene);
      QVERIFY(!xml);
      QVERIFY2(xml.error().find("/arm/links") != std::string::npos &&
                   xml.error().find("MuJoCo's XML loader") != std::string::npos,
               xml.error().c_str());
    }
    // The limit is MuJoCo's own: one more nesting level than allowed does not load there.
    std::string xml = *sceneToMjcf(withLinks(kMaxMjcfLinks));
    const auto body = xml.find("<body name=\"link_1\"");
    QVERIFY(body != std::string::npos);
    xml.insert(body, "<body name=\"extra\">");
    const auto closing = xml.rfind("</worldbody>");
    xml.insert(closing, "</body>");
    QVERIFY(!load(xml)->model);
  }

  void invalidScenesAreRefused() {
    Scene scene = Scene::paperDefaults();
    scene.simulation.dt = -1.0;
    const auto xml = sceneToMjcf(scene);
    QVERIFY(!xml);
    QVERIFY2(xml.error().find("/simulation/dt") != std::string::npos, xml.error().c_str());
  }
};

QTEST_APPLESS_MAIN(TestMjcfExport)
#include "test_mjcf_export.moc"
