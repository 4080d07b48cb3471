// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/properties_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHash>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/sim/stability_estimate.hpp"
#include "widgets/error_growth.hpp"
#include "widgets/number_spin_box.hpp"
#include "widgets/view_palette.hpp"
#include "widgets/display_names.hpp"

namespace posturelab::widgets {

namespace {

/// Space between the groups [px].
constexpr int kGroupSpacing = 2;

/// The engine's display name of a setting ("Runge–Kutta 4"): the words the undo history and
/// the status bar use too.
template <class Setting>
QString name(Setting value) {
  return displayText(displayName(value));
}

/// Tight rows and margins, so that the scene's groups fit a 720-pixel-high window unscrolled.
/// Tight rows, so that every group fits a 1280×720 window unscrolled (test_gui_small_window).
void compactForm(QFormLayout* form) {
  form->setVerticalSpacing(1);
  form->setContentsMargins(8, 2, 8, 2);
}

/// A spin box that reports only finished edits, shows units and keeps every digit of its
/// value (widgets/number_spin_box.hpp).
QDoubleSpinBox* makeDouble(QWidget* parent, double lo, double hi, double step, const QString& suffix) {
  auto* box = new NumberSpinBox(parent);
  box->setRange(lo, hi);
  box->setSingleStep(step);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);
  box->setAccelerated(true);
  box->setAlignment(Qt::AlignRight);
  return box;
}

template <class Enum>
QComboBox* makeChoice(QWidget* parent, const QList<std::pair<Enum, QString>>& items) {
  auto* box = new QComboBox(parent);
  for (const auto& [value, text] : items) box->addItem(text, static_cast<int>(value));
  return box;
}

template <class Enum>
void selectData(QComboBox* box, Enum value) {
  const QSignalBlocker block(box);
  const int i = box->findData(static_cast<int>(value));
  box->setCurrentIndex(i >= 0 ? i : 0);
}

void setDouble(QDoubleSpinBox* box, double value) {
  const QSignalBlocker block(box);
  box->setValue(value);
}

constexpr double kPi = std::numbers::pi;

}  // namespace

struct PropertiesPanel::Impl {
  QHash<QString, QWidget*> editors;
  QLabel* stability = nullptr;
  QFormLayout* timing = nullptr;  ///< its torque-fraction row shows only for the time-optimal profile
  /// The joint whose limits the torque and speed fields show and set, 0-based; -1: all joints.
  int limitJoint = -1;
  QComboBox* limitJoints = nullptr;  ///< "All joints", "Joint 1" … "Joint n" (item data: joint or -1)
  QGroupBox* obstacleGroup = nullptr;
  QLabel* obstacleType = nullptr;
  QLineEdit* obstacleName = nullptr;
  QDoubleSpinBox* centerX = nullptr;
  QDoubleSpinBox* centerY = nullptr;
  QDoubleSpinBox* radius = nullptr;
  QDoubleSpinBox* width = nullptr;
  QDoubleSpinBox* height = nullptr;
  QDoubleSpinBox* angle = nullptr;
  double shownDegrees = 0.0;  ///< the box's angle as shown [°]
  QFormLayout* obstacleForm = nullptr;
  int obstacleIndex = -1;
  Obstacle obstacle;
  QGroupBox* waypointGroup = nullptr;
  std::array<QDoubleSpinBox*, 3> waypointBoxes{};
  int waypointIndex = -1;
  Posture waypoint = Posture::Zero();
  /// The spin box being turned and the merge key of its steps (0: none).
  QAbstractSpinBox* turning = nullptr;
  int turnKey = 0;
  int nextTurnKey = 1;

  /// The merge key for a step of `box`: the current turn's, or a new one.
  int turnStep(QAbstractSpinBox* box) {
    if (turning != box || turnKey == 0) {
      turning = box;
      turnKey = nextTurnKey++;
    }
    return turnKey;
  }
  /// Return or focus out ends the turn of `box`.
  void endTurn(QAbstractSpinBox* box) {
    if (turning == box) {
      turning = nullptr;
      turnKey = 0;
    }
  }
};

