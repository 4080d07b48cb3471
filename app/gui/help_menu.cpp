// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/help_menu.hpp"

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <nlohmann/json.hpp>
#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QStyle>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include "app/gui/user_guide_browser.hpp"

#include <algorithm>

namespace posturelab::gui {
namespace {

/// The title of the method's paper, the only bibliographic datum its text gives.
const QString kPaperTitle = QStringLiteral("Dynamic Control of Curve-constrained Hyper-Redundant Manipulators");

/// A dialog with `content` above a Close button; deleted when closed.
QDialog* makeDialog(QWidget* parent, const QString& name, const QString& title, QWidget* content,
                    QSize size) {
  auto* dialog = new QDialog(parent);
  dialog->setObjectName(name);
  dialog->setWindowTitle(title);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  auto* layout = new QVBoxLayout(dialog);
  content->setParent(dialog);
  layout->addWidget(content, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
  layout->addWidget(buttons);
  dialog->resize(size);
  return dialog;
}

QString withoutMnemonic(QString text) {
  text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
  return text.replace(QStringLiteral("&&"), QStringLiteral("&")).remove(QStringLiteral("…"));
}

}  // namespace

HelpMenu::HelpMenu(QMainWindow* window) : QObject(window), window_(window) {
  menu_ = window->menuBar()->addMenu(tr("&Help"));
  menu_->setObjectName("helpMenu");

  userGuideAction_ = menu_->addAction(tr("&User guide"), this, &HelpMenu::showUserGuide);
  userGuideAction_->setObjectName("userGuideAction");
  shortcutsAction_ = menu_->addAction(tr("&Keyboard shortcuts"), this, &HelpMenu::showShortcuts);
  shortcutsAction_->setObjectName("shortcutsAction");
  shortcutsAction_->setShortcut(QKeySequence::HelpContents);  // F1
  menu_->addSeparator();
  aboutAction_ = menu_->addAction(tr("&About PostureLab"), this, &HelpMenu::showAbout);
  aboutAction_->setObjectName("aboutAction");
  aboutAction_->setMenuRole(QAction::AboutRole);
  aboutQtAction_ = menu_->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
  aboutQtAction_->setObjectName("aboutQtAction");
  aboutQtAction_->setMenuRole(QAction::AboutQtRole);
}

QList<QPair<QString, QString>> HelpMenu::shortcutRows(const QMainWindow* window) {
  QList<QPair<QString, QString>> rows;
  QStringList seen;
  for (const QAction* action : window->findChildren<QAction*>()) {
    if (action->shortcuts().isEmpty() || action->text().isEmpty()) continue;
    QStringList keys;
    for (const QKeySequence& key : action->shortcuts()) keys << key.toString(QKeySequence::NativeText);
    const QString what = withoutMnemonic(action->text());
    const QString row = what + keys.join(QStringLiteral(", "));
    if (seen.contains(row)) continue;  // an action shown in a menu and a toolbar
    seen << row;
    rows.append({what, keys.join(QStringLiteral(", "))});
  }
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return a.first.compare(b.first, Qt::CaseInsensitive) < 0;
  });
  // What the views do with the mouse and keys that no action carries.
  const QList<QPair<QString, QString>> gestures = {
      {tr("Workspace: move an obstacle or a handle"), tr("Drag")},
      {tr("Workspace: move the selected waypoint's tip (α0 held)"), tr("Drag the tip handle")},
      {tr("Workspace: swing α0, tip held (the redundancy)"), tr("Shift+Drag the tip handle")},
      {tr("Workspace and posture space: zoom"), tr("Mouse wheel")},
      {tr("Posture space: add a waypoint"), tr("Double-click")},
      {tr("Posture space: move a waypoint"), tr("Drag")},
      {tr("Posture space: reorder waypoints"), tr("Right-click")},
      {tr("Timeline: seek"), tr("Click or drag")},
  };
  rows.append(gestures);
  return rows;
}

