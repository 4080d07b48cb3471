// SPDX-License-Identifier: GPL-3.0-or-later
// The URDF export parses in urdfdom with the scene's links, joints, masses and inertias.
#include <QtTest>

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <random>

#include <urdf_parser/urdf_parser.h>

#include "posturelab/io/urdf_export.hpp"
#include "support/dynamics_test_arms.hpp"

using namespace posturelab;

class TestUrdfExport : public QObject {
  Q_OBJECT
 private slots:
  void chainParsesWithTheScenesValues_data() {
    QTest::addColumn<int>("links");
    for (int n : {1, 2, 10, 80, 300}) QTest::addRow("n=%d", n) << n;
  }
  void chainParsesWithTheScenesValues() {
    QFETCH(int, links);
    std::mt19937 rng(static_cast<unsigned>(links));
    const ArmModel arm = testing::randomArm(links, 0.0, rng);
    const auto text = sceneToUrdf(testing::sceneWithArm(arm, Eigen::Vector2d(0.25, -0.5)));
    QVERIFY2(text, text ? "" : text.error().c_str());
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(*text);
    QVERIFY(model);
    QCOMPARE(static_cast<int>(model->links_.size()), links + 1);
    QCOMPARE(static_cast<int>(model->joints_.size()), links);
    QCOMPARE(model->getRoot()->name, std::string("base_link"));
    for (int i = 0; i < links; ++i) {
      const std::string id = std::to_string(i + 1);
      const urdf::LinkConstSharedPtr link = model->getLink("link_" + id);
      QVERIFY(link && link->inertial);
      // 17 significant digits: urdfdom reads back the scene's doubles exactly.
      QCOMPARE(link->inertial->mass, arm.masses()[i]);
      QCOMPARE(link->inertial->izz, arm.inertias()[i]);
      QCOMPARE(link->inertial->ixx, arm.inertias()[i]);
      QCOMPARE_EQ(link->inertial->ixy, 0.0);
      QCOMPARE(link->inertial->origin.position.x, arm.comOffsets()[i]);
      const urdf::JointConstSharedPtr joint = model->getJoint("joint_" + id);
      QVERIFY(joint);
      QCOMPARE(joint->type, static_cast<int>(urdf::Joint::REVOLUTE));
      QCOMPARE(joint->axis.z, 1.0);
      QCOMPARE_EQ(joint->axis.x, 0.0);
      QCOMPARE(joint->parent_link_name, i == 0 ? std::string("base_link") : "link_" + std::to_string(i));
      QCOMPARE(joint->child_link_name, "link_" + id);
      const auto& origin = joint->parent_to_joint_origin_transform.position;
      QCOMPARE(origin.x, i == 0 ? 0.25 : arm.lengths()[i - 1]);
      QCOMPARE(origin.y, i == 0 ? -0.5 : 0.0);
      QVERIFY(joint->dynamics);
      QCOMPARE(joint->dynamics->damping, arm.frictions()[i]);
      QVERIFY(joint->limits);
      QCOMPARE(joint->limits->upper, M_PI);
    }
  }

  void nameIsEscapedAndTheDocumentStillParses() {
    Scene scene = Scene::paperDefaults();
    scene.name = "arm <1> & \"two\" -- x";
    const auto text = sceneToUrdf(scene);
    QVERIFY(text);
    const auto model = urdf::parseURDF(*text);
    QVERIFY(model);
    QCOMPARE(model->getName(), scene.name);
  }

  void invalidScenesAreRefused() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links[2].mass = -1.0;
    const auto text = sceneToUrdf(scene);
    QVERIFY(!text);
    QVERIFY2(text.error().find("mass") != std::string::npos, text.error().c_str());
  }

  void urdfdomsOwnCheckerAcceptsTheExport_data() {
    QTest::addColumn<int>("links");
    for (int n : {1, 10, 97, 1000}) QTest::addRow("n=%d", n) << n;
  }
  void urdfdomsOwnCheckerAcceptsTheExport() {
    // check_urdf (liburdfdom-tools, packaging/install-deps.sh): the program a ROS user runs.
    QFETCH(int, links);
    const QString checker = QStandardPaths::findExecutable(QStringLiteral("check_urdf"));
    if (checker.isEmpty()) QFAIL("check_urdf is not installed (packaging/install-deps.sh installs liburdfdom-tools)");
    std::mt19937 rng(static_cast<unsigned>(links) + 7U);
    const auto text = sceneToUrdf(testing::sceneWithArm(testing::randomArm(links, 0.0, rng), Eigen::Vector2d(0.0, 0.0)));
    QVERIFY2(text, text ? "" : text.error().c_str());
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("arm.urdf"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(text->data(), static_cast<qint64>(text->size()));
    file.close();
    QProcess check;
    check.start(checker, {path});
    QVERIFY(check.waitForFinished(300000));  // a hang guard, not a timing limit
    const QString out = QString::fromUtf8(check.readAllStandardOutput());
    QCOMPARE(check.exitCode(), 0);
    QVERIFY2(out.contains(QStringLiteral("Successfully Parsed XML")), qPrintable(out.left(400)));
    QVERIFY2(out.contains(QStringLiteral("link_%1").arg(links)), qPrintable(out.left(400)));
  }
};

QTEST_APPLESS_MAIN(TestUrdfExport)
#include "test_urdf_export.moc"