PropertiesPanel::PropertiesPanel(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  setAccessibleName(tr("Properties"));
  setAccessibleDescription(tr("The scene's controller, timing, simulation and arm, and the selected obstacle or "
                              "waypoint; every edit is undoable and re-runs the simulation."));
  auto* scroll = new QScrollArea(this);
  scroll->setAccessibleName(tr("Properties"));
  scroll->verticalScrollBar()->setAccessibleName(tr("Scroll the properties vertically"));
  scroll->horizontalScrollBar()->setAccessibleName(tr("Scroll the properties horizontally"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* content = new QWidget(scroll);
  auto* column = new QVBoxLayout(content);
  column->setContentsMargins(6, 4, 6, 4);
  column->setSpacing(kGroupSpacing);
  scroll->setWidget(content);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);

  auto group = [&](const QString& title) {
    auto* box = new QGroupBox(title, content);
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setLabelAlignment(Qt::AlignRight);
    compactForm(form);
    column->addWidget(box);
    return form;
  };
  // Each editor emits editRequested(edit, mergeKey) when the user sets a value.
  auto addDouble = [&](QFormLayout* form, const QString& label, const QString& key, double lo, double hi,
                       double step, const QString& suffix, std::function<SceneEdit(double)> makeEdit) {
    auto* box = makeDouble(content, lo, hi, step, suffix);
    form->addRow(label, box);
    impl_->editors.insert(key, box);
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, box, makeEdit](double value) {
      if (box->isReadOnly() || value == box->property("shown").toDouble()) return;
      box->setProperty("shown", value);
      emit editRequested(makeEdit(value), impl_->turnStep(box));
    });
    connect(box, &QDoubleSpinBox::editingFinished, this, [this, box] { impl_->endTurn(box); });
    return box;
  };
  auto addChoice = [&](QFormLayout* form, const QString& label, const QString& key, auto items, auto makeEdit) {
    auto* box = makeChoice(content, items);
    form->addRow(label, box);
    impl_->editors.insert(key, box);
    connect(box, &QComboBox::activated, this, [this, box, makeEdit](int index) {
      using Enum = typename decltype(items)::value_type::first_type;
      emit editRequested(makeEdit(static_cast<Enum>(box->itemData(index).toInt())), 0);
    });
    return box;
  };

  QFormLayout* control = group(tr("Controller"));
  addChoice(control, tr("Type"), QStringLiteral("/controller/type"),
            QList<std::pair<ControllerType, QString>>{
                {ControllerType::Feedforward, tr("Feedforward (τ_ff + PD)")},
                {ControllerType::Pd, tr("PD only")},
                {ControllerType::OpenLoop, tr("Open loop (τ_ff)")},
                {ControllerType::ComputedTorque, tr("Computed torque")}},
            [](ControllerType type) -> SceneEdit { return edit::SetControllerType{type}; });
  addDouble(control, tr("Kp"), QStringLiteral("/controller/kp"), 0.0, 1e6, 0.1, tr(" N·m/rad"),
            [](double v) -> SceneEdit { return edit::SetGain{Gain::Kp, v}; });
  addDouble(control, tr("Kv"), QStringLiteral("/controller/kv"), 0.0, 1e6, 0.01, tr(" N·m·s/rad"),
            [](double v) -> SceneEdit { return edit::SetGain{Gain::Kv, v}; });
  impl_->stability = new QLabel(QStringLiteral("—"), content);
  impl_->stability->setToolTip(
      tr("Spectral radius ρ of the linearized closed loop's one-step matrix at the start posture; "
         "ρ > 1 means the run will diverge"));
  control->addRow(tr("Stability ρ"), impl_->stability);

  QFormLayout* timing = group(tr("Timing"));
  impl_->timing = timing;
  addChoice(timing, tr("Profile"), QStringLiteral("/timing/profile"),
            QList<std::pair<TimingProfile, QString>>{{TimingProfile::BangBang, name(TimingProfile::BangBang)},
                                                     {TimingProfile::Trapezoidal, name(TimingProfile::Trapezoidal)},
                                                     {TimingProfile::Quintic, name(TimingProfile::Quintic)},
                                                     {TimingProfile::TimeOptimal, name(TimingProfile::TimeOptimal)}},
            [](TimingProfile profile) -> SceneEdit { return edit::SetTimingProfile{profile}; });
  addDouble(timing, tr("Duration T"), QStringLiteral("/timing/duration"), 1e-3, 1e5, 0.5, tr(" s"),
            [](double v) -> SceneEdit { return edit::SetDuration{v}; });
  addDouble(timing, tr("Torque fraction f"), QStringLiteral("/timing/torque_fraction"), 0.01, 1.0, 0.05, QString(),
            [](double v) -> SceneEdit { return edit::SetTorqueFraction{v}; })
      ->setToolTip(tr("Time-optimal: the share of the torque limit the feedforward torque may use; "
                      "the rest is left for feedback"));
  addChoice(timing, tr("Path"), QStringLiteral("/path/interpolation"),
            QList<std::pair<PathInterpolation, QString>>{{PathInterpolation::CubicSpline, name(PathInterpolation::CubicSpline)},
                                                         {PathInterpolation::Linear, name(PathInterpolation::Linear)}},
            [](PathInterpolation interpolation) -> SceneEdit { return edit::SetInterpolation{interpolation}; });

  QFormLayout* simulation = group(tr("Simulation"));
  addDouble(simulation, tr("Step dt"), QStringLiteral("/simulation/dt"), 1e-6, 10.0, 0.001, tr(" s"),
            [](double v) -> SceneEdit { return edit::SetTimeStep{v}; });
  addChoice(simulation, tr("Integrator"), QStringLiteral("/simulation/integrator"),
            QList<std::pair<IntegratorType, QString>>{{IntegratorType::Euler, name(IntegratorType::Euler)},
                                                      {IntegratorType::SemiImplicitEuler, name(IntegratorType::SemiImplicitEuler)},
                                                      {IntegratorType::Rk4, name(IntegratorType::Rk4)}},
            [](IntegratorType integrator) -> SceneEdit { return edit::SetIntegrator{integrator}; });
  addChoice(simulation, tr("Plant"), QStringLiteral("/simulation/plant"),
            QList<std::pair<PlantType, QString>>{{PlantType::Rigid, tr("Rigid body (exact)")},
                                                 {PlantType::Box2d, tr("Box2D")}},
            [](PlantType plant) -> SceneEdit { return edit::SetPlant{plant}; });

  QFormLayout* arm = group(tr("Arm"));
  auto* links = new QSpinBox(content);
  links->setRange(1, 100000);
  links->setKeyboardTracking(false);
  links->setAlignment(Qt::AlignRight);
  arm->addRow(tr("Links n"), links);
  impl_->editors.insert(QStringLiteral("/arm/links"), links);
  connect(links, &QSpinBox::valueChanged, this, [this, links](int value) {
    if (links->isReadOnly() || value == links->property("shown").toInt()) return;
    links->setProperty("shown", value);
    emit editRequested(edit::SetLinkCount{value}, impl_->turnStep(links));
  });
  connect(links, &QSpinBox::editingFinished, this, [this, links] { impl_->endTurn(links); });
  addDouble(arm, tr("Link length L"), QStringLiteral("/arm/link_length"), 1e-4, 100.0, 0.01, tr(" m"),
            [](double v) -> SceneEdit { return edit::SetLinkLength{v}; });
  addDouble(arm, tr("Link mass m"), QStringLiteral("/arm/link_mass"), 1e-6, 1e4, 0.05, tr(" kg"),
            [](double v) -> SceneEdit { return edit::SetLinkMass{v}; });
  addDouble(arm, tr("Gravity g"), QStringLiteral("/arm/gravity"), 0.0, 100.0, 0.5, tr(" m/s²"),
            [](double v) -> SceneEdit { return edit::SetGravity{v}; });
  // 0 is "none": ideal motors (the spin box's minimum shows the word). Beside the torque limit,
  // which joint the two limit fields show and set: every joint at once, or one.
  impl_->limitJoints = new QComboBox(content);
  impl_->limitJoints->setToolTip(tr("Show and set the motors' limits of every joint at once, or of one joint"));
  impl_->editors.insert(QStringLiteral("/arm/limit_joint"), impl_->limitJoints);
  connect(impl_->limitJoints, &QComboBox::activated, this, [this](int index) {
    impl_->limitJoint = impl_->limitJoints->itemData(index).toInt();
    setValues(values_);
  });
  QDoubleSpinBox* torqueLimit =
      addDouble(arm, tr("Torque limit"), QStringLiteral("/arm/torque_limit"), 0.0, 1e6, 0.05, tr(" N·m"),
                [this](double v) -> SceneEdit {
                  if (impl_->limitJoint >= 0) return edit::SetJointTorqueLimit{impl_->limitJoint, v};
                  return edit::SetTorqueLimit{v};
                });
  {
    // One row for both, so that the panel stays as short as before; the field, no longer the
    // label's buddy, names itself.
    torqueLimit->setAccessibleName(tr("Torque limit"));
    const QFormLayout::TakeRowResult taken = arm->takeRow(torqueLimit);
    auto* both = new QWidget(content);
    auto* beside = new QHBoxLayout(both);
    beside->setContentsMargins(0, 0, 0, 0);
    beside->setSpacing(4);
    beside->addWidget(torqueLimit, 1);
    beside->addWidget(impl_->limitJoints);
    arm->addRow(taken.labelItem->widget(), both);
    delete taken.labelItem;  // the layout items; their widgets live on in the new row
    delete taken.fieldItem;
  }
  addDouble(arm, tr("Speed limit"), QStringLiteral("/arm/speed_limit"), 0.0, 1e6, 0.5, tr(" rad/s"),
            [this](double v) -> SceneEdit {
              if (impl_->limitJoint >= 0) return edit::SetJointSpeedLimit{impl_->limitJoint, v};
              return edit::SetSpeedLimit{v};
            });

  // ---- the selected obstacle
  impl_->obstacleGroup = new QGroupBox(tr("Obstacle"), content);
  impl_->obstacleForm = new QFormLayout(impl_->obstacleGroup);
  impl_->obstacleForm->setLabelAlignment(Qt::AlignRight);
  compactForm(impl_->obstacleForm);
  impl_->obstacleType = new QLabel(content);
  impl_->obstacleName = new QLineEdit(content);
  impl_->centerX = makeDouble(content, -1e4, 1e4, 0.01, tr(" m"));
  impl_->centerY = makeDouble(content, -1e4, 1e4, 0.01, tr(" m"));
  impl_->radius = makeDouble(content, 1e-4, 1e4, 0.005, tr(" m"));
  impl_->width = makeDouble(content, 1e-4, 1e4, 0.005, tr(" m"));
  impl_->height = makeDouble(content, 1e-4, 1e4, 0.005, tr(" m"));
  impl_->angle = makeDouble(content, -180.0, 180.0, 5.0, tr(" °"));
  impl_->obstacleForm->addRow(tr("Type"), impl_->obstacleType);
  impl_->obstacleForm->addRow(tr("Name"), impl_->obstacleName);
  impl_->obstacleForm->addRow(tr("Centre x"), impl_->centerX);
  impl_->obstacleForm->addRow(tr("Centre y"), impl_->centerY);
  impl_->obstacleForm->addRow(tr("Radius"), impl_->radius);
  impl_->obstacleForm->addRow(tr("Width"), impl_->width);
  impl_->obstacleForm->addRow(tr("Height"), impl_->height);
  impl_->obstacleForm->addRow(tr("Angle"), impl_->angle);
  column->addWidget(impl_->obstacleGroup);
  impl_->obstacleGroup->setVisible(false);
  auto obstacleEdit = [this] {
    if (impl_->obstacleIndex < 0) return;
    Obstacle after = impl_->obstacle;
    after.name = impl_->obstacleName->text().toStdString();
    const Eigen::Vector2d c(impl_->centerX->value(), impl_->centerY->value());
    if (auto* circle = std::get_if<CircleObstacle>(&after.shape)) {
      circle->center = c;
      circle->radius = impl_->radius->value();
    } else if (auto* box = std::get_if<BoxObstacle>(&after.shape)) {
      box->center = c;
      box->size = {impl_->width->value(), impl_->height->value()};
      // the exact angle stays while the user leaves the degrees shown as they are
      if (impl_->angle->value() != impl_->shownDegrees) box->angle = impl_->angle->value() * kPi / 180.0;
    } else if (auto* polygon = std::get_if<PolygonObstacle>(&after.shape)) {
      // the centre field moves the polygon by its vertex mean
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const auto& p : polygon->points) mean += p;
      if (!polygon->points.empty()) mean /= static_cast<double>(polygon->points.size());
      const Eigen::Vector2d shift = c - mean;
      if (c != mean)
        for (auto& p : polygon->points) p += shift;
    }
    const Obstacle before = impl_->obstacle;
    const bool same = before.name == after.name && [&] {
      if (const auto* a = std::get_if<CircleObstacle>(&before.shape)) {
        const auto& b = std::get<CircleObstacle>(after.shape);
        return a->center == b.center && a->radius == b.radius;
      }
      if (const auto* a = std::get_if<BoxObstacle>(&before.shape)) {
        const auto& b = std::get<BoxObstacle>(after.shape);
        return a->center == b.center && a->size == b.size && a->angle == b.angle;
      }
      const auto& a = std::get<PolygonObstacle>(before.shape).points;
      const auto& b = std::get<PolygonObstacle>(after.shape).points;
      return a == b;
    }();
    if (same) return;
    impl_->obstacle = after;
    emit obstacleEdited(impl_->obstacleIndex, before, after);
  };
  for (QDoubleSpinBox* box : {impl_->centerX, impl_->centerY, impl_->radius, impl_->width, impl_->height, impl_->angle})
    connect(box, &QDoubleSpinBox::editingFinished, this, obstacleEdit);
  connect(impl_->obstacleName, &QLineEdit::editingFinished, this, obstacleEdit);

  // ---- the selected waypoint
  impl_->waypointGroup = new QGroupBox(tr("Waypoint"), content);
  auto* wform = new QFormLayout(impl_->waypointGroup);
  wform->setLabelAlignment(Qt::AlignRight);
  compactForm(wform);
  const std::array<QString, 3> names{QStringLiteral("a₁"), QStringLiteral("a₂"), QStringLiteral("α₀")};
  for (int c = 0; c < 3; ++c) {
    auto* box = makeDouble(content, -100.0, 100.0, 0.01, tr(" rad"));
    impl_->waypointBoxes[static_cast<std::size_t>(c)] = box;
    wform->addRow(names[static_cast<std::size_t>(c)], box);
    connect(box, &QDoubleSpinBox::editingFinished, this, [this, c, box] {
      if (impl_->waypointIndex < 0) return;
      if (box->value() == impl_->waypoint[c]) return;
      const Posture before = impl_->waypoint;
      Posture after = before;
      after[c] = box->value();
      impl_->waypoint = after;
      emit waypointEdited(impl_->waypointIndex, before, after);
    });
  }
  column->addWidget(impl_->waypointGroup);
  impl_->waypointGroup->setVisible(false);
  column->addStretch(1);

  setValues(values_);
}

