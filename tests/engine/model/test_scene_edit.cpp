// SPDX-License-Identifier: GPL-3.0-or-later
// Typed scene edits (engine/model/scene_edit.hpp), what the properties panel changes, applied to
// a scene file as the workbench applies them (engine/io/scene_validation.hpp): each edit sets
// its one setting and leaves every other part of the scene as it was; an invalid value is
// refused with a message that starts with the edit's key as the file names it; a link count out
// of range is refused before anything is sized; sameSetting and editsPath.
#include <QTest>

#include <limits>
#include <string>
#include <vector>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/io/scene_validation.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/scene_edit.hpp"

using namespace posturelab;

namespace {

/// The key of the scene file an edit sets, as its refusals name it (written here by hand).
std::string editKey(const SceneEdit& change) {
  struct Key {
    std::string operator()(const edit::SetControllerType&) const { return "/controller/type"; }
    std::string operator()(const edit::SetGain& gain) const {
      return gain.gain == Gain::Kp ? "/controller/kp" : "/controller/kv";
    }
    std::string operator()(const edit::SetTimingProfile&) const { return "/timing/profile"; }
    std::string operator()(const edit::SetDuration&) const { return "/timing/duration"; }
    std::string operator()(const edit::SetInterpolation&) const { return "/path/interpolation"; }
    std::string operator()(const edit::SetTimeStep&) const { return "/simulation/dt"; }
    std::string operator()(const edit::SetIntegrator&) const { return "/simulation/integrator"; }
    std::string operator()(const edit::SetPlant&) const { return "/simulation/plant"; }
    std::string operator()(const edit::SetLinkCount&) const { return "/arm/links"; }
    std::string operator()(const edit::SetLinkLength&) const { return "/arm/link_length"; }
    std::string operator()(const edit::SetLinkMass&) const { return "/arm/link_mass"; }
    std::string operator()(const edit::SetGravity&) const { return "/arm/gravity"; }
    std::string operator()(const edit::SetTorqueLimit&) const { return "/arm/torque_limit"; }
    std::string operator()(const edit::SetSpeedLimit&) const { return "/arm/speed_limit"; }
    std::string operator()(const edit::SetJointTorqueLimit& e) const { return "/arm/torque_limit/" + std::to_string(e.joint); }
    std::string operator()(const edit::SetJointSpeedLimit& e) const { return "/arm/speed_limit/" + std::to_string(e.joint); }
    std::string operator()(const edit::SetTorqueFraction&) const { return "/timing/torque_fraction"; }
  };
  return std::visit(Key{}, change);
}

/// The paper scene with `edit` applied; a failure names the reason.
Scene edited(const Scene& scene, const SceneEdit& change) {
  auto result = applySceneEdit(SceneFile(scene), change);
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
    expect(edit::SetTorqueLimit{0.5}, [](Scene& s) { s.arm.torqueLimit = GainValue(0.5); });
    expect(edit::SetSpeedLimit{3.0}, [](Scene& s) { s.arm.speedLimit = GainValue(3.0); });
    expect(edit::SetTorqueFraction{0.8}, [](Scene& s) { s.timing.torqueFraction = 0.8; });
    for (const auto& [change, expected] : cases) {
      const Scene result = edited(paper, change);
      QVERIFY2(result == expected, editKey(change).c_str());
      QVERIFY2(!(result == paper), editKey(change).c_str());  // it changed something
      QCOMPARE(editsPath(change), std::holds_alternative<edit::SetInterpolation>(change));
    }
  }

  void invalidValuesAreRefusedNamingTheKey() {
    const Scene paper = Scene::paperDefaults();
    const SceneEdit refused[] = {edit::SetGain{Gain::Kp, -1.0}, edit::SetDuration{0.0},  edit::SetTimeStep{-0.001},
                                 edit::SetLinkLength{0.0},       edit::SetLinkMass{-2.0}, edit::SetGravity{-1.0},
                                 edit::SetLinkCount{0},          edit::SetLinkCount{kMaxSceneLinks + 1}};
    for (const SceneEdit& change : refused) {
      const auto result = applySceneEdit(SceneFile(paper), change);
      QVERIFY2(!result.ok(), editKey(change).c_str());
      const std::string& message = result.error();
      QVERIFY2(message.rfind(editKey(change) + ": ", 0) == 0, message.c_str());
      QVERIFY2(message.find('\n') == std::string::npos, message.c_str());
    }
  }

