// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/view_export_controller.hpp"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QStatusBar>

#include "app/gui/export/export_dialogs.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/export/trace_export.hpp"
#include "posturelab/core/atomic_file.hpp"
#include "posturelab/io/replay_report.hpp"
#include "posturelab/io/scene_json.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

namespace {

/// How long status bar messages stay [ms] (as the main window's).
constexpr int kMessageMilliseconds = 8000;

}  // namespace

ViewExportController::ViewExportController(MainWindow* window) : QObject(window), window_(window) {
  setObjectName("viewExportController");
  image_ = new QAction(tr("&Workspace image…"), this);
  image_->setObjectName("exportWorkspaceImageAction");
  image_->setStatusTip(tr("Save the workspace as shown (without selection handles) as PNG or SVG"));
  connect(image_, &QAction::triggered, this, &ViewExportController::showImageDialog);
  trace_ = new QAction(tr("&Trace as CSV…"), this);
  trace_->setObjectName("exportTraceCsvAction");
  trace_->setStatusTip(tr("Save the run's trace with the columns of posturelab-cli run --out"));
  connect(trace_, &QAction::triggered, this, &ViewExportController::showTraceDialog);
  animation_ = new QAction(tr("&Animation…"), this);
  animation_->setObjectName("exportAnimationAction");
  animation_->setStatusTip(tr("Save the run as numbered PNG frames, optionally a GIF"));
  connect(animation_, &QAction::triggered, this, &ViewExportController::showAnimationDialog);
  window->exportMenu()->addAction(image_);
  window->exportMenu()->addAction(trace_);
  window->exportMenu()->addAction(animation_);
  video_ = new QAction(tr("&Video…"), this);
  video_->setObjectName("exportVideoAction");
  video_->setStatusTip(tr("Save the runs shown as a video (.mp4, .webm) or a GIF, with a caption"));
  connect(video_, &QAction::triggered, this, &ViewExportController::showVideoDialog);
  replay_ = new QAction(tr("&Interactive replay…"), this);
  replay_->setObjectName("exportReplayAction");
  replay_->setStatusTip(tr("Save the runs shown as one HTML file to scrub through in any browser"));
  connect(replay_, &QAction::triggered, this, &ViewExportController::showReplayDialog);
  window->exportMenu()->addAction(video_);
  window->exportMenu()->addAction(replay_);
  background_ = new BackgroundExport(window);
  connect(&exporter_, &AnimationExporter::finished, this, &ViewExportController::onAnimationFinished);
}

QString ViewExportController::defaultFolder(ExportKind kind) const {
  return exportFolder(kind, window_->document()->filePath());
}

