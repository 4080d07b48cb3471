// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/plot_export.hpp"

#include <QBuffer>
#include <QDir>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <qcustomplot.h>

#include <cmath>
#include <utility>
#include <vector>

namespace posturelab::widgets {
namespace {

constexpr int kMinimumSide = 100;
constexpr int kMaximumSide = 10000;
constexpr double kMinimumDotsPerInch = 48.0;
constexpr double kMaximumDotsPerInch = 1200.0;
/// Largest PNG we agree to allocate [pixels] (≈ 400 MB of ARGB32).
constexpr double kMaximumPngPixels = 1.0e8;
constexpr double kMetresPerInch = 0.0254;

/// The PNG of a recorded plot (recorded in the image's pixels: preparePlot scales by dpi/96,
/// so lines and text grow with the resolution) played onto an image of the plot's background.
Result<QByteArray> finishPng(const PreparedPlot& prepared) {
  const PlotExportOptions& options = prepared.options;
  const double scale = options.dotsPerInch / kLogicalDotsPerInch;
  const QSize pixels(static_cast<int>(std::lround(options.width * scale)),
                     static_cast<int>(std::lround(options.height * scale)));
  QImage image(pixels, QImage::Format_ARGB32_Premultiplied);
  if (image.isNull()) return fail("could not allocate a " + std::to_string(pixels.width()) + "x" +
                                  std::to_string(pixels.height()) + " image for the plot");
  image.fill(prepared.background);
  {
    QPainter painter(&image);
    painter.drawPicture(0, 0, prepared.picture);
  }
  const int dotsPerMetre = static_cast<int>(std::lround(options.dotsPerInch / kMetresPerInch));
  image.setDotsPerMeterX(dotsPerMetre);
  image.setDotsPerMeterY(dotsPerMetre);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return fail("the PNG encoder failed");
  return bytes;
}

/// While alive, the plot's cosmetic pens (the curves' 1-device-pixel pens, widgets/curve_pen)
/// are ordinary 1-logical-px pens: a 300-dpi PNG draws them 3 px wide and a PDF or SVG
/// 1/96 inch wide, not as hairlines. (QCPPainter::pmNonCosmetic only widens 0-width pens.)
class ScaledCurvePens {
 public:
  explicit ScaledCurvePens(QCustomPlot& plot) {
    for (int k = 0; k < plot.plottableCount(); ++k) {
      QCPAbstractPlottable* plottable = plot.plottable(k);
      QPen pen = plottable->pen();
      if (!pen.isCosmetic()) continue;
      changed_.emplace_back(plottable, pen);
      pen.setCosmetic(false);
      plottable->setPen(pen);
    }
  }
  ~ScaledCurvePens() {
    for (auto& [plottable, pen] : changed_) plottable->setPen(pen);
  }
  ScaledCurvePens(const ScaledCurvePens&) = delete;
  ScaledCurvePens& operator=(const ScaledCurvePens&) = delete;

 private:
  std::vector<std::pair<QCPAbstractPlottable*, QPen>> changed_;
};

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

Result<PreparedPlot> preparePlot(QCustomPlot& plot, PlotFormat format, const PlotExportOptions& options) {
  if (auto problem = checkExportOptions(options)) return fail(*problem);
  const ScaledCurvePens scaledPens(plot);
  PreparedPlot prepared;
  prepared.format = format;
  prepared.options = options;
  switch (format) {
    case PlotFormat::Png: {
      // Recorded, not rasterised, in the image's pixels: drawn as QCustomPlot::toPixmap
      // draws (a painter scaled by dpi/96, 0-width pens widened when enlarging) but with no
      // text cache, so text stays text.
      QCPPainter painter;
      if (!painter.begin(&prepared.picture)) return fail("could not record the plot");
      painter.setMode(QCPPainter::pmNoCaching);
      const double scale = options.dotsPerInch / kLogicalDotsPerInch;
      if (scale > 1.0) painter.setMode(QCPPainter::pmNonCosmetic);
      painter.scale(scale, scale);
      plot.toPainter(&painter, options.width, options.height);
      painter.end();
      const QBrush background = plot.background();
      prepared.background = background.style() == Qt::SolidPattern ? background.color() : QColor(Qt::transparent);
      return prepared;
    }
    case PlotFormat::Pdf: {
      auto bytes = renderPdf(plot, options);
      if (!bytes) return bytes.failure();
      prepared.vectorBytes = std::move(*bytes);
      return prepared;
    }
    case PlotFormat::Svg: {
      auto bytes = renderSvg(plot, options);
      if (!bytes) return bytes.failure();
      prepared.vectorBytes = std::move(*bytes);
      return prepared;
    }
  }
  return fail("unknown plot format");
}

Result<QByteArray> finishPlot(const PreparedPlot& prepared) {
  if (prepared.format == PlotFormat::Png) return finishPng(prepared);
  return prepared.vectorBytes;
}

Result<QByteArray> renderPlot(QCustomPlot& plot, PlotFormat format,
                              const PlotExportOptions& options) {
  auto prepared = preparePlot(plot, format, options);
  if (!prepared) return prepared.failure();
  return finishPlot(*prepared);
}

}  // namespace posturelab::widgets
