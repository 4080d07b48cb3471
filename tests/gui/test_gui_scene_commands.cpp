// SPDX-License-Identifier: GPL-3.0-or-later
// The scene document and its undo commands without any view: every command undoes to the
// scene it started from (compared with operator== of the engine's Scene), drags merge into one
// step, property edits are validated by the scene parser, and the modified flag follows the
// undo stack's clean state.

#include <QSignalSpy>
#include <QTest>

#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_document.hpp"
#include "posturelab/io/scene_json.hpp"
#include "app/gui/presenters/playback_clock.hpp"

using namespace posturelab;
using namespace posturelab::gui;

class TestGuiSceneCommands : public QObject {
  Q_OBJECT

 private slots:
  void obstacleDragMergesIntoOneStep();
  void differentDragsDoNotMerge();
  void addDeleteDuplicateUndo();
  void waypointCommandsUndo();
  void propertyEditValidates();
  void spinBoxTurnMergesIntoOneStep();
  void modifiedFollowsCleanState();
  void playbackClockClampsAndSteps();
};

namespace {

Obstacle circleAt(double x, double y, double r) { return Obstacle{CircleObstacle{{x, y}, r}, {}}; }

}  // namespace

void TestGuiSceneCommands::obstacleDragMergesIntoOneStep() {
  SceneDocument document;
  Scene scene = Scene::paperDefaults();
  scene.obstacles = {circleAt(0.3, 0.2, 0.05)};
  document.reset(scene, {});
  const Scene original = document.scene();
  QSignalSpy changed(&document, &SceneDocument::sceneChanged);
  const Obstacle start = original.obstacles[0];
  for (int step = 1; step <= 5; ++step) {
    const Obstacle now = document.scene().obstacles[0];
    document.undoStack()->push(new ObstacleEditCommand(&document, 0, now,
                                                       circleAt(0.3 + 0.01 * step, 0.2, 0.05),
                                                       ObstacleEditKind::Move, 7));
  }
  QCOMPARE(document.undoStack()->count(), 1);
  QCOMPARE(changed.count(), 5);
  QCOMPARE(std::get<CircleObstacle>(document.scene().obstacles[0].shape).center.x(), 0.35);
  document.undoStack()->undo();
  QVERIFY(document.scene() == original);
  document.undoStack()->redo();
  QCOMPARE(std::get<CircleObstacle>(document.scene().obstacles[0].shape).center.x(), 0.35);
  (void)start;
}

void TestGuiSceneCommands::differentDragsDoNotMerge() {
  SceneDocument document;
  Scene scene = Scene::paperDefaults();
  scene.obstacles = {circleAt(0.3, 0.2, 0.05)};
  document.reset(scene, {});
  auto* stack = document.undoStack();
  stack->push(new ObstacleEditCommand(&document, 0, document.scene().obstacles[0],
                                      circleAt(0.31, 0.2, 0.05), ObstacleEditKind::Move, 1));
  stack->push(new ObstacleEditCommand(&document, 0, document.scene().obstacles[0],
                                      circleAt(0.32, 0.2, 0.05), ObstacleEditKind::Move, 2));
  stack->push(new ObstacleEditCommand(&document, 0, document.scene().obstacles[0],
                                      circleAt(0.32, 0.2, 0.07), ObstacleEditKind::Resize, 2));
  stack->push(new ObstacleEditCommand(&document, 0, document.scene().obstacles[0],
                                      circleAt(0.33, 0.2, 0.07), ObstacleEditKind::Move, 0));
  stack->push(new ObstacleEditCommand(&document, 0, document.scene().obstacles[0],
                                      circleAt(0.34, 0.2, 0.07), ObstacleEditKind::Move, 0));
  QCOMPARE(stack->count(), 5);  // new drag, new kind and drag id 0 each start a step
  QCOMPARE(stack->text(2), QStringLiteral("Resize obstacle"));
}

