// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/display_names.hpp"

#include <QCoreApplication>

#include <string>

namespace posturelab::widgets {

namespace {

constexpr const char* kContext = "posturelab::DisplayName";

/// Every name the engine shows (engine/model/simulation_settings.cpp, engine/sim/
/// stability_estimate.cpp), for lupdate only: QT_TRANSLATE_NOOP marks a text without translating it.
[[maybe_unused]] constexpr const char* kEngineNames[] = {
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Feedforward"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "PD"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Open loop"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Computed torque"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Rigid body"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Box2D"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Explicit Euler"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Semi-implicit Euler"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Runge–Kutta 4"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Bang-bang"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Trapezoidal"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Quintic"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Time-optimal"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Cubic spline"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "Linear"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "stable"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "marginal"),
    QT_TRANSLATE_NOOP("posturelab::DisplayName", "unstable"),
};

}  // namespace

QString displayText(std::string_view engineName) {
  const std::string key(engineName);  // translate() wants a terminated string
  return QCoreApplication::translate(kContext, key.c_str());
}

}  // namespace posturelab::widgets
