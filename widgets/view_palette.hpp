// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Colours shared by every PostureLab view, so the arm, ghosts and obstacles look alike
/// in the workspace, the posture space and the plots.

#include <QColor>
#include <QString>

namespace posturelab::widgets {

/// The workbench's colour scheme.
struct ViewPalette {
  QColor background{250, 250, 252};
  QColor grid{225, 228, 234};
  QColor gridMinor{238, 240, 244};
  QColor axis{170, 175, 186};
  QColor text{60, 64, 72};
  QColor arm{31, 119, 180};
  QColor armOutline{16, 62, 96};
  QColor desiredGhost{31, 119, 180, 70};
  QColor waypointGhost{148, 103, 189, 90};
  QColor curve{255, 127, 14};
  QColor desiredTrail{255, 127, 14, 200};
  QColor actualTrail{31, 119, 180, 200};
  QColor reach{150, 155, 165};
  QColor obstacle{120, 124, 132};
  QColor contact{214, 39, 40};
  QColor selection{0, 150, 136};
  QColor feedforward{44, 160, 44};
  QColor pd{255, 127, 14};
  QColor openLoop{214, 39, 40};
  QColor computedTorque{148, 103, 189};
  QColor neutral{90, 90, 90};
  QColor mapObstacle{120, 124, 132, 150};
  QColor mapSelfIntersecting{255, 187, 120, 150};
  QColor drawnTipPath{0, 150, 136};  ///< the tip path the user drew (Draw tip path)
};

/// The palette in use.
const ViewPalette& viewPalette();

/// The colour of a controller by its scene-file name ("feedforward", "pd", "open-loop",
/// "computed-torque"); `neutral` for any other name.
QColor controllerColor(const QString& controller);

/// A distinct colour for joint i (0-based), cycling through ten hues.
QColor jointColor(int joint);

}  // namespace posturelab::widgets
