// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scene's settings as a form: controller, gains, timing, stepping, arm, and the selected
/// obstacle and waypoint. Setters show values without emitting; each edit by the user emits
/// one intent (the app validates it, changes the scene through its undo stack, and feeds the
/// result back).

#include <QString>
#include <QVariant>
#include <QWidget>

#include <memory>
#include <optional>

#include "engine/model/obstacle.hpp"
#include "engine/core/posture.hpp"

class QScrollArea;

namespace posturelab::widgets {

/// Everything the form shows of a scene (names are the scene file's, DESIGN.md section 4).
struct PropertiesValues {
  QString controller = QStringLiteral("feedforward");  ///< feedforward | pd | open-loop | computed-torque
  double kp = 4.0;                                     ///< Kp [N·m/rad] (computed torque: [1/s²])
  double kv = 0.02;                                    ///< Kv [N·m·s/rad] (computed torque: [1/s])
  bool gainsPerJoint = false;  ///< the scene gives per-joint gains: kp/kv show joint 1, read-only
  QString profile = QStringLiteral("bang-bang");      ///< bang-bang | trapezoidal | quintic
  double duration = 8.0;                              ///< T [s]
  QString interpolation = QStringLiteral("cubic-spline");  ///< cubic-spline | linear
  double dt = 0.005;                                  ///< control step [s]
  QString integrator = QStringLiteral("euler");       ///< euler | semi-implicit-euler | rk4
  QString plant = QStringLiteral("rigid");            ///< rigid | box2d
  int links = 10;                                     ///< n
  double linkLength = 0.08;                           ///< L [m]
  double linkMass = 0.3;                              ///< m [kg]
  bool linksDiffer = false;  ///< per-link arm with unequal links: length/mass show link 1, read-only
  double gravity = 0.0;                               ///< [m/s²] along −y, 0 = none
};

/// A QScrollArea holding a QFormLayout.
///
/// editRequested keys (JSON pointers of the scene file) and value types:
/// "/controller/type" QString, "/controller/kp" double, "/controller/kv" double,
/// "/timing/profile" QString, "/timing/duration" double, "/path/interpolation" QString,
/// "/simulation/dt" double, "/simulation/integrator" QString, "/simulation/plant" QString,
/// "/arm/links" int, "/arm/link_length" double, "/arm/link_mass" double, "/arm/gravity" double.
class PropertiesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);
  ~PropertiesPanel() override;

  /// Shows the scene's values (no signal).
  void setValues(const PropertiesValues& values);
  PropertiesValues values() const { return values_; }
  /// The stability estimate of the current controller and integrator at the start posture:
  /// spectral radius ρ of the one-step matrix; shown in a warning colour when ρ > 1.
  /// nullopt: not known (shown as "—").
  void setSpectralRadius(std::optional<double> rho);
  /// The selected obstacle's details (index in scene order); index < 0 hides the group.
  void setObstacle(int index, const Obstacle& obstacle);
  void clearObstacle();
  /// The selected waypoint's coordinates; k < 0 hides the group.
  void setWaypoint(int k, const Posture& lambda);
  void clearWaypoint();

  /// The editor widget of a key (e.g. "/controller/kp"), for tests; nullptr if unknown.
  QWidget* editorFor(const QString& key) const;

 signals:
  /// The user finished editing one value (see the class comment for keys and types).
  void editRequested(const QString& key, const QVariant& value);
  /// The user edited a field of the selected obstacle: `before` as shown, `after` edited.
  void obstacleEdited(int index, const posturelab::Obstacle& before,
                      const posturelab::Obstacle& after);
  /// The user edited a coordinate of the selected waypoint [rad].
  void waypointEdited(int k, const posturelab::Posture& before, const posturelab::Posture& after);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  PropertiesValues values_;
};

}  // namespace posturelab::widgets
