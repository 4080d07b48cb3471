// SPDX-License-Identifier: GPL-3.0-or-later
// The model's places of faults named as the scene file's JSON pointers: every field, a link's
// quantities per link or as the count form's keys (as the file writes the arm), and the
// messages of validateSceneFile and applySceneEdit in the file's form.
#include <QtTest>

#include <string>

#include "posturelab/io/scene_validation.hpp"

using namespace posturelab;

namespace {

ModelPath path(SceneField field, std::optional<std::size_t> index = std::nullopt,
               std::optional<std::size_t> vertex = std::nullopt, std::optional<int> axis = std::nullopt) {
  return ModelPath{field, index, vertex, axis};
}

QString pointer(const ModelPath& where, const SceneArm& arm, LinksForm form = LinksForm::Uniform) {
  return QString::fromStdString(jsonPointer(where, arm, form));
}

QString message(const Result<std::monostate>& valid) {
  return valid ? QString("(valid)") : QString::fromStdString(valid.error());
}

}  // namespace

class TestSceneValidation : public QObject {
  Q_OBJECT

 private slots:
  void everyFieldHasItsPointer() {
    const SceneArm arm = Scene::paperDefaults().arm;
    QCOMPARE(pointer(path(SceneField::LinkCount), arm), QString("/arm/links"));
    QCOMPARE(pointer(path(SceneField::Arm), arm), QString("/arm"));
    QCOMPARE(pointer(path(SceneField::Gravity), arm), QString("/arm/gravity"));
    QCOMPARE(pointer(path(SceneField::Base, {}, {}, 1), arm), QString("/arm/base/1"));
    QCOMPARE(pointer(path(SceneField::Width), arm), QString("/arm/width"));
    QCOMPARE(pointer(path(SceneField::Waypoints), arm), QString("/path/waypoints"));
    QCOMPARE(pointer(path(SceneField::Waypoint, 2), arm), QString("/path/waypoints/2"));
    QCOMPARE(pointer(path(SceneField::Waypoint, 2, {}, 0), arm), QString("/path/waypoints/2/0"));
    QCOMPARE(pointer(path(SceneField::Duration), arm), QString("/timing/duration"));
    QCOMPARE(pointer(path(SceneField::AccelFraction), arm), QString("/timing/accel_fraction"));
    QCOMPARE(pointer(path(SceneField::Kp), arm), QString("/controller/kp"));
    QCOMPARE(pointer(path(SceneField::Kv, 7), arm), QString("/controller/kv/7"));
    QCOMPARE(pointer(path(SceneField::TimeStep), arm), QString("/simulation/dt"));
    QCOMPARE(pointer(path(SceneField::Substeps), arm), QString("/simulation/substeps"));
    QCOMPARE(pointer(path(SceneField::MassScale), arm), QString("/plant_model/mass_scale"));
    QCOMPARE(pointer(path(SceneField::TipPayload), arm), QString("/plant_model/tip_payload"));
    QCOMPARE(pointer(path(SceneField::PlantArm), arm), QString("/plant_model"));
    QCOMPARE(pointer(path(SceneField::Obstacles), arm), QString("/obstacles"));
    QCOMPARE(pointer(path(SceneField::ObstacleCenter, 1, {}, 0), arm), QString("/obstacles/1/center/0"));
    QCOMPARE(pointer(path(SceneField::ObstacleRadius, 1), arm), QString("/obstacles/1/radius"));
    QCOMPARE(pointer(path(SceneField::ObstacleSize, 0, {}, 1), arm), QString("/obstacles/0/size/1"));
    QCOMPARE(pointer(path(SceneField::ObstacleAngle, 3), arm), QString("/obstacles/3/angle"));
    QCOMPARE(pointer(path(SceneField::ObstaclePoints, 2), arm), QString("/obstacles/2/points"));
    QCOMPARE(pointer(path(SceneField::ObstaclePoints, 2, 4), arm), QString("/obstacles/2/points/4"));
    QCOMPARE(pointer(path(SceneField::ObstaclePoints, 2, 4, 1), arm), QString("/obstacles/2/points/4/1"));
  }

