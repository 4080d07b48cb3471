// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A QDoubleSpinBox for physical quantities of any size: it shows a value with the fewest
/// significant digits that give the same double back (1e-05, 0.08, 4), in scientific notation
/// outside [1e-4, 1e6), with the locale's decimal point; it takes what the user types in
/// either notation (0.000005 or 5e-6) in that locale. Showing and reading back a value is
/// exact, so that focus in and out without typing never changes it.

#include <QDoubleSpinBox>

namespace posturelab::widgets {

/// See the file comment. Range, step and suffix as in QDoubleSpinBox; decimals are not a
/// display setting here (the box keeps every digit of a double).
class NumberSpinBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  explicit NumberSpinBox(QWidget* parent = nullptr);

  QString textFromValue(double value) const override;
  double valueFromText(const QString& text) const override;
  QValidator::State validate(QString& input, int& pos) const override;
  void fixup(QString& input) const override;

 private:
  /// `text` without the prefix, the suffix and surrounding spaces.
  QString number(const QString& text) const;
};

/// `value` as NumberSpinBox shows it in `locale`: the shortest exact digits, fixed notation for
/// 0 and 1e-4 ≤ |value| < 1e6, scientific otherwise; no group separators.
QString formatNumber(double value, const QLocale& locale);

}  // namespace posturelab::widgets
