// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workspace as a PNG or SVG file, painted by the widget's own painter
/// (widgets/workspace_painter.hpp) from a snapshot without the interactive chrome (selection
/// outline and handles, the waypoint tip handle, the unreachable target). Files are written
/// atomically (widgets/atomic_save.hpp): a failed write leaves the old file as it was.

#include <variant>

#include <QFont>
#include <QImage>
#include <QSize>
#include <QString>

#include "posturelab/core/result.hpp"
#include "widgets/workspace_painter.hpp"

namespace posturelab::widgets {
class WorkspaceView;
}

namespace posturelab::gui {

/// What a workspace export shows: the frame, the view it was seen through and the text style.
struct WorkspaceSnapshot {
  widgets::WorkspaceFrame frame;
  widgets::WorkspaceTransform view;  ///< the widget's view (its size is the widget's size [px])
  QFont font;                        ///< the widget's font
  int logicalDpi = 96;               ///< the widget's logical DPI (converts the font's points)
};

/// The view's frame (no chrome), view, font and DPI.
WorkspaceSnapshot snapshotOf(const widgets::WorkspaceView& view);

enum class ImageFormat { Png, Svg };

/// Which part of the world an export shows.
enum class ExportView {
  Current,   ///< the widget's centre; zoom scaled so the widget's visible area fits the target
  FitScene,  ///< the scene's bounds (reach disc, obstacles) fill the target with a margin
};

struct WorkspaceImageOptions {
  ImageFormat format = ImageFormat::Png;
  QSize size{640, 480};    ///< logical size [px] (the SVG's size and viewBox)
  /// PNG only: the file has size × scale pixels and logicalDpi × scale dots per inch
  /// (lines and text scale with it). ≥ kMinScale, ≤ kMaxScale.
  double scale = 1.0;
  ExportView view = ExportView::Current;
};

inline constexpr double kMinScale = 0.25;
inline constexpr double kMaxScale = 8.0;
/// Largest width or height of an export [logical px].
inline constexpr int kMaxExportSide = 16384;

/// The view for a target of `size` [px] (see ExportView).
widgets::WorkspaceTransform exportTransform(const WorkspaceSnapshot& snapshot, const QSize& size,
                                            ExportView view);
/// The snapshot painted through `view` into an image of view.size × scale pixels
/// (ARGB32 premultiplied, dots per metre of logicalDpi × scale).
QImage renderWorkspaceImage(const WorkspaceSnapshot& snapshot, const widgets::WorkspaceTransform& view,
                            double scale = 1.0);
/// renderWorkspaceImage into an existing `image` of view.size × scale pixels (ARGB32
/// premultiplied), which a frame loop reuses instead of allocating one per frame.
void paintWorkspaceImage(QImage& image, const WorkspaceSnapshot& snapshot, const widgets::WorkspaceTransform& view,
                         double scale = 1.0);
/// Writes `image` as PNG to `path` atomically; the error names the file and the reason.
Result<std::monostate> savePngAtomically(const QImage& image, const QString& path);

/// Writes the snapshot to `path` as options say. The error names the file and the reason.
Result<std::monostate> exportWorkspaceImage(const QString& path, const WorkspaceSnapshot& snapshot,
                                            const WorkspaceImageOptions& options);
/// Same, from what `view` shows now.
Result<std::monostate> exportWorkspaceImage(const QString& path, const widgets::WorkspaceView& view,
                                            const WorkspaceImageOptions& options);

}  // namespace posturelab::gui
