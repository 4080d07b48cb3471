// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/run_video.hpp"

#include <QCoreApplication>
#include <QPainter>

#include <algorithm>
#include <cmath>

#include "app/gui/export/animation_exporter.hpp"
#include "app/gui/export/gif_writer.hpp"
#include "app/gui/export/video_writer.hpp"
#include "app/gui/export/workspace_image_export.hpp"
#include "app/gui/presenters/playback_frame.hpp"
#include "posturelab/core/number_text.hpp"

namespace posturelab::gui {
namespace {

/// Height of the caption line [px]: 1/24 of the frame, at least 18.
int captionHeight(const QSize& size) { return std::max(18, size.height() / 24); }

/// Panels of a grid holding `runs` panels: columns = ⌈√runs⌉, rows = ⌈runs / columns⌉.
QSize gridOf(int runs) {
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(runs)))));
  return {columns, (runs + columns - 1) / columns};
}

/// The renderer of one source: a frame builder and a fitted snapshot per run.
class FrameRenderer {
 public:
  FrameRenderer(const RunVideoSource& source, const QSize& size) : source_(source), size_(size) {
    const QSize grid = gridOf(static_cast<int>(source.runs.size()));
    panel_ = QSize(size.width() / grid.width(), (size.height() - captionHeight(size)) / grid.height());
    widgets::WorkspaceFrame base;
    base.obstacles = source.scene->obstacles;
    base.linkWidth = source.scene->arm.effectiveWidth();
    font_.setPointSizeF(std::clamp(size.height() / 72.0, 7.0, 24.0));
    for (const SimulationRun* run : source.runs) {
      builders_.push_back(std::make_unique<PlaybackFrameBuilder>(*source.scene, *run, source.world));
      WorkspaceSnapshot snapshot{builders_.back()->frameAt(0.0, base), {}, font_, 96};
      snapshot.view = exportTransform(snapshot, panel_, ExportView::FitScene);
      snapshots_.push_back(std::move(snapshot));
    }
    image_ = QImage(size, QImage::Format_RGB32);
    panelImage_ = QImage(panel_, QImage::Format_ARGB32_Premultiplied);
    captionFont_ = font_;
    captionFont_.setPointSizeF(font_.pointSizeF() * 1.15);
  }

  /// The frame at run time t [s] (Format_RGB32), valid until the next call (its pixels are reused).
  const QImage& render(double t) {
    QImage& image = image_;
    image.fill(snapshots_.front().frame.colours.background);
    QPainter painter(&image);
    const QSize grid = gridOf(static_cast<int>(builders_.size()));
    QStringList errors;
    for (std::size_t r = 0; r < builders_.size(); ++r) {
      WorkspaceSnapshot& snapshot = snapshots_[r];
      const int row = builders_[r]->fillFrame(t, snapshot.frame);
      paintWorkspaceImage(panelImage_, snapshot, snapshot.view);
      const QImage& panel = panelImage_;
      const int column = static_cast<int>(r) % grid.width(), line = static_cast<int>(r) / grid.width();
      painter.drawImage(column * panel_.width(), line * panel_.height(), panel);
      const SimulationRun& run = *source_.runs[r];
      const std::string error = formatNumber(run.trace.value(std::max(0, row), kColTipError), 3);
      errors << (builders_.size() > 1 ? QString::fromUtf8(toString(run.controller).data()) + " " : QString()) +
                    QString::fromStdString(error) + " m";
    }
    const SimulationRun& first = *source_.runs.front();
    QString caption = QString::fromStdString(source_.scene->name.empty() ? "Untitled scene" : source_.scene->name);
    if (builders_.size() == 1) caption += QStringLiteral(" · ") + QString::fromUtf8(toString(first.controller).data());
    caption += QCoreApplication::translate("posturelab::gui::RunVideo", " · t = %1 s · tip error %2")
                   .arg(t, 0, 'f', 3)
                   .arg(errors.join(QStringLiteral(", ")));
    const int band = captionHeight(size_);
    const QRect captionRect(8, size_.height() - band, size_.width() - 16, band);
    painter.setPen(snapshots_.front().frame.colours.text);
    painter.setFont(captionFont_);
    painter.drawText(captionRect, Qt::AlignVCenter | Qt::AlignLeft | Qt::TextSingleLine, caption);
    return image;
  }

 private:
  const RunVideoSource& source_;
  QSize size_, panel_;
  QFont font_, captionFont_;
  QImage image_, panelImage_;  ///< the frame and one panel, painted over for every frame
  std::vector<std::unique_ptr<PlaybackFrameBuilder>> builders_;
  std::vector<WorkspaceSnapshot> snapshots_;
};

