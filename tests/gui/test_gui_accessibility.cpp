// SPDX-License-Identifier: GPL-3.0-or-later
// Accessible names and descriptions: every interactive widget of the main window (buttons,
// boxes, fields, sliders, tabs, the views and plots) has a non-empty accessible name — its own
// accessibleName, or what Qt's accessibility gives a screen reader (a button's text, a form
// field's buddy label) — and the views and plots describe themselves.
#include <QtTest>

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAccessible>
#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QTabBar>
#include <qcustomplot.h>

#include <memory>

#include "app/gui/main_window.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab::gui;

namespace {

constexpr int kIdleWait = 60000;

bool isInteractive(const QWidget* w) {
  // the editor inside a spin box or combo box speaks through its owner
  if (qobject_cast<const QAbstractSpinBox*>(w->parentWidget()) != nullptr ||
      qobject_cast<const QComboBox*>(w->parentWidget()) != nullptr)
    return false;
  return qobject_cast<const QAbstractButton*>(w) != nullptr || qobject_cast<const QAbstractSlider*>(w) != nullptr ||
         qobject_cast<const QAbstractSpinBox*>(w) != nullptr || qobject_cast<const QComboBox*>(w) != nullptr ||
         qobject_cast<const QLineEdit*>(w) != nullptr ||
         qobject_cast<const QTabBar*>(w) != nullptr || qobject_cast<const QCustomPlot*>(w) != nullptr ||
         w->focusPolicy() != Qt::NoFocus;
}

/// What a screen reader announces for `w`.
QString spokenName(QWidget* w) {
  if (!w->accessibleName().isEmpty()) return w->accessibleName();
  QAccessibleInterface* face = QAccessible::queryAccessibleInterface(w);
  return face != nullptr ? face->text(QAccessible::Name) : QString();
}

QString describe(const QWidget* w) {
  QStringList chain;
  int depth = 0;
  for (const QObject* o = w; o != nullptr && depth < 4; o = o->parent(), ++depth)
    chain << QStringLiteral("%1(%2)").arg(o->metaObject()->className(), o->objectName());
  if (const auto* box = qobject_cast<const QComboBox*>(w)) chain << "items: " + box->itemText(0);
  if (const auto* b = qobject_cast<const QAbstractButton*>(w)) chain << "text: " + b->text() + " tip: " + b->toolTip();
  return chain.join(QStringLiteral(" < "));
}

}  // namespace

class TestGuiAccessibility : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_accessibility"));
    window_ = posturelab::testing::startupWindow(QSize(1280, 720), kIdleWait);
    QVERIFY(window_ != nullptr);
  }

  void cleanupTestCase() { window_.reset(); }

  void everyInteractiveWidgetHasAName() {
    QStringList nameless;
    int checked = 0;
    for (QWidget* w : window_->findChildren<QWidget*>()) {
      if (!isInteractive(w)) continue;
      ++checked;
      if (spokenName(w).trimmed().isEmpty()) {
        nameless << describe(w);
        qWarning().noquote() << "no accessible name:" << describe(w);
      }
    }
    QVERIFY2(nameless.isEmpty(), qPrintable(QString::number(nameless.size()) + " without a name:\n" + nameless.join('\n')));
    QVERIFY2(checked >= 40, qPrintable(QString::number(checked)));
  }

  void viewsAndPlotsHaveOwnNamesAndDescriptions() {
    for (const char* name : {"workspaceView", "postureSpaceView", "torquePlot", "errorPlot", "propertiesPanel",
                             "transportBar", "stabilityView"}) {
      auto* w = window_->findChild<QWidget*>(name);
      QVERIFY2(w != nullptr, name);
      QVERIFY2(!w->accessibleName().isEmpty(), name);
      QVERIFY2(!w->accessibleDescription().isEmpty(), name);
    }
  }

 private:
  posturelab::testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiAccessibility)
#include "test_gui_accessibility.moc"
