#include "app/gui/resources.hpp"

#include <QtGlobal>

namespace {

// Q_INIT_RESOURCE must be expanded outside any namespace.
void initPostureLabResources() { Q_INIT_RESOURCE(posturelab); }

}  // namespace

namespace posturelab::gui {

void ensureResources() {
  static const bool registered = [] {
    initPostureLabResources();
    return true;
  }();
  (void)registered;
}

}  // namespace posturelab::gui
