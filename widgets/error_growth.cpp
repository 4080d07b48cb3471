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

namespace {

/// This file's translation context: lupdate reads a qualified Tr::tr("…") as a text of it.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(posturelab::widgets::ErrorGrowth)
};

}  // namespace

QString formatSimulatedTime(double seconds) {
  if (!std::isfinite(seconds)) return Tr::tr("never");
  constexpr double kMinute = 60.0, kHour = 3600.0, kDay = 86400.0, kYear = 365.25 * kDay;
  const auto in = [](double value, const QString& unit) { return QStringLiteral("%1 %2").arg(value, 0, 'g', 2).arg(unit); };
  if (seconds >= kYear) return in(seconds / kYear, Tr::tr("years"));
  if (seconds >= kDay) return in(seconds / kDay, Tr::tr("days"));
  if (seconds >= kHour) return in(seconds / kHour, Tr::tr("h"));
  if (seconds >= kMinute) return in(seconds / kMinute, Tr::tr("min"));
  if (seconds >= 1.0) return in(seconds, Tr::tr("s"));
  return in(seconds * 1e3, Tr::tr("ms"));
}

}  // namespace posturelab::widgets
