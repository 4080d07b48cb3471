// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/resources.hpp"

#include <QtGlobal>

// Q_INIT_RESOURCE must be expanded outside any namespace (also an anonymous one).
static void initPostureLabResources() {
  Q_INIT_RESOURCE(posturelab);
  Q_INIT_RESOURCE(user_guide);  // cmake/UserGuideResources.cmake: README.md, LICENSE, docs/
  Q_INIT_RESOURCE(translations);  // cmake/Translations.cmake: the .qm of translations/*.ts
}

namespace posturelab::gui {

void ensureResources() {
  static const bool registered = [] {
    initPostureLabResources();
    return true;
  }();
  (void)registered;
}

}  // namespace posturelab::gui
