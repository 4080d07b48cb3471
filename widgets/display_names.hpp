// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The engine's display names of its settings ("Feedforward", "Runge–Kutta 4", …, see
/// posturelab/model/simulation_settings.hpp: displayName) and its stability labels ("stable",
/// "marginal", "unstable") in the user's language. The engine stays English and Qt-free; every
/// window text made of one of these names goes through displayText, whose translation context
/// "posturelab::DisplayName" lists them all (display_names.cpp) for lupdate.

#include <QString>

#include <string_view>

namespace posturelab::widgets {

/// `engineName` (one of the engine's display names or stability labels, UTF-8) translated
/// into the installed language; `engineName` itself when there is no translation.
QString displayText(std::string_view engineName);

}  // namespace posturelab::widgets