QString HelpMenu::aboutText() {
  const QString libraries =
      QStringLiteral("Qt %1, QCustomPlot %2, Eigen %3.%4.%5, Boost %6, Box2D %7, OMPL %8, "
                     "nlohmann-json %9.%10.%11, CLI11 %12")
          .arg(QString::fromLatin1(qVersion()), QStringLiteral(QCUSTOMPLOT_VERSION_STR))
          .arg(EIGEN_WORLD_VERSION)
          .arg(EIGEN_MAJOR_VERSION)
          .arg(EIGEN_MINOR_VERSION)
          .arg(QString::fromLatin1(BOOST_LIB_VERSION).replace('_', '.'),
               QStringLiteral(POSTURELAB_BOX2D_VERSION), QStringLiteral(POSTURELAB_OMPL_VERSION))
          .arg(NLOHMANN_JSON_VERSION_MAJOR)
          .arg(NLOHMANN_JSON_VERSION_MINOR)
          .arg(NLOHMANN_JSON_VERSION_PATCH)
          .arg(QStringLiteral(CLI11_VERSION));
  return tr("<h2>PostureLab %1</h2>"
            "<p>A workbench for curve-constrained hyper-redundant manipulators: planar arms of "
            "many links whose posture lies on a serpenoid curve, λ = (a1, a2, α0).</p>"
            "<p><b>Method:</b> the posture space, the parameterized dynamics and the "
            "posture-space path-tracking feedforward controller (eq. 13–15) of the paper cited "
            "below, with PD, open-loop and computed-torque control for comparison.</p>"
            "<p><b>Paper:</b> %3</p>"
            "<p><b>License:</b> GPL-3.0-or-later. PostureLab is free software: you can "
            "redistribute it and/or modify it under the terms of the GNU General Public License "
            "as published by the Free Software Foundation, either version 3 of the License, or "
            "(at your option) any later version. It comes with ABSOLUTELY NO WARRANTY.</p>"
            "<p><b>Built with:</b> %2.</p>")
      .arg(QStringLiteral(POSTURELAB_VERSION), libraries.toHtmlEscaped(),
           paperCitation().toHtmlEscaped().replace(kPaperTitle, QStringLiteral("<i>%1</i>").arg(kPaperTitle)));
}

QString HelpMenu::paperCitation() {
  return QStringLiteral("%1. The copy of the paper that PostureLab follows gives no authors, venue, "
                        "year, pages or DOI.")
      .arg(kPaperTitle);
}

template <class Make>
void HelpMenu::showOnce(QDialog*& dialog, Make make) {
  if (dialog == nullptr) {
    dialog = make();
    connect(dialog, &QObject::destroyed, this, [&dialog] { dialog = nullptr; });
  }
  dialog->show();
  dialog->raise();
  dialog->activateWindow();
}

void HelpMenu::showUserGuide() {
  showOnce(userGuide_, [this] {
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* navigation = new QToolBar(content);
    navigation->setObjectName("userGuideNavigation");
    navigation->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    auto* browser = new UserGuideBrowser(content);
    browser->setObjectName("userGuideText");
    browser->setAccessibleName(tr("User guide"));
    const QStyle* style = content->style();
    QAction* back = navigation->addAction(style->standardIcon(QStyle::SP_ArrowBack), tr("Back"), browser,
                                          &QTextBrowser::backward);
    back->setObjectName("userGuideBackAction");
    back->setShortcut(QKeySequence::Back);
    QAction* forward = navigation->addAction(style->standardIcon(QStyle::SP_ArrowForward), tr("Forward"),
                                             browser, &QTextBrowser::forward);
    forward->setObjectName("userGuideForwardAction");
    forward->setShortcut(QKeySequence::Forward);
    QAction* home = navigation->addAction(style->standardIcon(QStyle::SP_DirHomeIcon), tr("Home"), browser,
                                          &QTextBrowser::home);
    home->setObjectName("userGuideHomeAction");
    home->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Home));
    back->setEnabled(browser->isBackwardAvailable());
    forward->setEnabled(browser->isForwardAvailable());
    connect(browser, &QTextBrowser::backwardAvailable, back, &QAction::setEnabled);
    connect(browser, &QTextBrowser::forwardAvailable, forward, &QAction::setEnabled);
    layout->addWidget(navigation);
    layout->addWidget(browser, 1);
    QDialog* dialog = makeDialog(window_, "userGuideDialog", tr("PostureLab — User guide"), content, {800, 620});
    const auto showTitle = [dialog, browser] {
      dialog->setWindowTitle(tr("PostureLab — User guide — %1").arg(browser->pageTitle()));
    };
    connect(browser, &QTextBrowser::sourceChanged, dialog, showTitle);
    showTitle();
    return dialog;
  });
}

void HelpMenu::showShortcuts() {
  showOnce(shortcuts_, [this] {
    const auto rows = shortcutRows(window_);
    auto* table = new QTableWidget(static_cast<int>(rows.size()), 2);
    table->setObjectName("shortcutsTable");
    table->setHorizontalHeaderLabels({tr("What"), tr("Keys")});
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    for (int r = 0; r < rows.size(); ++r) {
      table->setItem(r, 0, new QTableWidgetItem(rows[r].first));
      table->setItem(r, 1, new QTableWidgetItem(rows[r].second));
    }
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    table->setAccessibleName(tr("Keyboard shortcuts"));
    return makeDialog(window_, "shortcutsDialog", tr("PostureLab — Keyboard shortcuts"), table, {560, 620});
  });
}

void HelpMenu::showAbout() {
  showOnce(about_, [this] {
    auto* label = new QLabel(aboutText());
    label->setObjectName("aboutText");
    label->setWordWrap(true);
    label->setTextFormat(Qt::RichText);
    label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    label->setTextInteractionFlags(Qt::TextBrowserInteraction);
    return makeDialog(window_, "aboutDialog", tr("About PostureLab"), label, {560, 440});
  });
}

}  // namespace posturelab::gui