void ViewExportController::report(bool ok, const QString& message) {
  window_->statusBar()->showMessage(message, kMessageMilliseconds);
  if (!ok) {
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Export"), message, QMessageBox::Ok, window_);
    box->setObjectName("exportErrorBox");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
  emit exported(ok, message);
}

// ---------------------------------------------------------------- image

void ViewExportController::showImageDialog() {
  const QSize size = window_->workspaceView()->size();
  auto* dialog = new WorkspaceExportDialog(size, QDir(defaultFolder(ExportKind::WorkspaceImage)).filePath("workspace.png"), window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { exportImage(dialog->path(), dialog->options()); });
  dialog->open();
}

bool ViewExportController::exportImage(const QString& path, const WorkspaceImageOptions& options) {
  const auto done = exportWorkspaceImage(path, *window_->workspaceView(), options);
  if (!done) {
    report(false, tr("Workspace image not saved: %1").arg(QString::fromStdString(done.error())));
    return false;
  }
  rememberExportFolder(ExportKind::WorkspaceImage, QFileInfo(path).absolutePath());
  report(true, tr("Saved the workspace to %1").arg(path));
  return true;
}

// ---------------------------------------------------------------- trace

void ViewExportController::showTraceDialog() {
  const auto result = window_->result();
  if (!result || result->runs.empty()) {
    report(false, tr("Trace not saved: there is no simulated run"));
    return;
  }
  std::vector<ControllerType> controllers;
  for (const SimulationRun& run : result->runs) controllers.push_back(run.controller);
  auto* dialog = new TraceExportDialog(controllers, defaultFolder(ExportKind::Trace), window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { exportTrace(dialog->run(), dialog->path()); });
  dialog->open();
}

bool ViewExportController::exportTrace(int run, const QString& path) {
  const auto result = window_->result();
  if (!result || result->runs.empty() || run >= static_cast<int>(result->runs.size())) {
    report(false, tr("Trace not saved: there is no such run"));
    return false;
  }
  if (run < 0) {
    const auto written = exportTraceCsvs(path, result->runs);
    if (!written) {
      report(false, tr("Traces not saved: %1").arg(QString::fromStdString(written.error())));
      return false;
    }
    rememberExportFolder(ExportKind::Trace, path);
    report(true, tr("Saved %1 traces to %2").arg(written->size()).arg(path));
    return true;
  }
  const auto written = exportTraceCsv(path, result->runs[static_cast<std::size_t>(run)].trace);
  if (!written) {
    report(false, tr("Trace not saved: %1").arg(QString::fromStdString(written.error())));
    return false;
  }
  rememberExportFolder(ExportKind::Trace, QFileInfo(path).absolutePath());
  report(true, tr("Saved the trace to %1").arg(path));
  return true;
}

// ---------------------------------------------------------------- animation

void ViewExportController::showAnimationDialog() {
  const auto result = window_->result();
  if (!result || result->runs.empty() || result->runs.front().trace.rows() == 0) {
    report(false, tr("Animation not saved: there is no simulated run"));
    return;
  }
  const SimulationRun& run = result->runs.front();
  const double duration = (run.trace.rows() - 1) * run.dt;
  auto* dialog = new AnimationExportDialog(window_->workspaceView()->size(), duration,
                                           QDir(defaultFolder(ExportKind::Animation)).filePath("animation"), window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { exportAnimation(dialog->folder(), dialog->options()); });
  dialog->open();
}

bool ViewExportController::exportAnimation(const QString& folder, const AnimationOptions& options) {
  if (exporter_.isRunning()) {
    report(false, tr("Animation not started: another one is being exported"));
    return false;
  }
  const QStringList old = existingFrames(folder);
  if (!old.isEmpty() && !options.overwrite) {
    auto* box = new QMessageBox(QMessageBox::Question, tr("Export animation"),
                                tr("%1 already holds %2 frame-*.png files. Replace them?").arg(folder).arg(old.size()),
                                QMessageBox::Yes | QMessageBox::No, window_);
    box->setObjectName("overwriteFramesBox");
    box->setDefaultButton(QMessageBox::No);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::finished, this, [this, box, folder, options](int) {
      if (box->clickedButton() != box->button(QMessageBox::Yes)) {
        report(true, tr("Animation not exported: the frames in %1 were kept").arg(folder));
        return;
      }
      AnimationOptions replace = options;
      replace.overwrite = true;
      exportAnimation(folder, replace);
    });
    box->open();
    return false;
  }
  AnimationSource source;
  source.result = window_->result();
  source.run = 0;
  source.snapshot = snapshotOf(*window_->workspaceView());
  if (!exporter_.start(folder, source, options)) {
    report(false, tr("Animation not exported: %1").arg(exporter_.lastError()));
    return false;
  }
  const int frames = exporter_.outcome().frames;
  progress_ = new QProgressDialog(tr("Frame 0 of %1").arg(frames), tr("Cancel"), 0, frames, window_);
  progress_->setObjectName("animationProgressDialog");
  progress_->setWindowTitle(tr("Export animation"));
  progress_->setWindowModality(Qt::WindowModal);
  progress_->setMinimumDuration(0);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  connect(progress_, &QProgressDialog::canceled, &exporter_, &AnimationExporter::cancel);
  connect(&exporter_, &AnimationExporter::progress, progress_, [this](int written, int total) {
    progress_->setLabelText(tr("Frame %1 of %2").arg(written).arg(total));
    progress_->setValue(written);
  });
  connect(&exporter_, &AnimationExporter::makingGif, progress_,
          [this] { progress_->setLabelText(tr("Closing animation.gif…")); });
  progress_->show();
  return true;
}

void ViewExportController::onAnimationFinished(const AnimationOutcome& outcome) {
  if (progress_ != nullptr) {
    progress_->close();
    progress_->deleteLater();
    progress_ = nullptr;
  }
  if (outcome.cancelled) {
    report(true, tr("Animation cancelled: %1 of %2 frames written to %3")
                     .arg(outcome.framesWritten)
                     .arg(outcome.frames)
                     .arg(outcome.folder));
  } else if (!outcome.ok) {
    report(false, tr("Animation stopped after %1 of %2 frames: %3")
                      .arg(outcome.framesWritten)
                      .arg(outcome.frames)
                      .arg(outcome.error));
  } else {
    // the frames' folder is made inside the chosen one: the next dialog starts beside it
    rememberExportFolder(ExportKind::Animation, QFileInfo(outcome.folder).absolutePath());
    report(true, tr("Wrote %1 frames%2 to %3 in %4 s")
                     .arg(outcome.frames)
                     .arg(outcome.gifPath.isEmpty() ? QString() : tr(" and animation.gif"))
                     .arg(outcome.folder)
                     .arg(outcome.seconds, 0, 'f', 2));
  }
}

