// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The window in the desktop's language: the workbench's own translation (translations/*.ts,
/// built into the resources as :/i18n/posturelab_<language>.qm by cmake/Translations.cmake) and
/// Qt's (qtbase_<language>.qm from Qt's translations folder, Debian's qt6-translations-l10n:
/// the standard dialogs' buttons, the text fields' context menus). The CLI stays English.

#include <QLocale>
#include <QString>

class QCoreApplication;

namespace posturelab::gui {

/// What installTranslations found for a locale.
struct InstalledTranslations {
  bool posturelab = false;  ///< the workbench's own texts are translated
  bool qt = false;          ///< Qt's texts (qtbase) are translated
  QString language;         ///< the language of the workbench translation loaded (e.g. "de"), empty for English
};

/// Installs into `app` the translators for `locale`'s UI languages (QLocale::uiLanguages: on a
/// desktop QLocale::system(), which follows LANGUAGE, LC_ALL, LC_MESSAGES and LANG); English
/// (the source texts) when no translation matches. Called once by main() before the main window
/// is built, and by the translation tests the same way. The translators live as long as `app`.
InstalledTranslations installTranslations(QCoreApplication& app, const QLocale& locale = QLocale::system());

}  // namespace posturelab::gui