void TestGuiSceneCommands::addDeleteDuplicateUndo() {
  SceneDocument document;
  SceneFile file(Scene::paperDefaults());
  Obstacle box{BoxObstacle{}, "box"};
  box.id = ObstacleId{2};
  file.scene.obstacles = {circleAt(0.3, 0.2, 0.05), box};
  file.extras.obstacles[ObstacleId{2}] = ExtraKeys{{{"colour", "\"red\""}}};
  document.reset(file, {});
  const Scene original = document.scene();
  const auto savedColours = [&] {
    const std::string text = sceneToJson(document.file());
    int count = 0;
    for (auto at = text.find("\"colour\""); at != std::string::npos; at = text.find("\"colour\"", at + 1)) ++count;
    return count;
  };
  QCOMPARE(savedColours(), 1);
  auto* stack = document.undoStack();
  stack->push(new AddObstacleCommand(&document, 2, circleAt(0.1, 0.1, 0.02), "Add circle"));
  QCOMPARE(document.scene().obstacles.size(), std::size_t{3});
  stack->push(new DeleteObstacleCommand(&document, 1));
  QCOMPARE(document.scene().obstacles.size(), std::size_t{2});
  QCOMPARE(savedColours(), 0);  // the box took its keys along
  stack->undo();
  QCOMPARE(document.scene().obstacles.at(1).name, std::string("box"));
  QCOMPARE(savedColours(), 1);  // and brought them back
  // A duplicate is a new obstacle: the box's keys stay the box's.
  stack->push(new AddObstacleCommand(&document, 3, document.scene().obstacles.at(1), "Duplicate obstacle"));
  QVERIFY(document.scene().obstacles.at(3).id == ObstacleId::None);
  QCOMPARE(savedColours(), 1);
  stack->undo();
  stack->undo();
  QVERIFY(document.scene() == original);
}

void TestGuiSceneCommands::waypointCommandsUndo() {
  SceneDocument document;
  document.reset(Scene::paperDefaults(), {});
  const Scene original = document.scene();
  const auto& waypoints = document.scene().path.waypoints;
  const int count = static_cast<int>(waypoints.size());
  QVERIFY(count >= 2);
  auto* stack = document.undoStack();
  stack->push(new WaypointMoveCommand(&document, 0, waypoints[0], Posture(0.1, 0.2, 0.3), 3));
  stack->push(new WaypointMoveCommand(&document, 0, waypoints[0], Posture(0.2, 0.2, 0.3), 3));
  QCOMPARE(stack->count(), 1);
  stack->push(new InsertWaypointCommand(&document, 1, Posture(0.4, 0.1, 0.2)));
  QCOMPARE(static_cast<int>(document.scene().path.waypoints.size()), count + 1);
  QCOMPARE(document.scene().path.waypoints[1], Posture(0.4, 0.1, 0.2));
  stack->push(new ReorderWaypointCommand(&document, 1, count));
  QCOMPARE(document.scene().path.waypoints[static_cast<std::size_t>(count)], Posture(0.4, 0.1, 0.2));
  stack->push(new DeleteWaypointCommand(&document, 0));
  QCOMPARE(static_cast<int>(document.scene().path.waypoints.size()), count);
  while (stack->canUndo()) stack->undo();
  QVERIFY(document.scene() == original);
}

void TestGuiSceneCommands::propertyEditValidates() {
  SceneDocument document;
  document.reset(Scene::paperDefaults(), {});
  const Scene original = document.scene();
  auto edit = SceneEditCommand::create(&document, edit::SetGain{Gain::Kp, 5.5});
  QVERIFY2(edit.ok(), edit.error().c_str());
  document.undoStack()->push(*edit);
  QCOMPARE(std::get<double>(document.scene().controller.kp), 5.5);
  QCOMPARE(document.undoStack()->text(0), QStringLiteral("Set Kp to 5.5"));
  auto type = SceneEditCommand::create(&document, edit::SetControllerType{ControllerType::Pd});
  QVERIFY2(type.ok(), type.error().c_str());
  document.undoStack()->push(*type);
  QVERIFY(document.scene().controller.type == ControllerType::Pd);
  QCOMPARE(document.undoStack()->text(1), QStringLiteral("Set controller to PD"));

  const Scene edited = document.scene();
  auto bad = SceneEditCommand::create(&document, edit::SetDuration{-1.0});
  QVERIFY(!bad.ok());
  QVERIFY2(bad.error().find("/timing/duration") != std::string::npos, bad.error().c_str());
  auto tooFine = SceneEditCommand::create(&document, edit::SetTimeStep{20.0});  // dt > T
  QVERIFY(!tooFine.ok());
  QVERIFY2(tooFine.error().find("/simulation/dt") != std::string::npos, tooFine.error().c_str());
  auto noLinks = SceneEditCommand::create(&document, edit::SetLinkCount{0});
  QVERIFY(!noLinks.ok());
  QVERIFY2(noLinks.error().find("/arm/links") != std::string::npos, noLinks.error().c_str());
  QVERIFY(document.scene() == edited);  // refused edits change nothing
  QCOMPARE(document.undoStack()->count(), 2);

  document.undoStack()->undo();
  document.undoStack()->undo();
  QVERIFY(document.scene() == original);

  // Every undo text reads as the Properties panel does, not as the file's names ("rk4").
  auto* stack = document.undoStack();
  stack->push(*SceneEditCommand::create(&document, edit::SetIntegrator{IntegratorType::Rk4}));
  stack->push(*SceneEditCommand::create(&document, edit::SetTimingProfile{TimingProfile::BangBang}));
  stack->push(*SceneEditCommand::create(&document, edit::SetInterpolation{PathInterpolation::Linear}));
  QCOMPARE(stack->count(), 3);
  QCOMPARE(stack->text(0), QStringLiteral("Set integrator to Runge–Kutta 4"));
  QCOMPARE(stack->text(1), QStringLiteral("Set timing profile to Bang-bang"));
  QCOMPARE(stack->text(2), QStringLiteral("Set path interpolation to Linear"));
}

