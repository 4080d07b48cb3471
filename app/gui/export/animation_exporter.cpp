// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/animation_exporter.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/gui/export/gif_writer.hpp"
#include "app/gui/presenters/playback_frame.hpp"

namespace posturelab::gui {

namespace {

/// Tolerance on T·fps before flooring, so 8 s × 30 fps is 240 and not 239.99… [frames].
constexpr double kFrameCountSlack = 1e-9;
/// GIF delays are in centiseconds: 100/fps, rounded (at least 1).
int gifDelay(double fps) { return std::max(1, static_cast<int>(std::lround(100.0 / fps))); }

}  // namespace

int animationFrameCount(double duration, double fps) {
  if (!(duration > 0.0) || !(fps > 0.0)) return 1;
  return static_cast<int>(std::floor(duration * fps + kFrameCountSlack)) + 1;
}

QString animationFrameName(int k, int frames) {
  const int digits = std::max(4, static_cast<int>(QString::number(frames).size()));
  return QStringLiteral("frame-%1.png").arg(k + 1, digits, 10, QLatin1Char('0'));
}

QStringList existingFrames(const QString& folder) {
  return QDir(folder).entryList({QStringLiteral("frame-*.png")}, QDir::Files, QDir::Name);
}

AnimationExporter::AnimationExporter(QObject* parent) : QObject(parent), job_(0) {}

AnimationExporter::~AnimationExporter() = default;  // job_ cancels the export and waits for it

void AnimationExporter::cancel() {
  // An export not started yet is dropped without a delivery: it ends here, with nothing written.
  if (job_.cancel() != DebouncedJob::Cancelled::Request) return;
  outcome_.cancelled = true;
  emit finished(outcome_);
}

bool AnimationExporter::start(const QString& folder, const AnimationSource& source,
                              const AnimationOptions& options) {
  lastError_.clear();
  auto refuse = [this](const QString& message) {
    lastError_ = message;
    return false;
  };
  if (isRunning()) return refuse(tr("an animation export is already running"));
  if (!source.result || source.run < 0 || source.run >= static_cast<int>(source.result->runs.size()) ||
      source.result->runs[static_cast<std::size_t>(source.run)].trace.rows() == 0)
    return refuse(tr("there is no simulated run to animate"));
  if (options.size.width() < 1 || options.size.height() < 1 || options.size.width() > kMaxExportSide ||
      options.size.height() > kMaxExportSide)
    return refuse(tr("frame size %1 × %2 px: each side must be 1 … %3")
                      .arg(options.size.width())
                      .arg(options.size.height())
                      .arg(kMaxExportSide));
  if (!(options.fps >= kMinFps && options.fps <= kMaxFps))
    return refuse(tr("frame rate %1 fps: must be %2 … %3").arg(options.fps).arg(kMinFps).arg(kMaxFps));
  if (folder.isEmpty() || !QDir().mkpath(folder)) return refuse(tr("cannot create folder %1").arg(folder));
  const QStringList old = existingFrames(folder);
  if (!old.isEmpty() && !options.overwrite)
    return refuse(tr("%1 already holds %2 frame-*.png files").arg(folder).arg(old.size()));
  for (const QString& name : old)
    if (!QFile::remove(QDir(folder).filePath(name)))
      return refuse(tr("cannot remove the old frame %1").arg(QDir(folder).filePath(name)));

  const SimulationRun& run = source.result->runs[static_cast<std::size_t>(source.run)];
  const double duration = (run.trace.rows() - 1) * run.dt;
  const int frames = animationFrameCount(duration, options.fps);
  const widgets::WorkspaceTransform view = exportTransform(source.snapshot, options.size, options.view);

  outcome_ = AnimationOutcome{};
  outcome_.frames = frames;
  outcome_.folder = folder;
  job_.request([this, folder, source, options, frames, view,
                started = outcome_](const JobContext& context) -> std::function<void()> {
    const RunControl& control = context.control;
    auto outcome = std::make_shared<AnimationOutcome>(started);
    AnimationOutcome& out = *outcome;  // this job's own, delivered on the GUI thread
    QElapsedTimer timer;
    timer.start();
    const SimulationRun& shown = source.result->runs[static_cast<std::size_t>(source.run)];
    PlaybackFrameBuilder builder(source.result->scene, shown, source.result->world);
    WorkspaceSnapshot snapshot = source.snapshot;
    // The GIF grows frame by frame beside the PNGs: one frame in memory at a time.
    GifWriter gif;
    const QString gifPath = QDir(folder).filePath(QStringLiteral("animation.gif"));
    if (options.gif) {
      if (auto opened = gif.open(gifPath.toStdString(), view.size.width(), view.size.height(), gifDelay(options.fps));
          !opened)
        out.error = QString::fromStdString(opened.error());
    }
    for (int k = 0; k < frames && !control.cancelled() && out.error.isEmpty(); ++k) {
      snapshot.frame = builder.frameAt(k / options.fps, source.snapshot.frame);
      const QString path = QDir(folder).filePath(animationFrameName(k, frames));
      const QImage image = renderWorkspaceImage(snapshot, view);
      if (auto saved = savePngAtomically(image, path); !saved) {
        out.error = QString::fromStdString(saved.error());
        break;
      }
      if (options.gif) {
        const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
        if (auto added = gif.addFrame(rgba.constBits(), static_cast<int>(rgba.bytesPerLine())); !added) {
          out.error = QString::fromStdString(added.error());
          break;
        }
      }
      out.framesWritten = k + 1;
      context.post([this, done = out.framesWritten, frames] { emit progress(done, frames); });
    }
    out.cancelled = control.cancelled();
    if (out.error.isEmpty() && !out.cancelled && options.gif) {
      context.post([this] { emit makingGif(); });
      if (auto finished = gif.finish(); !finished)
        out.error = QString::fromStdString(finished.error());
      else
        out.gifPath = gifPath;
    }
    out.ok = out.error.isEmpty() && !out.cancelled && out.framesWritten == frames;
    out.seconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    return [this, outcome] {
      outcome_ = *outcome;
      emit finished(outcome_);
    };
  });
  return true;
}

}  // namespace posturelab::gui