  void linkQuantitiesFollowHowTheFileWritesTheLinks() {
    SceneArm arm = Scene::paperDefaults().arm;
    // Equal links in the count form: the count form's keys.
    QCOMPARE(pointer(path(SceneField::LinkMass, 0), arm), QString("/arm/link_mass"));
    QCOMPARE(pointer(path(SceneField::LinkLength, 0), arm), QString("/arm/link_length"));
    QCOMPARE(pointer(path(SceneField::LinkInertia, 0), arm), QString("/arm/inertia"));
    QCOMPARE(pointer(path(SceneField::LinkFriction, 0), arm), QString("/arm/friction"));
    QCOMPARE(pointer(path(SceneField::ArmLength), arm), QString("/arm/link_length"));
    // The same links in a per-link file: each link's object.
    QCOMPARE(pointer(path(SceneField::LinkMass, 3), arm, LinksForm::PerLink), QString("/arm/links/3/mass"));
    QCOMPARE(pointer(path(SceneField::LinkLength, 3), arm, LinksForm::PerLink), QString("/arm/links/3/length"));
    QCOMPARE(pointer(path(SceneField::ArmLength), arm, LinksForm::PerLink), QString("/arm/links"));
    // Links that differ are written per link whatever the form said.
    arm.definition.links[5].mass = 0.4;
    QCOMPARE(pointer(path(SceneField::LinkMass, 5), arm), QString("/arm/links/5/mass"));
    QCOMPARE(pointer(path(SceneField::LinkComOffset, 5), arm), QString("/arm/links/5/com_offset"));
  }

  void messagesNameThePointerAndTheReason() {
    Scene scene = Scene::paperDefaults();
    scene.obstacles[1].shape = CircleObstacle{Eigen::Vector2d(0.5, 0.5), -0.1};
    QCOMPARE(message(validateSceneFile(scene)), QString("/obstacles/1/radius: must be a finite number > 0 (got -0.1)"));
    scene = Scene::paperDefaults();
    for (auto& link : scene.arm.definition.links) link.mass = 0.0;
    QCOMPARE(message(validateSceneFile(scene)), QString("/arm/link_mass: must be a finite number > 0 (got 0)"));
    QCOMPARE(message(validateSceneFile(scene, SceneFileForm{LinksForm::PerLink, false})),
             QString("/arm/links/0/mass: must be a finite number > 0 (got 0)"));
    QCOMPARE(message(validateSceneFile(Scene::paperDefaults())), QString("(valid)"));
  }

  void editsAreRefusedInTheFilesForm() {
    const SceneFile perLink(Scene::paperDefaults(), SceneFileForm{LinksForm::PerLink, false});
    const auto heavy = applySceneEdit(perLink, edit::SetLinkMass{-1.0});
    QCOMPARE(QString::fromStdString(heavy.ok() ? "(applied)" : heavy.error()),
             QString("/arm/links/0/mass: must be a finite number > 0 (got -1)"));
    const auto counted = applySceneEdit(SceneFile(Scene::paperDefaults()), edit::SetLinkMass{-1.0});
    QCOMPARE(QString::fromStdString(counted.ok() ? "(applied)" : counted.error()),
             QString("/arm/link_mass: must be a finite number > 0 (got -1)"));
    const auto none = applySceneEdit(perLink, edit::SetLinkCount{0});
    QCOMPARE(QString::fromStdString(none.ok() ? "(applied)" : none.error()),
             QString("/arm/links: the number of links must be between 1 and 100000 (got 0)"));
    const auto done = applySceneEdit(perLink, edit::SetDuration{4.0});
    QVERIFY(done.ok());
    QCOMPARE(done->timing.duration, 4.0);
  }
};

QTEST_APPLESS_MAIN(TestSceneValidation)
#include "test_scene_validation.moc"