double longestDuration(const RunVideoSource& source) {
  double duration = 0.0;
  for (const SimulationRun* run : source.runs) duration = std::max(duration, (run->trace.rows() - 1) * run->dt);
  return duration;
}

}  // namespace

std::optional<RunVideoFormat> runVideoFormatOf(const std::string& extension) {
  if (extension == "mp4") return RunVideoFormat::Mp4;
  if (extension == "webm") return RunVideoFormat::Webm;
  if (extension == "gif") return RunVideoFormat::Gif;
  if (extension == "png") return RunVideoFormat::Png;
  return std::nullopt;
}

Result<std::monostate> checkRunVideoOptions(const RunVideoOptions& options) {
  const int w = options.size.width(), h = options.size.height();
  if (w < kMinVideoSide || h < kMinVideoSide || w > kMaxVideoWidth || h > kMaxVideoHeight)
    return fail("--size " + std::to_string(w) + "x" + std::to_string(h) + ": must be " + std::to_string(kMinVideoSide) +
                " … " + std::to_string(kMaxVideoWidth) + " wide and " + std::to_string(kMinVideoSide) + " … " +
                std::to_string(kMaxVideoHeight) + " high");
  const bool video = options.format == RunVideoFormat::Mp4 || options.format == RunVideoFormat::Webm;
  if (video && (w % 2 != 0 || h % 2 != 0))
    return fail("--size " + std::to_string(w) + "x" + std::to_string(h) + ": an mp4 or webm frame has even sides (yuv420p)");
  if (!(options.fps >= kMinVideoFps && options.fps <= kMaxVideoFps))
    return fail("--fps " + formatNumber(options.fps) + ": must be " + formatNumber(kMinVideoFps) + " … " + formatNumber(kMaxVideoFps));
  if (!(options.speed >= kMinVideoSpeed && options.speed <= kMaxVideoSpeed))
    return fail("--speed " + formatNumber(options.speed) + ": must be " + formatNumber(kMinVideoSpeed) + " … " +
                formatNumber(kMaxVideoSpeed));
  if (!(options.at >= 0.0) || !std::isfinite(options.at)) return fail("--at " + formatNumber(options.at) + ": must be a time ≥ 0 s");
  return std::monostate{};
}

int runVideoFrameCount(const RunVideoSource& source, const RunVideoOptions& options) {
  if (options.format == RunVideoFormat::Png) return 1;
  return animationFrameCount(longestDuration(source) / options.speed, options.fps);
}

Result<std::monostate> writeRunVideo(const std::string& path, const RunVideoSource& source, const RunVideoOptions& options,
                                     const RunControl& control) {
  if (auto checked = checkRunVideoOptions(options); !checked) return checked;
  if (source.scene == nullptr || source.runs.empty()) return fail("there is no run to render");
  for (const SimulationRun* run : source.runs)
    if (run->trace.rows() == 0) return fail("the " + std::string(toString(run->controller)) + " run kept no trace rows");
  FrameRenderer renderer(source, options.size);
  if (options.format == RunVideoFormat::Png) {
    auto saved = savePngAtomically(renderer.render(options.at), QString::fromStdString(path));
    if (saved) control.report(1, 1);
    return saved;
  }
  const int frames = runVideoFrameCount(source, options);
  VideoWriter video;
  GifWriter gif;
  const bool isGif = options.format == RunVideoFormat::Gif;
  auto opened = isGif ? gif.open(path, options.size.width(), options.size.height(),
                                 std::max(1, static_cast<int>(std::lround(100.0 / options.fps))))
                      : video.open(path, options.format == RunVideoFormat::Mp4 ? VideoCodec::H264 : VideoCodec::Vp9,
                                   options.size.width(), options.size.height(), options.fps);
  if (!opened) return opened;
  for (int k = 0; k < frames; ++k) {
    if (control.cancelled()) return fail(FailureKind::Cancelled, path + ": cancelled");
    const QImage& image = renderer.render(k * options.speed / options.fps);
    Result<std::monostate> added = std::monostate{};
    if (isGif) {
      const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
      added = gif.addFrame(rgba.constBits(), static_cast<int>(rgba.bytesPerLine()));
    } else {
      added = video.addFrame(image.constBits(), static_cast<int>(image.bytesPerLine()));
    }
    if (!added) return added;
    control.report(k + 1, frames);
  }
  return isGif ? gif.finish() : video.finish();
}

}  // namespace posturelab::gui
