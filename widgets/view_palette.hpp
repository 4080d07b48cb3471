#pragma once
/// @file
/// Colours shared by every PostureLab view, so the arm, ghosts and obstacles look alike
/// in the workspace, the posture space and the plots.

#include <QColor>

namespace posturelab::widgets {

/// The workbench's colour scheme.
struct ViewPalette {
  QColor background{250, 250, 252};
  QColor grid{225, 228, 234};
  QColor arm{31, 119, 180};
  QColor desiredGhost{31, 119, 180, 70};
  QColor curve{255, 127, 14};
  QColor obstacle{120, 124, 132};
  QColor contact{214, 39, 40};
  QColor feedforward{44, 160, 44};
  QColor pd{255, 127, 14};
  QColor openLoop{214, 39, 40};
  QColor computedTorque{148, 103, 189};
};

/// The palette in use.
const ViewPalette& viewPalette();

}  // namespace posturelab::widgets
