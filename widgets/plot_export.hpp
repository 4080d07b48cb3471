// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing a QCustomPlot to PNG, PDF or SVG at a chosen size and resolution, atomically.
/// Sizes are logical pixels at 96 per inch (the unit the plots are laid out and their fonts
/// sized in); the resolution decides the PNG's pixel count and the vector files' physical size.

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>
#include <string_view>
#include <variant>

#include "posturelab/core/result.hpp"
#include "widgets/atomic_save.hpp"

class QCustomPlot;

namespace posturelab::widgets {

/// Output file formats.
enum class PlotFormat { Png, Pdf, Svg };

/// "png", "pdf", "svg" (also the file name suffix).
QString toSuffix(PlotFormat format);
/// The format named by `name` ("png", "pdf", "svg", any case); nullopt otherwise.
std::optional<PlotFormat> plotFormatFromName(std::string_view name);

/// Logical pixels per inch: the plots' layout unit.
inline constexpr double kLogicalDotsPerInch = 96.0;

/// Size and resolution of an exported plot.
struct PlotExportOptions {
  int width = 1000;   ///< layout width [logical px], 100…10000
  int height = 600;   ///< layout height [logical px], 100…10000
  /// Resolution [dots per inch], 48…1200, PNG only: width·dpi/96 × height·dpi/96 pixels (lines
  /// and text scale with it), dpi in the file's header. PDF and SVG are vector: their page is
  /// width/96 × height/96 inches whatever the resolution.
  double dotsPerInch = kLogicalDotsPerInch;
  QString title;  ///< document title (PDF, SVG metadata); may be empty
};

/// Why `options` cannot be used (a size or resolution out of range), or nothing.
std::optional<std::string> checkExportOptions(const PlotExportOptions& options);

/// `plot` laid out at the requested size and encoded in `format`. Leaves the widget's own
/// size and view as they were. GUI thread only (QCustomPlot is a widget).
Result<QByteArray> renderPlot(QCustomPlot& plot, PlotFormat format,
                              const PlotExportOptions& options);

}  // namespace posturelab::widgets
