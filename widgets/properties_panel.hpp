// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scene's settings as a form: controller, gains, timing, stepping, arm, and the selected
/// obstacle and waypoint. Setters show values without emitting; each edit by the user emits
/// one intent (the app validates it, changes the scene through its undo stack, and feeds the
/// result back).

#include <QString>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "posturelab/model/obstacle.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/model/scene_edit.hpp"
#include "posturelab/model/simulation_settings.hpp"

class QScrollArea;

namespace posturelab::widgets {

/// Everything the form shows of a scene.
struct PropertiesValues {
  ControllerType controller = ControllerType::Feedforward;
  double kp = 4.0;                                     ///< Kp [N·m/rad] (computed torque: [1/s²])
  double kv = 0.02;                                    ///< Kv [N·m·s/rad] (computed torque: [1/s])
  bool gainsPerJoint = false;  ///< the scene gives per-joint gains: kp/kv show joint 1, read-only
  TimingProfile profile = TimingProfile::BangBang;
  double duration = 8.0;                              ///< T [s]
  PathInterpolation interpolation = PathInterpolation::CubicSpline;
  double dt = 0.005;                                  ///< control step [s]
  IntegratorType integrator = IntegratorType::Euler;
  PlantType plant = PlantType::Rigid;
  int links = 10;                                     ///< n
  double linkLength = 0.08;                           ///< L [m]
  double linkMass = 0.3;                              ///< m [kg]
  bool linksDiffer = false;  ///< per-link arm with unequal links: length/mass show link 1, read-only
  double gravity = 0.0;                               ///< [m/s²] along −y, 0 = none
  double torqueLimit = 0.0;     ///< every joint's motor torque limit [N·m] (joint 1's), 0 = none (ideal motors)
  double speedLimit = 0.0;      ///< every joint's motor speed limit [rad/s] (joint 1's), 0 = none
  std::vector<double> torqueLimits;  ///< each joint's torque limit [N·m], size n; empty = none
  std::vector<double> speedLimits;   ///< each joint's speed limit [rad/s], size n; empty = none
  double torqueFraction = 1.0;  ///< time-optimal: the share f of the torque limit for feedforward
};

/// A QScrollArea holding a QFormLayout.
///
/// Each finished edit of a setting emits editRequested with the typed edit (SceneEdit). The
/// steps of one spin-box turn (arrows, wheel, Page keys, until the box loses focus or Return)
/// carry the same non-zero merge key, so that they can become one undo step; choices carry 0.
/// The editors are found by the JSON pointer of their key (editorFor("/controller/kp")); the
/// motors' joint selector ("All joints", "Joint 1" … "Joint n": which joint the torque and speed
/// limit fields show and set) by "/arm/limit_joint".
class PropertiesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);
  ~PropertiesPanel() override;

  /// Shows the scene's values (no signal).
  void setValues(const PropertiesValues& values);
  PropertiesValues values() const { return values_; }
  /// The stability estimate of the current controller and integrator at the start posture:
  /// spectral radius ρ of the one-step matrix at step `dt` [s]; for ρ > 1 with the simulated
  /// time in which errors double, in the alarm colour when that is within `duration` [s] (the
  /// run's), else in a milder warning colour. nullopt: not known (shown as "—").
  void setSpectralRadius(std::optional<double> rho, double dt, double duration);
  /// The selected obstacle's details (index in scene order); index < 0 hides the group.
  void setObstacle(int index, const Obstacle& obstacle);
  void clearObstacle();
  /// The selected waypoint's coordinates; k < 0 hides the group.
  void setWaypoint(int k, const Posture& lambda);
  void clearWaypoint();

  /// The editor widget of a key (e.g. "/controller/kp"), for tests; nullptr if unknown.
  QWidget* editorFor(const QString& key) const;

 signals:
  /// The user set one value (see the class comment for the merge key).
  void editRequested(const posturelab::SceneEdit& edit, int mergeKey);
  /// The user edited a field of the selected obstacle: `before` as shown, `after` edited.
  void obstacleEdited(int index, const posturelab::Obstacle& before,
                      const posturelab::Obstacle& after);
  /// The user edited a coordinate of the selected waypoint [rad].
  void waypointEdited(int k, const posturelab::Posture& before, const posturelab::Posture& after);

 private:
  /// The joint selector and the torque and speed limit fields for the selected joint (or all).
  void showLimits(const PropertiesValues& values);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  PropertiesValues values_;
};

}  // namespace posturelab::widgets