PropertiesPanel::~PropertiesPanel() = default;

void PropertiesPanel::setValues(const PropertiesValues& values) {
  values_ = values;
  auto combo = [&](const char* key) { return static_cast<QComboBox*>(impl_->editors.value(QLatin1String(key))); };
  auto spin = [&](const char* key) { return static_cast<QDoubleSpinBox*>(impl_->editors.value(QLatin1String(key))); };
  auto show = [&](const char* key, double v, bool readOnly = false) {
    QDoubleSpinBox* box = spin(key);
    setDouble(box, v);
    box->setProperty("shown", box->value());
    box->setReadOnly(readOnly);
    box->setEnabled(!readOnly);
  };
  selectData(combo("/controller/type"), values.controller);
  show("/controller/kp", values.kp, values.gainsPerJoint);
  show("/controller/kv", values.kv, values.gainsPerJoint);
  const QString perJoint = tr("per-joint gains in the scene file: joint 1 shown");
  spin("/controller/kp")->setToolTip(values.gainsPerJoint ? perJoint : QString());
  spin("/controller/kv")->setToolTip(values.gainsPerJoint ? perJoint : QString());
  const bool computedTorque = values.controller == ControllerType::ComputedTorque;
  spin("/controller/kp")->setSuffix(computedTorque ? tr(" 1/s²") : tr(" N·m/rad"));
  spin("/controller/kv")->setSuffix(computedTorque ? tr(" 1/s") : tr(" N·m·s/rad"));
  selectData(combo("/timing/profile"), values.profile);
  show("/timing/duration", values.duration);
  selectData(combo("/path/interpolation"), values.interpolation);
  show("/simulation/dt", values.dt);
  selectData(combo("/simulation/integrator"), values.integrator);
  selectData(combo("/simulation/plant"), values.plant);
  auto* links = static_cast<QSpinBox*>(impl_->editors.value(QStringLiteral("/arm/links")));
  {
    const QSignalBlocker block(links);
    links->setValue(values.links);
    links->setProperty("shown", links->value());
    links->setReadOnly(values.linksDiffer);
    links->setEnabled(!values.linksDiffer);
  }
  show("/arm/link_length", values.linkLength, values.linksDiffer);
  show("/arm/link_mass", values.linkMass, values.linksDiffer);
  show("/arm/gravity", values.gravity);
  showLimits(values);
  const bool timeOptimal = values.profile == TimingProfile::TimeOptimal;
  // The time-optimal duration is the result: shown, not edited.
  show("/timing/duration", values.duration, timeOptimal);
  show("/timing/torque_fraction", values.torqueFraction, !timeOptimal);
  impl_->timing->setRowVisible(impl_->editors.value(QStringLiteral("/timing/torque_fraction")), timeOptimal);
}

