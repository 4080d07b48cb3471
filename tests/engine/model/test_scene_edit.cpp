// SPDX-License-Identifier: GPL-3.0-or-later
// Typed scene edits (engine/model/scene_edit.hpp), what the properties panel changes: each
// edit sets its one setting and leaves every other part of the scene as it was; an invalid
// value is refused with validateScene's message, which names the edit's key; a link count out
// of range is refused before anything is sized; sameSetting and editsPath.
#include <QTest>

#include <string>
#include <vector>

#include "engine/model/scene.hpp"
#include "engine/model/scene_edit.hpp"

using namespace posturelab;

namespace {

/// The paper scene with `edit` applied; a failure names the reason.
Scene edited(const Scene& scene, const SceneEdit& change) {
  auto result = applySceneEdit(scene, change);
  if (!result) qFatal("%s", result.error().c_str());
  return std::move(result).value();
}

}  // namespace

class TestSceneEdit : public QObject {
  Q_OBJECT

 private slots:
  void eachEditSetsItsSettingOnly() {
    const Scene paper = Scene::paperDefaults();
    // Each edit with the scene it should give, built by hand.
    std::vector<std::pair<SceneEdit, Scene>> cases;
    auto expect = [&](SceneEdit change, auto set) {
      Scene scene = paper;
      set(scene);
      cases.emplace_back(std::move(change), std::move(scene));
    };
    expect(edit::SetControllerType{ControllerType::Pd}, [](Scene& s) { s.controller.type = ControllerType::Pd; });
    expect(edit::SetGain{Gain::Kp, 4.5}, [](Scene& s) { s.controller.kp = 4.5; });
    expect(edit::SetGain{Gain::Kv, 0.25}, [](Scene& s) { s.controller.kv = 0.25; });
    expect(edit::SetTimingProfile{TimingProfile::Quintic}, [](Scene& s) { s.timing.profile = TimingProfile::Quintic; });
    expect(edit::SetDuration{3.0}, [](Scene& s) { s.timing.duration = 3.0; });
    expect(edit::SetInterpolation{PathInterpolation::Linear},
           [](Scene& s) { s.path.interpolation = PathInterpolation::Linear; });
    expect(edit::SetTimeStep{0.002}, [](Scene& s) { s.simulation.dt = 0.002; });
    expect(edit::SetIntegrator{IntegratorType::Rk4}, [](Scene& s) { s.simulation.integrator = IntegratorType::Rk4; });
    expect(edit::SetPlant{PlantType::Box2d}, [](Scene& s) { s.simulation.plant = PlantType::Box2d; });
    expect(edit::SetLinkCount{12}, [](Scene& s) { s.arm.definition.links.assign(12, s.arm.definition.links.front()); });
    expect(edit::SetLinkLength{0.07}, [](Scene& s) {
      for (LinkDefinition& link : s.arm.definition.links) link.length = 0.07;
    });
    expect(edit::SetLinkMass{0.4}, [](Scene& s) {
      for (LinkDefinition& link : s.arm.definition.links) link.mass = 0.4;
    });
    expect(edit::SetGravity{9.81}, [](Scene& s) { s.arm.definition.gravity = 9.81; });
    for (const auto& [change, expected] : cases) {
      const Scene result = edited(paper, change);
      QVERIFY2(result == expected, editPointer(change).c_str());
      QVERIFY2(!(result == paper), editPointer(change).c_str());  // it changed something
      QCOMPARE(editsPath(change), std::holds_alternative<edit::SetInterpolation>(change));
    }
  }

  void invalidValuesAreRefusedNamingTheKey() {
    const Scene paper = Scene::paperDefaults();
    const SceneEdit refused[] = {edit::SetGain{Gain::Kp, -1.0}, edit::SetDuration{0.0},  edit::SetTimeStep{-0.001},
                                 edit::SetLinkLength{0.0},       edit::SetLinkMass{-2.0}, edit::SetGravity{-1.0},
                                 edit::SetLinkCount{0},          edit::SetLinkCount{kMaxSceneLinks + 1}};
    for (const SceneEdit& change : refused) {
      const auto result = applySceneEdit(paper, change);
      QVERIFY2(!result.ok(), editPointer(change).c_str());
      const std::string& message = result.error();
      QVERIFY2(message.rfind(editPointer(change) + ": ", 0) == 0, message.c_str());
      QVERIFY2(message.find('\n') == std::string::npos, message.c_str());
    }
  }

  void sameSettingMeansTheSameKey() {
    QVERIFY(sameSetting(edit::SetGain{Gain::Kp, 1.0}, edit::SetGain{Gain::Kp, 2.0}));
    QVERIFY(!sameSetting(edit::SetGain{Gain::Kp, 1.0}, edit::SetGain{Gain::Kv, 1.0}));
    QVERIFY(!sameSetting(edit::SetLinkLength{0.1}, edit::SetLinkMass{0.1}));
    QCOMPARE(editPointer(edit::SetLinkCount{3}), std::string("/arm/links"));
  }
};

QTEST_APPLESS_MAIN(TestSceneEdit)
#include "test_scene_edit.moc"