void TestGuiSceneCommands::spinBoxTurnMergesIntoOneStep() {
  SceneDocument document;
  document.reset(Scene::paperDefaults(), {});
  const Scene original = document.scene();
  auto* stack = document.undoStack();
  // One turn of the Kp box (merge key 5): three steps, one undo step named after the last value.
  for (double kp : {4.1, 4.2, 4.5}) {
    auto step = SceneEditCommand::create(&document, edit::SetGain{Gain::Kp, kp}, 5);
    QVERIFY2(step.ok(), step.error().c_str());
    stack->push(*step);
  }
  QCOMPARE(stack->count(), 1);
  QCOMPARE(stack->text(0), QStringLiteral("Set Kp to 4.5"));
  QCOMPARE(std::get<double>(document.scene().controller.kp), 4.5);
  // Another setting with the same key, and the same setting with another key, are new steps.
  stack->push(*SceneEditCommand::create(&document, edit::SetGain{Gain::Kv, 0.03}, 5));
  stack->push(*SceneEditCommand::create(&document, edit::SetGain{Gain::Kv, 0.04}, 6));
  stack->push(*SceneEditCommand::create(&document, edit::SetGain{Gain::Kv, 0.05}, 0));
  stack->push(*SceneEditCommand::create(&document, edit::SetGain{Gain::Kv, 0.06}, 0));
  QCOMPARE(stack->count(), 5);
  QCOMPARE(stack->text(4), QStringLiteral("Set Kv to 0.06"));
  while (stack->canUndo()) stack->undo();
  QVERIFY(document.scene() == original);

  // A turn that ends where it started leaves nothing to undo.
  stack->clear();
  stack->push(*SceneEditCommand::create(&document, edit::SetDuration{9.0}, 8));
  stack->push(*SceneEditCommand::create(&document, edit::SetDuration{8.0}, 8));
  QCOMPARE(stack->count(), 0);
  QVERIFY(document.scene() == original);
}

void TestGuiSceneCommands::modifiedFollowsCleanState() {
  SceneDocument document;
  document.reset(Scene::paperDefaults(), {});
  QSignalSpy modified(&document, &SceneDocument::modifiedChanged);
  QVERIFY(!document.isModified());
  document.undoStack()->push(
      new WaypointMoveCommand(&document, 0, document.scene().path.waypoints[0], Posture(0.1, 0, 0), 0));
  QVERIFY(document.isModified());
  document.markSaved("/tmp/x.plab.json");
  QVERIFY(!document.isModified());
  document.undoStack()->undo();
  QVERIFY(document.isModified());  // back past the saved state
  document.undoStack()->redo();
  QVERIFY(!document.isModified());
  QVERIFY(modified.count() >= 3);
}

void TestGuiSceneCommands::playbackClockClampsAndSteps() {
  PlaybackClock clock;
  clock.setTrace(8.0, 0.005);
  clock.setTime(20.0);
  QCOMPARE(clock.time(), 8.0);
  clock.setTime(-1.0);
  QCOMPARE_EQ(clock.time(), 0.0);
  clock.step(3);
  QCOMPARE(clock.time(), 3 * 0.005);
  clock.setSpeed(100.0);
  QCOMPARE(clock.speed(), PlaybackClock::kMaxSpeed);
  clock.setSpeed(0.0);
  QCOMPARE(clock.speed(), PlaybackClock::kMinSpeed);
  clock.toEnd();
  QCOMPARE(clock.time(), 8.0);
  clock.play();  // at the end, play starts over
  QCOMPARE_EQ(clock.time(), 0.0);
  QVERIFY(clock.isPlaying());
  clock.togglePlay();
  QVERIFY(!clock.isPlaying());
  clock.reset();
  QCOMPARE_EQ(clock.time(), 0.0);
}

QTEST_MAIN(TestGuiSceneCommands)
#include "test_gui_scene_commands.moc"