void PropertiesPanel::showLimits(const PropertiesValues& values) {
  // The joint selector: "All joints" and one item per joint; the chosen joint stays while it exists.
  QComboBox* joints = impl_->limitJoints;
  // Without any limit there is nothing to set per joint: the selector is hidden and the fields
  // are every joint's.
  const bool anyLimit = !values.torqueLimits.empty() || !values.speedLimits.empty();
  joints->setVisible(anyLimit);
  if (impl_->limitJoint >= values.links || !anyLimit) impl_->limitJoint = -1;
  if (joints->count() != values.links + 1) {
    const QSignalBlocker block(joints);
    joints->clear();
    joints->addItem(tr("All joints"), -1);
    for (int k = 0; k < values.links; ++k) joints->addItem(tr("Joint %1").arg(k + 1), k);
  }
  {
    const QSignalBlocker block(joints);
    joints->setCurrentIndex(impl_->limitJoint + 1);
  }
  const int k = impl_->limitJoint;
  // Shows one limit field: every joint's (joint 1's when they differ) or joint k's; "none" is the
  // all-joints field's 0 (ideal motors); a joint's field is off while the arm has no such limit.
  const auto field = [&](const char* key, double every, const std::vector<double>& each, const QString& noneTip) {
    auto* box = static_cast<QDoubleSpinBox*>(impl_->editors.value(QLatin1String(key)));
    const bool oneJoint = k >= 0;
    const bool none = oneJoint ? static_cast<std::size_t>(k) >= each.size() : each.empty();
    box->setSpecialValueText(oneJoint && !none ? QString() : tr("none"));
    setDouble(box, oneJoint && !none ? each[static_cast<std::size_t>(k)] : every);
    box->setProperty("shown", box->value());
    const bool off = oneJoint && none;
    box->setReadOnly(off);
    box->setEnabled(!off);
    const bool differ = !none && std::any_of(each.begin(), each.end(), [&](double v) { return v != each.front(); });
    box->setToolTip(off ? noneTip
                    : oneJoint ? tr("Joint %1's limit; the other joints keep theirs").arg(k + 1)
                    : differ   ? tr("The joints' limits differ: joint 1's shown; a value here sets every joint")
                               : QString());
  };
  field("/arm/torque_limit", values.torqueLimit, values.torqueLimits,
        tr("No torque limit: choose All joints and set one for every joint first"));
  field("/arm/speed_limit", values.speedLimit, values.speedLimits,
        tr("No speed limit: choose All joints and set one for every joint first"));
}

