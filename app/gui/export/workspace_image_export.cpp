// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/workspace_image_export.hpp"

#include <QCoreApplication>
#include <QPainter>
#include <QBuffer>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>

#include "widgets/atomic_save.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

namespace {

constexpr double kMetresPerInch = 0.0254;
/// The DPI QtSvg converts the file's width/height in mm back to pixels with (SVG Tiny's 90):
/// written at this resolution, the file's size reads back as the requested pixels.
constexpr int kSvgDpi = 90;

/// This file's translation context: lupdate reads a qualified Tr::tr("…") as a text of it.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(posturelab::gui::WorkspaceImageExport)
};

Failure writeFailure(const QString& path, const QString& reason) {
  return fail(QCoreApplication::translate("posturelab::gui::WorkspaceImageExport", "cannot write %1: %2")
                  .arg(path, reason)
                  .toStdString());
}

bool validSize(const QSize& size) {
  return size.width() >= 1 && size.height() >= 1 && size.width() <= kMaxExportSide &&
         size.height() <= kMaxExportSide;
}

}  // namespace

WorkspaceSnapshot snapshotOf(const widgets::WorkspaceView& view) {
  return {view.frame(), view.viewTransform(), view.font(), view.logicalDpiX()};
}

widgets::WorkspaceTransform exportTransform(const WorkspaceSnapshot& snapshot, const QSize& size,
                                            ExportView view) {
  const QSizeF target(size);
  if (view == ExportView::FitScene) return widgets::fitWorkspace(widgets::workspaceBounds(snapshot.frame), target);
  // same centre; s' = s·min(W'/W, H'/H) keeps the widget's visible area inside the target
  const QSizeF own = snapshot.view.size;
  const double zoom = std::min(target.width() / std::max(1.0, own.width()),
                               target.height() / std::max(1.0, own.height()));
  return {snapshot.view.centre, snapshot.view.pixelsPerMetre * zoom, target};
}

void paintWorkspaceImage(QImage& image, const WorkspaceSnapshot& snapshot, const widgets::WorkspaceTransform& view,
                         double scale) {
  // Text converts points at the widget's DPI while painting; the file then says DPI × scale,
  // so it prints at the widget's physical size.
  const int dotsPerMetre = static_cast<int>(std::lround(snapshot.logicalDpi / kMetresPerInch));
  image.setDotsPerMeterX(dotsPerMetre);
  image.setDotsPerMeterY(dotsPerMetre);
  {
    QPainter painter(&image);
    painter.scale(scale, scale);
    widgets::paintWorkspace(painter, snapshot.frame, view, snapshot.font);
  }
  const int fileDotsPerMetre = static_cast<int>(std::lround(snapshot.logicalDpi * scale / kMetresPerInch));
  image.setDotsPerMeterX(fileDotsPerMetre);
  image.setDotsPerMeterY(fileDotsPerMetre);
}

QImage renderWorkspaceImage(const WorkspaceSnapshot& snapshot, const widgets::WorkspaceTransform& view,
                            double scale) {
  const int width = std::max(1, static_cast<int>(std::lround(view.size.width() * scale)));
  const int height = std::max(1, static_cast<int>(std::lround(view.size.height() * scale)));
  QImage image(width, height, QImage::Format_ARGB32_Premultiplied);
  paintWorkspaceImage(image, snapshot, view, scale);
  return image;
}

Result<std::monostate> savePngAtomically(const QImage& image, const QString& path) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return writeFailure(path, Tr::tr("PNG encoding failed"));
  return widgets::saveBytesAtomically(path, bytes);
}

Result<std::monostate> exportWorkspaceImage(const QString& path, const WorkspaceSnapshot& snapshot,
                                            const WorkspaceImageOptions& options) {
  if (!validSize(options.size))
    return fail(Tr::tr("image size %1 × %2 px: each side must be 1 … %3")
                    .arg(options.size.width())
                    .arg(options.size.height())
                    .arg(kMaxExportSide)
                    .toStdString());
  const widgets::WorkspaceTransform view = exportTransform(snapshot, options.size, options.view);
  if (options.format == ImageFormat::Png) {
    if (!(options.scale >= kMinScale && options.scale <= kMaxScale))
      return fail(Tr::tr("scale %1: must be %2 … %3").arg(options.scale).arg(kMinScale).arg(kMaxScale).toStdString());
    return savePngAtomically(renderWorkspaceImage(snapshot, view, options.scale), path);
  }

  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(options.size);
  svg.setViewBox(QRect(QPoint(0, 0), options.size));
  svg.setResolution(kSvgDpi);
  svg.setTitle(Tr::tr("PostureLab workspace"));
  {
    QPainter painter;
    if (!painter.begin(&svg)) return writeFailure(path, Tr::tr("SVG generator did not start"));
    // the same text height in pixels as the widget: points × logicalDpi / kSvgDpi
    QFont font = snapshot.font;
    if (font.pointSizeF() > 0) font.setPointSizeF(font.pointSizeF() * snapshot.logicalDpi / kSvgDpi);
    widgets::paintWorkspace(painter, snapshot.frame, view, font);
    painter.end();
  }
  buffer.close();
  return widgets::saveBytesAtomically(path, bytes);
}

Result<std::monostate> exportWorkspaceImage(const QString& path, const widgets::WorkspaceView& view,
                                            const WorkspaceImageOptions& options) {
  return exportWorkspaceImage(path, snapshotOf(view), options);
}

}  // namespace posturelab::gui
