// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Properties panel's number fields as a user reaches them: found by the JSON pointer of
/// their key, typed into with real key events.

#include <QAbstractSpinBox>
#include <QTest>

#include "app/gui/main_window.hpp"
#include "widgets/number_spin_box.hpp"
#include "widgets/properties_panel.hpp"

namespace posturelab::testing {

/// The number field of `key` ("/controller/kv", "/arm/torque_limit"), or null.
inline widgets::NumberSpinBox* propertiesField(gui::MainWindow& window, const char* key) {
  return qobject_cast<widgets::NumberSpinBox*>(window.propertiesPanel()->editorFor(QLatin1String(key)));
}

/// Replaces the number in `box` by `text` as a user does: select all, type, Return.
inline void typeInto(QAbstractSpinBox* box, const QString& text) {
  box->setFocus(Qt::MouseFocusReason);
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Return);
}

}  // namespace posturelab::testing
