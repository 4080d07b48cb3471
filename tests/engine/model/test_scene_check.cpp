// SPDX-License-Identifier: GPL-3.0-or-later
// checkScene reports the place of a fault as a typed model path (field and indices, no file
// words) with its reason; validateScene writes the place in the model's words; scene edits are
// checked before they size anything and merge only with edits of the same setting.
#include <QtTest>

#include <string>

#include "posturelab/model/scene.hpp"
#include "posturelab/model/scene_check.hpp"
#include "posturelab/model/scene_edit.hpp"

using namespace posturelab;

namespace {

ModelPath path(SceneField field, std::optional<std::size_t> index = std::nullopt,
               std::optional<std::size_t> vertex = std::nullopt, std::optional<int> axis = std::nullopt) {
  return ModelPath{field, index, vertex, axis};
}

/// The place checkScene reports for `scene`, in the model's words, or "(valid)".
QString placeOf(const Scene& scene) {
  const auto fault = checkScene(scene);
  return fault ? QString::fromStdString(describePath(fault->where)) : QString("(valid)");
}

}  // namespace

class TestSceneCheck : public QObject {
  Q_OBJECT

 private slots:
  void theDefaultSceneIsValid() { QVERIFY(!checkScene(Scene::paperDefaults()).has_value()); }

  void faultsNameFieldAndIndices() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links[3].mass = 0.0;
    const auto mass = checkScene(scene);
    QVERIFY(mass.has_value());
    QVERIFY(mass->where == path(SceneField::LinkMass, 3));
    QCOMPARE(QString::fromStdString(mass->reason), QString("must be a finite number > 0 (got 0)"));

    scene = Scene::paperDefaults();
    scene.path.waypoints[2][2] = 2e3;
    const auto waypoint = checkScene(scene);
    QVERIFY(waypoint.has_value());
    QVERIFY(waypoint->where == path(SceneField::Waypoint, 2, std::nullopt, 2));
    QCOMPARE(QString::fromStdString(waypoint->reason), QString("must be between -1000 and 1000 rad (got 2000)"));

    scene = Scene::paperDefaults();
    std::get<PolygonObstacle>(scene.obstacles[2].shape).points[1].y() = -2e4;
    const auto vertex = checkScene(scene);
    QVERIFY(vertex.has_value());
    QVERIFY(vertex->where == path(SceneField::ObstaclePoints, 2, 1, 1));

    scene = Scene::paperDefaults();
    scene.controller.kv = std::vector<double>(10, 0.02);
    std::get<std::vector<double>>(scene.controller.kv)[6] = -1.0;
    const auto gain = checkScene(scene);
    QVERIFY(gain.has_value());
    QVERIFY(gain->where == path(SceneField::Kv, 6));
  }

  void theFirstBadLinkIsReportedWhateverTheLinksAreLike() {
    // All links equal: link 1 is the first that fails.
    Scene scene = Scene::paperDefaults();
    for (auto& link : scene.arm.definition.links) link.length = 2e4;
    QVERIFY(checkScene(scene)->where == path(SceneField::LinkLength, 0));
    // All links fine but too many of them too long: the arm as a whole.
    scene = Scene::paperDefaults();
    for (auto& link : scene.arm.definition.links) link.length = 1.5e3;
    QVERIFY(checkScene(scene)->where == path(SceneField::ArmLength));
  }

  void theModelsWordsNameThePlace() {
    QCOMPARE(QString::fromStdString(describePath(path(SceneField::LinkMass, 3))), QString("link 4 mass"));
    QCOMPARE(QString::fromStdString(describePath(path(SceneField::Waypoint, 0, std::nullopt, 2))),
             QString("waypoint 1 alpha0"));
    QCOMPARE(QString::fromStdString(describePath(path(SceneField::ObstacleCenter, 1, std::nullopt, 1))),
             QString("obstacle 2 centre y"));
    QCOMPARE(QString::fromStdString(describePath(path(SceneField::ObstaclePoints, 2, 0, 0))),
             QString("obstacle 3 point 1 x"));
    QCOMPARE(QString::fromStdString(describePath(path(SceneField::Kp))), QString("kp"));
    Scene scene = Scene::paperDefaults();
    scene.simulation.substeps = 0;
    QCOMPARE(placeOf(scene), QString("substeps"));
    QCOMPARE(QString::fromStdString(validateScene(scene).error()), QString("substeps: must be between 1 and 10000 (got 0)"));
  }

  void editsAreCheckedBeforeTheySizeAnything() {
    const Scene scene = Scene::paperDefaults();
    const auto tooMany = checkSceneEdit(scene, edit::SetLinkCount{kMaxSceneLinks + 1});
    QVERIFY(tooMany.has_value());
    QVERIFY(tooMany->where == path(SceneField::LinkCount));
    QVERIFY(!checkSceneEdit(scene, edit::SetLinkCount{12}).has_value());
    const Scene longer = withSceneEdit(scene, edit::SetLinkCount{12});
    QCOMPARE(longer.links(), 12);
    QVERIFY(longer.arm.definition.links[11] == scene.arm.definition.links[0]);
    Scene none = scene;
    none.arm.definition.links.clear();
    QCOMPARE(QString::fromStdString(checkSceneEdit(none, edit::SetLinkCount{3})->reason),
             QString("the scene has no link to copy"));
  }

  void onlyEditsOfOneSettingMerge() {
    QVERIFY(sameSetting(edit::SetDuration{1.0}, edit::SetDuration{2.0}));
    QVERIFY(sameSetting(edit::SetGain{Gain::Kp, 1.0}, edit::SetGain{Gain::Kp, 2.0}));
    QVERIFY(!sameSetting(edit::SetGain{Gain::Kp, 1.0}, edit::SetGain{Gain::Kv, 1.0}));
    QVERIFY(!sameSetting(edit::SetLinkLength{0.1}, edit::SetLinkMass{0.1}));
  }
};

QTEST_APPLESS_MAIN(TestSceneCheck)
#include "test_scene_check.moc"
