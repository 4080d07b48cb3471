// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Colours shared by every PostureLab view, so the arm, ghosts and obstacles look alike
/// in the workspace, the posture space and the plots. The neutral colours (background, grid,
/// axes, text, fills) come from the widget's QPalette, so a dark desktop gives dark views; the
/// hues (arm, curve, controllers, contact) stay, brightened where a dark background needs it.

#include <QColor>
#include <QPalette>
#include <QString>

#include <functional>
#include <optional>

#include "posturelab/model/simulation_settings.hpp"

class QWidget;

namespace posturelab::widgets {

/// The workbench's colour scheme. Default-constructed: the light scheme.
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
  QColor paper{255, 255, 255};       ///< fill of handles, joint dots and hollow markers
  QColor legendFill{255, 255, 255, 215};  ///< translucent box behind legends and labels
  QColor cursor{40, 40, 40, 160};    ///< the plots' time cursor
  QColor bannerFill{255, 236, 236, 240};  ///< behind the divergence banner
  bool dark = false;                 ///< the background is darker than the text

  /// `colour` with more contrast against the background: darker on light, lighter on dark
  /// (`factor` as in QColor::darker, 100 = unchanged).
  QColor emphasised(const QColor& colour, int factor = 140) const {
    return dark ? colour.lighter(factor) : colour.darker(factor);
  }
};

/// The scheme for `palette`: neutrals mixed from its Base (background) and Text colours.
ViewPalette viewPaletteFor(const QPalette& palette);

/// The scheme for the application's palette (the light scheme without a QGuiApplication).
/// Only on the GUI thread; workers take a ViewPalette copied into their data.
ViewPalette viewPalette();

/// True if `palette`'s Base is darker than its Text.
bool isDarkPalette(const QPalette& palette);

/// A dark palette for the Fusion style (`posturelab --palette dark`, and the tests).
QPalette darkPalette();

/// Calls `apply` whenever `widget`'s palette or style changes (QEvent::PaletteChange,
/// ApplicationPaletteChange, StyleChange). `apply` runs on the GUI thread, after the change.
void followPalette(QWidget* widget, std::function<void()> apply);

/// The colour of a controller; `neutral` for none.
QColor controllerColor(std::optional<ControllerType> controller);

/// A distinct colour for joint i (0-based), cycling through ten hues.
QColor jointColor(int joint);

}  // namespace posturelab::widgets
