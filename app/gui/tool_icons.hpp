// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The toolbar's icons, drawn at run time in the views' palette (no image files to keep in step
/// with the colours).

#include <QIcon>

namespace posturelab::gui {

/// The icons the workbench draws itself.
enum class ToolIcon { AddCircle, AddBox, AddPolygon, Delete, Duplicate, Compare, Fit, PlanToTip };

/// A crisp icon (16 to 48 px) for `kind`.
QIcon toolIcon(ToolIcon kind);

}  // namespace posturelab::gui
