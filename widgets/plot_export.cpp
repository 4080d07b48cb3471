// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/plot_export.hpp"

#include <QBuffer>
#include <QDir>
#include <QImage>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <qcustomplot.h>

#include <cmath>

namespace posturelab::widgets {
namespace {

constexpr int kMinimumSide = 100;
constexpr int kMaximumSide = 10000;
constexpr double kMinimumDotsPerInch = 48.0;
constexpr double kMaximumDotsPerInch = 1200.0;
/// Largest PNG we agree to allocate [pixels] (≈ 400 MB of ARGB32).
constexpr double kMaximumPngPixels = 1.0e8;
constexpr double kMetresPerInch = 0.0254;

Result<QByteArray> renderPng(QCustomPlot& plot, const PlotExportOptions& options) {
  // scale = dpi / 96: the plot is laid out at width × height logical px and painted with a
  // scaled painter, so lines and text grow with the resolution instead of shrinking.
  const double scale = options.dotsPerInch / kLogicalDotsPerInch;
  QImage image = plot.toPixmap(options.width, options.height, scale).toImage();
  if (image.isNull()) return fail("could not render the plot into an image");
  const int dotsPerMetre = static_cast<int>(std::lround(options.dotsPerInch / kMetresPerInch));
  image.setDotsPerMeterX(dotsPerMetre);
  image.setDotsPerMeterY(dotsPerMetre);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return fail("the PNG encoder failed");
  return bytes;
}

/// Draws `plot` laid out at the options' size onto a vector `device` (PDF writer, SVG
/// generator) in logical pixels; false if the painter cannot start on it.
bool paintVector(QCustomPlot& plot, QPaintDevice& device, const PlotExportOptions& options) {
  QCPPainter painter;
  if (!painter.begin(&device)) return false;
  painter.setMode(QCPPainter::pmVectorized);
  painter.setMode(QCPPainter::pmNoCaching);
  plot.toPainter(&painter, options.width, options.height);
  painter.end();
  return true;
}

Result<QByteArray> renderPdf(QCustomPlot& plot, const PlotExportOptions& options) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QPdfWriter writer(&buffer);
    // At 96 dots per inch one device unit is one logical pixel, so the plot is drawn in the
    // same units (and with the same font sizes) as on screen; the page is w/96 × h/96 inches.
    writer.setResolution(static_cast<int>(kLogicalDotsPerInch));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    const QSizeF inches(options.width / kLogicalDotsPerInch, options.height / kLogicalDotsPerInch);
    writer.setPageSize(QPageSize(inches, QPageSize::Inch, QString(), QPageSize::ExactMatch));
    writer.setTitle(options.title);
    writer.setCreator(QStringLiteral("PostureLab"));
    if (!paintVector(plot, writer, options)) return fail("could not start the PDF writer");
  }
  if (bytes.isEmpty()) return fail("the PDF writer produced nothing");
  return bytes;
}

Result<QByteArray> renderSvg(QCustomPlot& plot, const PlotExportOptions& options) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    // user units = logical px at 96 per inch: fonts keep their on-screen size and the
    // document is width/96 × height/96 inches (written in mm); vector, so no pixel count
    generator.setResolution(static_cast<int>(kLogicalDotsPerInch));
    generator.setSize(QSize(options.width, options.height));
    generator.setViewBox(QRect(0, 0, options.width, options.height));
    generator.setTitle(options.title);
    generator.setDescription(QStringLiteral("PostureLab plot"));
    if (!paintVector(plot, generator, options)) return fail("could not start the SVG generator");
  }
  if (bytes.isEmpty()) return fail("the SVG generator produced nothing");
  return bytes;
}

}  // namespace

QString toSuffix(PlotFormat format) {
  switch (format) {
    case PlotFormat::Png: return QStringLiteral("png");
    case PlotFormat::Pdf: return QStringLiteral("pdf");
    case PlotFormat::Svg: return QStringLiteral("svg");
  }
  return {};
}

std::optional<PlotFormat> plotFormatFromName(std::string_view name) {
  const QString lower = QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())).toLower();
  for (PlotFormat format : {PlotFormat::Png, PlotFormat::Pdf, PlotFormat::Svg})
    if (lower == toSuffix(format)) return format;
  return std::nullopt;
}

std::optional<std::string> checkExportOptions(const PlotExportOptions& options) {
  auto side = [](int value) { return value >= kMinimumSide && value <= kMaximumSide; };
  if (!side(options.width) || !side(options.height))
    return "plot size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
           " is outside " + std::to_string(kMinimumSide) + "…" + std::to_string(kMaximumSide) +
           " px per side";
  if (!(options.dotsPerInch >= kMinimumDotsPerInch && options.dotsPerInch <= kMaximumDotsPerInch))
    return "plot resolution " + std::to_string(options.dotsPerInch) + " dpi is outside 48…1200 dpi";
  const double scale = options.dotsPerInch / kLogicalDotsPerInch;
  if (options.width * scale * options.height * scale > kMaximumPngPixels)
    return "plot of " + std::to_string(options.width) + "x" + std::to_string(options.height) +
           " px at " + std::to_string(static_cast<int>(options.dotsPerInch)) +
           " dpi would exceed 100 megapixels";
  return std::nullopt;
}

Result<QByteArray> renderPlot(QCustomPlot& plot, PlotFormat format,
                              const PlotExportOptions& options) {
  if (auto problem = checkExportOptions(options)) return fail(*problem);
  switch (format) {
    case PlotFormat::Png: return renderPng(plot, options);
    case PlotFormat::Pdf: return renderPdf(plot, options);
    case PlotFormat::Svg: return renderSvg(plot, options);
  }
  return fail("unknown plot format");
}

}  // namespace posturelab::widgets