  void sameSettingMeansTheSameKey() {
    QVERIFY(sameSetting(edit::SetGain{Gain::Kp, 1.0}, edit::SetGain{Gain::Kp, 2.0}));
    QVERIFY(!sameSetting(edit::SetGain{Gain::Kp, 1.0}, edit::SetGain{Gain::Kv, 1.0}));
    QVERIFY(!sameSetting(edit::SetLinkLength{0.1}, edit::SetLinkMass{0.1}));
    QVERIFY(sameSetting(edit::SetJointTorqueLimit{2, 0.1}, edit::SetJointTorqueLimit{2, 0.4}));
    QVERIFY(!sameSetting(edit::SetJointTorqueLimit{2, 0.1}, edit::SetJointTorqueLimit{3, 0.1}));
    QVERIFY(!sameSetting(edit::SetJointSpeedLimit{1, 2.0}, edit::SetJointSpeedLimit{0, 2.0}));
    QVERIFY(!sameSetting(edit::SetJointTorqueLimit{1, 2.0}, edit::SetTorqueLimit{2.0}));
  }

  void aJointLimitEditSetsThatJointOnly() {
    Scene limited = Scene::paperDefaults();
    limited.arm.torqueLimit = GainValue(0.5);
    limited.arm.speedLimit = GainValue(std::vector<double>(10, 3.0));
    // A number becomes an array of n with joint 3 (index 2) changed; an array keeps the others.
    Scene expected = limited;
    std::vector<double> torque(10, 0.5);
    torque[2] = 0.7;
    expected.arm.torqueLimit = GainValue(torque);
    const Scene torqueEdited = edited(limited, edit::SetJointTorqueLimit{2, 0.7});
    QVERIFY(torqueEdited == expected);
    std::vector<double> speed(10, 3.0);
    speed[9] = 1.5;
    expected.arm.speedLimit = GainValue(speed);
    const Scene bothEdited = edited(torqueEdited, edit::SetJointSpeedLimit{9, 1.5});
    QVERIFY(bothEdited == expected);
    // Saved and read back: the arrays stay arrays, every entry exact.
    const auto reread = parseScene(sceneToJson(bothEdited));
    QVERIFY2(reread, reread.error().c_str());
    QVERIFY(*reread == bothEdited);
    // A uniform array (every joint set to one value) stays an array.
    Scene uniform = edited(limited, edit::SetJointTorqueLimit{0, 0.5});
    QVERIFY(uniform.arm.torqueLimit && std::holds_alternative<std::vector<double>>(*uniform.arm.torqueLimit));
    const auto uniformReread = parseScene(sceneToJson(uniform));
    QVERIFY2(uniformReread, uniformReread.error().c_str());
    QVERIFY(*uniformReread == uniform);
  }

  void badJointLimitsAreRefusedNamingTheJoint() {
    Scene limited = Scene::paperDefaults();
    limited.arm.torqueLimit = GainValue(0.5);
    limited.arm.speedLimit = GainValue(3.0);
    // (edit, the start of its refusal): ≤ 0 and non-finite name the joint's entry as the file
    // does; a joint outside the arm names the key.
    const std::pair<SceneEdit, std::string> refused[] = {
        {edit::SetJointTorqueLimit{3, 0.0}, "/arm/torque_limit/3: "},
        {edit::SetJointTorqueLimit{3, -0.2}, "/arm/torque_limit/3: "},
        {edit::SetJointTorqueLimit{0, std::numeric_limits<double>::quiet_NaN()}, "/arm/torque_limit/0: "},
        {edit::SetJointSpeedLimit{5, std::numeric_limits<double>::infinity()}, "/arm/speed_limit/5: "},
        {edit::SetJointTorqueLimit{10, 0.3}, "/arm/torque_limit: there is no joint 11"},
        {edit::SetJointSpeedLimit{-1, 0.3}, "/arm/speed_limit: there is no joint 0"}};
    for (const auto& [change, start] : refused) {
      const auto result = applySceneEdit(SceneFile(limited), change);
      QVERIFY2(!result.ok(), start.c_str());
      QVERIFY2(result.error().rfind(start, 0) == 0, result.error().c_str());
    }
    // Without a limit there is no joint's limit to change: refused with the way to set one.
    const auto none = applySceneEdit(SceneFile(Scene::paperDefaults()), edit::SetJointTorqueLimit{1, 0.3});
    QVERIFY(!none.ok());
    QVERIFY2(none.error().rfind("/arm/torque_limit: the arm has no torque limit", 0) == 0, none.error().c_str());
  }
};

QTEST_APPLESS_MAIN(TestSceneEdit)
#include "test_scene_edit.moc"
