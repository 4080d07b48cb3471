// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/translations.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

#include "app/gui/resources.hpp"

namespace posturelab::gui {

InstalledTranslations installTranslations(QCoreApplication& app, const QLocale& locale) {
  ensureResources();
  InstalledTranslations installed;
  // QTranslator::load(locale, …) tries each of locale.uiLanguages() in order, each from the most
  // to the least specific name (posturelab_de_DE, posturelab_de), and stops at the first found.
  auto* own = new QTranslator(&app);
  if (own->load(locale, QStringLiteral("posturelab"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
    app.installTranslator(own);
    installed.posturelab = true;
    installed.language = own->language();
  } else {
    delete own;
    return installed;  // English: Qt's own texts stay English too, not half a translation
  }
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    app.installTranslator(qt);
    installed.qt = true;
  } else {
    delete qt;
  }
  return installed;
}

}  // namespace posturelab::gui
