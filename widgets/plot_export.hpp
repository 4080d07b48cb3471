// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing a QCustomPlot to PNG, PDF or SVG at a chosen size and resolution, atomically.
/// Sizes are logical pixels at 96 per inch (the unit the plots are laid out and their fonts
/// sized in); the resolution decides the PNG's pixel count and the vector files' physical size.

#include <QByteArray>
#include <QColor>
#include <QPicture>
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

/// An exported plot between its two halves: what needs the widget (laying it out and drawing
/// it) is done, what does not (a PNG's rasterising at dpi/96 and its encoding — seconds for a
/// 300-dpi figure of many curves) is left for finishPlot on any thread.
struct PreparedPlot {
  PlotFormat format = PlotFormat::Png;
  PlotExportOptions options;
  /// PNG: the plot's paint commands in the image's pixels (layout size × dpi/96), text as
  /// text.
  QPicture picture;
  QColor background = Qt::white;  ///< PNG: the plot's background (transparent if none)
  QByteArray vectorBytes;         ///< PDF, SVG: the finished file (vector output is cheap)
};

/// The GUI-thread half of an export: `plot` laid out at the requested size and drawn (curves
/// with their on-screen 1-px cosmetic pens drawn 1 logical px wide, so they scale with the
/// resolution). Leaves the widget's own size, view and pens as they were. GUI thread only
/// (QCustomPlot is a widget).
Result<PreparedPlot> preparePlot(QCustomPlot& plot, PlotFormat format, const PlotExportOptions& options);

/// The other half: the file's bytes. Touches no widget; any thread.
Result<QByteArray> finishPlot(const PreparedPlot& prepared);

/// Both halves at once: `plot` laid out at the requested size and encoded in `format`. GUI
/// thread only.
Result<QByteArray> renderPlot(QCustomPlot& plot, PlotFormat format,
                              const PlotExportOptions& options);

}  // namespace posturelab::widgets
