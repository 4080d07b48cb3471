// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workbench's Qt resources (icons, the built-in paper scene, the user guide's pages and
/// pictures) live in a static library, so they have to be registered explicitly before the
/// first ":/…" path is used.

namespace posturelab::gui {

/// Registers resources/posturelab.qrc and the user guide's resources once; cheap to call again.
void ensureResources();

}  // namespace posturelab::gui