// ---------------------------------------------------------------- video and replay

void ViewExportController::showVideoDialog() {
  auto* dialog = new VideoExportDialog(QDir(defaultFolder(ExportKind::Animation)).filePath("run.mp4"), window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { exportVideo(dialog->path(), dialog->options()); });
  dialog->open();
}

void ViewExportController::showReplayDialog() {
  auto* dialog = new ReplayExportDialog(QDir(defaultFolder(ExportKind::Animation)).filePath("run.html"), window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { exportReplay(dialog->path()); });
  dialog->open();
}

bool ViewExportController::exportVideo(const QString& path, const RunVideoOptions& options) {
  const auto result = window_->result();
  if (!result || result->runs.empty() || result->runs.front().trace.rows() == 0) {
    report(false, tr("Video not saved: there is no simulated run"));
    return false;
  }
  if (!runVideoFormatOf(QFileInfo(path).suffix().toLower().toStdString()) || QFileInfo(path).suffix().toLower() == "png") {
    report(false, tr("Video not saved: %1 is not .mp4, .webm or .gif").arg(path));
    return false;
  }
  if (auto checked = checkRunVideoOptions(options); !checked) {
    report(false, tr("Video not saved: %1").arg(QString::fromStdString(checked.error())));
    return false;
  }
  const bool started = background_->start(tr("Export video"), [result, path, options](const RunControl& control) {
    RunVideoSource source{&result->scene, {}, result->world};
    for (const SimulationRun& run : result->runs) source.runs.push_back(&run);
    return writeRunVideo(path.toStdString(), source, options, control);
  });
  if (!started) {
    report(false, tr("Video not started: another export is running"));
    return false;
  }
  connect(background_, &BackgroundExport::finished, this, [this, path](bool ok, bool cancelled, const QString& error) {
    if (cancelled) report(true, tr("Video cancelled: nothing was written"));
    else if (!ok) report(false, tr("Video not saved: %1").arg(error));
    else {
      rememberExportFolder(ExportKind::Animation, QFileInfo(path).absolutePath());
      report(true, tr("Saved the video to %1").arg(path));
    }
  }, Qt::SingleShotConnection);
  return true;
}

bool ViewExportController::exportReplay(const QString& path) {
  const auto result = window_->result();
  if (!result || result->runs.empty() || result->runs.front().trace.rows() == 0) {
    report(false, tr("Replay not saved: there is no simulated run"));
    return false;
  }
  std::string sceneText = sceneToJson(result->scene);
  if (auto fits = checkReplayPageSize(result->scene, static_cast<int>(result->runs.size()), sceneText.size()); !fits) {
    report(false, tr("Replay not saved: %1").arg(QString::fromStdString(fits.error())));
    return false;
  }
  const bool started = background_->start(tr("Export interactive replay"), [result, path, sceneText = std::move(sceneText)](
                                                                               const RunControl& control) {
    ReplayReportInput input;
    input.scene = &result->scene;
    input.sceneText = sceneText;
    input.version = POSTURELAB_VERSION;
    for (const SimulationRun& run : result->runs) input.runs.push_back(&run);
    auto page = replayReportHtml(input);
    if (!page) return Result<std::monostate>(page.failure());
    control.report(1, 2);
    auto written = writeFileAtomically(path.toStdString(), *page);
    control.report(2, 2);
    return written;
  });
  if (!started) {
    report(false, tr("Replay not started: another export is running"));
    return false;
  }
  connect(background_, &BackgroundExport::finished, this, [this, path](bool ok, bool, const QString& error) {
    if (!ok) report(false, tr("Replay not saved: %1").arg(error));
    else {
      rememberExportFolder(ExportKind::Animation, QFileInfo(path).absolutePath());
      report(true, tr("Saved the interactive replay to %1").arg(path));
    }
  }, Qt::SingleShotConnection);
  return true;
}

}  // namespace posturelab::gui
