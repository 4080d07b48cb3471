// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A run as a numbered PNG frame sequence (frame-0001.png, …) and optionally an animated GIF
/// (app/gui/export/gif_writer.hpp: giflib + libimagequant, in-process, one frame in memory at a time),
/// rendered off the GUI thread (a DebouncedJob, like every background job of the workbench)
/// with the workspace painter.
///
/// Frames: frame k (k = 0 … N−1, file number k+1) shows the run at t = k/fps through
/// PlaybackFrameBuilder (trace row round(t/dt)); N = ⌊T·fps⌋ + 1 with T = (rows − 1)·dt the
/// run's simulated duration, so both t = 0 and, when T·fps is whole, t = T are included
/// (the paper run: 8 s × 30 fps → 241 frames). Each frame is written atomically (widgets/atomic_save.hpp), so a
/// cancelled or failed export leaves only whole frames. The GIF's frame delay is 100/fps
/// rounded to whole centiseconds (GIF's unit), looping forever.

#include <memory>

#include <QObject>
#include <QSize>
#include <QString>
#include <QStringList>

#include "app/gui/export/workspace_image_export.hpp"
#include "app/gui/runners/debounced_job.hpp"
#include "app/gui/runners/simulation_runner.hpp"

namespace posturelab::gui {

struct AnimationOptions {
  QSize size{640, 480};      ///< frame size [px]
  double fps = 30.0;         ///< frames per second of run time, kMinFps … kMaxFps
  ExportView view = ExportView::Current;
  bool gif = false;          ///< also make <folder>/animation.gif
  bool overwrite = false;    ///< allowed to replace existing frame-*.png in the folder
};

inline constexpr double kMinFps = 1.0;
inline constexpr double kMaxFps = 120.0;

/// What the run and its look are.
struct AnimationSource {
  std::shared_ptr<const SimulationResult> result;
  int run = 0;                 ///< index into result->runs
  WorkspaceSnapshot snapshot;  ///< obstacles, link width, view, font (arm parts are replaced)
};

/// How an export ended.
struct AnimationOutcome {
  bool ok = false;          ///< every frame (and the GIF, if asked for) written
  bool cancelled = false;
  int framesWritten = 0;
  int frames = 0;           ///< N
  QString folder;
  QString gifPath;          ///< empty when no GIF was made
  QString error;            ///< names the file and the reason; empty when ok or cancelled
  double seconds = 0.0;     ///< wall time of the whole export [s]
};

/// N = ⌊T·fps⌋ + 1 frames for a duration T [s] (1 when T ≤ 0).
int animationFrameCount(double duration, double fps);
/// "frame-0001.png" for k = 0 (at least four digits, more when N needs them).
QString animationFrameName(int k, int frames);
/// The frame-*.png files in `folder`.
QStringList existingFrames(const QString& folder);

/// Runs one export at a time on a worker thread.
class AnimationExporter : public QObject {
  Q_OBJECT
 public:
  explicit AnimationExporter(QObject* parent = nullptr);
  /// Cancels a running export and waits for it.
  ~AnimationExporter() override;

  /// Starts exporting into `folder` (made if missing). False (and lastError()) when refused:
  /// an export is running, the folder holds frame-*.png and !options.overwrite (with
  /// overwrite, those frames are removed first), bad options, no run.
  bool start(const QString& folder, const AnimationSource& source, const AnimationOptions& options);
  bool isRunning() const { return job_.isBusy(); }
  /// Stops after the frame being written (a GIF begun is removed); finished() says cancelled.
  void cancel();
  QString lastError() const { return lastError_; }
  /// The last finished export.
  const AnimationOutcome& outcome() const { return outcome_; }

 signals:
  /// Frame `written` of `frames` is on disk (GUI thread, queued).
  void progress(int written, int frames);
  /// The frames are written and the GIF is being closed.
  void makingGif();
  /// The export ended (GUI thread).
  void finished(const posturelab::gui::AnimationOutcome& outcome);

 private:
  DebouncedJob job_;
  QString lastError_;
  AnimationOutcome outcome_;
};

}  // namespace posturelab::gui
