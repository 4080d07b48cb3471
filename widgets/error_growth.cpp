// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/error_growth.hpp"

#include <QCoreApplication>

#include <cmath>
#include <limits>
#include <numbers>

namespace posturelab::widgets {

double errorDoublingTime(double rho, double dt) {
  if (!std::isfinite(rho) || !(rho > 1.0)) return std::numeric_limits<double>::infinity();
  // ln ρ as log1p(ρ − 1): ρ − 1 is exact for ρ near 1, log(ρ) would lose its digits
  return dt * std::numbers::ln2 / std::log1p(rho - 1.0);
}

bool errorsDoubleWithin(double rho, double dt, double duration) { return errorDoublingTime(rho, dt) <= duration; }

QString formatSimulatedTime(double seconds) {
  const auto tr = [](const char* text) { return QCoreApplication::translate("posturelab::widgets::ErrorGrowth", text); };
  if (!std::isfinite(seconds)) return tr("never");
  constexpr double kMinute = 60.0, kHour = 3600.0, kDay = 86400.0, kYear = 365.25 * kDay;
  const auto in = [](double value, const QString& unit) { return QStringLiteral("%1 %2").arg(value, 0, 'g', 2).arg(unit); };
  if (seconds >= kYear) return in(seconds / kYear, tr("years"));
  if (seconds >= kDay) return in(seconds / kDay, tr("days"));
  if (seconds >= kHour) return in(seconds / kHour, tr("h"));
  if (seconds >= kMinute) return in(seconds / kMinute, tr("min"));
  if (seconds >= 1.0) return in(seconds, tr("s"));
  return in(seconds * 1e3, tr("ms"));
}

}  // namespace posturelab::widgets
