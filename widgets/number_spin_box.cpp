// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/number_spin_box.hpp"

#include <QLineEdit>
#include <QLocale>

#include <cmath>

namespace posturelab::widgets {
namespace {

/// QDoubleSpinBox rounds every value to its decimals (QString::number(v, 'f', d)); at the
/// largest count it allows (DBL_MAX_10_EXP + DBL_DIG) that decimal expansion is exact for
/// every normal double, so the rounding gives the same double back.
constexpr int kAllDecimals = 323;

/// The lower and upper end of the fixed-notation band of formatNumber.
constexpr double kFixedFrom = 1e-4;
constexpr double kFixedTo = 1e6;

/// `locale` that neither writes nor reads group separators ("1.5" is not 15 in German).
QLocale withoutGroups(QLocale locale) {
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator | QLocale::RejectGroupSeparator);
  return locale;
}

}  // namespace

QString formatNumber(double value, const QLocale& locale) {
  const QLocale plain = withoutGroups(locale);
  const double magnitude = std::abs(value);
  const bool fixed = magnitude == 0.0 || (magnitude >= kFixedFrom && magnitude < kFixedTo);
  return plain.toString(value, fixed ? 'f' : 'e', QLocale::FloatingPointShortest);
}

NumberSpinBox::NumberSpinBox(QWidget* parent) : QDoubleSpinBox(parent) { setDecimals(kAllDecimals); }

QString NumberSpinBox::textFromValue(double value) const { return formatNumber(value, locale()); }

QString NumberSpinBox::number(const QString& text) const {
  QString core = text;
  if (!prefix().isEmpty() && core.startsWith(prefix())) core.remove(0, prefix().size());
  const QString trailing = suffix().trimmed();
  core = core.trimmed();
  if (!trailing.isEmpty() && core.endsWith(trailing)) core.chop(trailing.size());
  return core.trimmed();
}

double NumberSpinBox::valueFromText(const QString& text) const {
  // the minimum's word ("none" for a limit that is not set) reads back as the minimum
  if (!specialValueText().isEmpty() && text == specialValueText()) return minimum();
  bool ok = false;
  const double value = withoutGroups(locale()).toDouble(number(text), &ok);
  // C-locale digits are understood in every locale: files and other programs write them
  if (!ok) return QLocale::c().toDouble(number(text), &ok);
  return ok ? value : this->value();
}

QValidator::State NumberSpinBox::validate(QString& input, int& /*pos*/) const {
  if (!specialValueText().isEmpty() && input == specialValueText()) return QValidator::Acceptable;
  const QString core = number(input);
  if (core.isEmpty()) return QValidator::Intermediate;
  bool ok = false;
  double value = withoutGroups(locale()).toDouble(core, &ok);
  if (!ok) value = QLocale::c().toDouble(core, &ok);
  if (ok && std::isfinite(value)) return value >= minimum() && value <= maximum() ? QValidator::Acceptable
                                                                                   : QValidator::Intermediate;
  // a number being typed: sign, digits, one decimal point, an exponent mark and its sign
  const QLocale plain = withoutGroups(locale());
  const QString allowed = QStringLiteral("0123456789+-eE") + plain.decimalPoint() + QLatin1Char('.') +
                          plain.negativeSign() + plain.exponential();
  for (const QChar c : core)
    if (!allowed.contains(c)) return QValidator::Invalid;
  return QValidator::Intermediate;
}

void NumberSpinBox::fixup(QString& input) const {
  // an unfinished or out-of-range entry falls back to the value shown before it
  input = prefix() + textFromValue(value()) + suffix();
}

}  // namespace posturelab::widgets