void PropertiesPanel::setSpectralRadius(std::optional<double> rho, double dt, double duration) {
  QLabel* label = impl_->stability;
  if (!rho || !std::isfinite(*rho)) {
    label->setText(QStringLiteral("—"));
    label->setStyleSheet(QString());
    return;
  }
  // Enough digits to see which side of 1 (engine/sim/stability_estimate.hpp).
  const StabilityLabel verdict = classifyStability(*rho);
  const QString value = QString::fromStdString(formatSpectralRadius(*rho));
  // alarm only when errors double within the run (widgets/error_growth.hpp)
  const bool unstable = verdict == StabilityLabel::Unstable;
  const bool alarming = unstable && errorsDoubleWithin(*rho, dt, duration);
  switch (verdict) {
    case StabilityLabel::Stable: label->setText(tr("ρ = %1 — stable").arg(value)); break;
    case StabilityLabel::Marginal:
      label->setText(tr("ρ = %1 — marginal: errors neither grow nor decay").arg(value));
      break;
    case StabilityLabel::Unstable:
      label->setText(tr("ρ = %1 — unstable: errors double in %2 of simulated time")
                         .arg(value, formatSimulatedTime(errorDoublingTime(*rho, dt))));
      break;
  }
  label->setWordWrap(true);
  const ViewPalette pal = viewPaletteFor(palette());
  const QColor colour = alarming ? pal.contact : unstable ? pal.emphasised(pal.pd, 140) : pal.emphasised(pal.feedforward, 130);
  label->setStyleSheet(QStringLiteral("QLabel { color: %1; font-weight: %2; }")
                           .arg(colour.name(), alarming ? QStringLiteral("bold") : QStringLiteral("normal")));
}

