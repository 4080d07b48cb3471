// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// File ▸ Export for the workspace: "Workspace image…" (PNG / SVG), "Trace as CSV…" and
/// "Animation…" (PNG frames, optional GIF, on a worker thread with a progress dialog and
/// Cancel), "Video…" (.mp4, .webm, .gif of every run shown, side by side) and "Interactive
/// replay…" (one HTML file), both on a worker thread with the job progress dialog and Cancel. Owns the actions and the animation exporter; the dialogs are window-modal and
/// opened without blocking (found by objectName in tests). Failures show a message box
/// (objectName "exportErrorBox") and a status bar message naming the file and the reason.

#include <QObject>
#include <QString>

#include "app/gui/export/animation_exporter.hpp"
#include "app/gui/export/background_export.hpp"
#include "app/gui/export/run_video.hpp"
#include "app/gui/export/export_folders.hpp"

class QAction;
class QProgressDialog;

namespace posturelab::gui {

class MainWindow;

class ViewExportController : public QObject {
  Q_OBJECT
 public:
  /// Adds the three actions to window->exportMenu().
  explicit ViewExportController(MainWindow* window);

  QAction* workspaceImageAction() const { return image_; }
  QAction* traceCsvAction() const { return trace_; }
  QAction* animationAction() const { return animation_; }
  AnimationExporter* animationExporter() { return &exporter_; }
  QAction* videoAction() const { return video_; }
  QAction* replayAction() const { return replay_; }
  BackgroundExport* backgroundExport() { return background_; }

  /// Exports the workspace as shown (no chrome); reports as the menu action does.
  bool exportImage(const QString& path, const WorkspaceImageOptions& options);
  /// Exports run `run` of the result on display to the file `path`, or every run (run < 0)
  /// into the folder `path`; reports as the menu action does.
  bool exportTrace(int run, const QString& path);
  /// Starts the animation of the run on display (runs[0]) into `folder`. When the folder holds
  /// frame-*.png and !options.overwrite, asks first (message box "overwriteFramesBox", opened
  /// without blocking) and starts on Yes. False when refused or asking.
  bool exportAnimation(const QString& folder, const AnimationOptions& options);
  /// Starts writing every run of the result on display as a video to `path`; false when
  /// refused (no run, bad options, an export running).
  bool exportVideo(const QString& path, const RunVideoOptions& options);
  /// Starts writing the interactive replay of the result on display to `path`.
  bool exportReplay(const QString& path);

 signals:
  /// An export ended (for the animation: when the worker finished), with the status line.
  void exported(bool ok, const QString& message);

 private:
  void showImageDialog();
  void showTraceDialog();
  void showAnimationDialog();
  void onAnimationFinished(const AnimationOutcome& outcome);
  void showVideoDialog();
  void showReplayDialog();
  /// Status bar message; on failure also a non-blocking warning box.
  void report(bool ok, const QString& message);
  /// Where the dialog for `kind` starts (app/gui/export/export_folders.hpp).
  QString defaultFolder(ExportKind kind) const;

  MainWindow* window_;
  QAction* image_ = nullptr;
  QAction* trace_ = nullptr;
  QAction* animation_ = nullptr;
  AnimationExporter exporter_;
  QProgressDialog* progress_ = nullptr;
  QAction* video_ = nullptr;
  QAction* replay_ = nullptr;
  BackgroundExport* background_ = nullptr;
};

}  // namespace posturelab::gui
