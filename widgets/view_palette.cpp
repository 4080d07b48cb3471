#include "widgets/view_palette.hpp"

namespace posturelab::widgets {

const ViewPalette& viewPalette() {
  static const ViewPalette palette;
  return palette;
}

}  // namespace posturelab::widgets