void PropertiesPanel::setObstacle(int index, const Obstacle& obstacle) {
  if (index < 0) {
    clearObstacle();
    return;
  }
  impl_->obstacleIndex = index;
  impl_->obstacle = obstacle;
  impl_->obstacleGroup->setTitle(tr("Obstacle %1").arg(index + 1));
  {
    const QSignalBlocker block(impl_->obstacleName);
    impl_->obstacleName->setText(QString::fromStdString(obstacle.name));
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  const bool circle = std::holds_alternative<CircleObstacle>(obstacle.shape);
  const bool box = std::holds_alternative<BoxObstacle>(obstacle.shape);
  if (const auto* o = std::get_if<CircleObstacle>(&obstacle.shape)) {
    c = o->center;
    setDouble(impl_->radius, o->radius);
    impl_->obstacleType->setText(tr("circle"));
  } else if (const auto* o = std::get_if<BoxObstacle>(&obstacle.shape)) {
    c = o->center;
    setDouble(impl_->width, o->size.x());
    setDouble(impl_->height, o->size.y());
    // degrees to 12 significant digits, so that π/6 shows as 30
    impl_->shownDegrees = QString::number(o->angle * 180.0 / kPi, 'g', 12).toDouble();
    setDouble(impl_->angle, impl_->shownDegrees);
    impl_->obstacleType->setText(tr("box"));
  } else if (const auto* o = std::get_if<PolygonObstacle>(&obstacle.shape)) {
    for (const auto& p : o->points) c += p;
    if (!o->points.empty()) c /= static_cast<double>(o->points.size());
    impl_->obstacleType->setText(tr("polygon, %1 vertices").arg(o->points.size()));
  }
  setDouble(impl_->centerX, c.x());
  setDouble(impl_->centerY, c.y());
  impl_->obstacleForm->setRowVisible(impl_->radius, circle);
  impl_->obstacleForm->setRowVisible(impl_->width, box);
  impl_->obstacleForm->setRowVisible(impl_->height, box);
  impl_->obstacleForm->setRowVisible(impl_->angle, box);
  impl_->obstacleGroup->setVisible(true);
}

void PropertiesPanel::clearObstacle() {
  impl_->obstacleIndex = -1;
  impl_->obstacleGroup->setVisible(false);
}

void PropertiesPanel::setWaypoint(int k, const Posture& lambda) {
  if (k < 0) {
    clearWaypoint();
    return;
  }
  impl_->waypointIndex = k;
  impl_->waypoint = lambda;
  impl_->waypointGroup->setTitle(tr("Waypoint %1").arg(k + 1));
  for (int c = 0; c < 3; ++c) setDouble(impl_->waypointBoxes[static_cast<std::size_t>(c)], lambda[c]);
  impl_->waypointGroup->setVisible(true);
}

void PropertiesPanel::clearWaypoint() {
  impl_->waypointIndex = -1;
  impl_->waypointGroup->setVisible(false);
}

QWidget* PropertiesPanel::editorFor(const QString& key) const { return impl_->editors.value(key, nullptr); }

}  // namespace posturelab::widgets
