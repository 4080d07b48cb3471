// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The dialogs of File ▸ Export for the workspace: image, trace CSV and animation. Each takes
/// its target from a line edit (objectName "pathEdit"; "Browse…" opens a file dialog), so a
/// test can fill it and press OK without a native modal dialog. Widgets have objectNames.

#include <vector>

#include <QDialog>
#include <QSize>
#include <QString>

#include "app/gui/export/animation_exporter.hpp"
#include "app/gui/export/run_video.hpp"
#include "app/gui/export/workspace_image_export.hpp"
#include "posturelab/model/simulation_settings.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QSpinBox;

namespace posturelab::gui {

/// "Workspace image…": format (PNG / SVG), width × height [px], PNG scale, current view / fit.
class WorkspaceExportDialog : public QDialog {
  Q_OBJECT
 public:
  WorkspaceExportDialog(const QSize& viewSize, const QString& defaultPath, QWidget* parent = nullptr);
  WorkspaceImageOptions options() const;
  QString path() const;

 private:
  void onFormatChanged();
  QComboBox* format_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QRadioButton* fit_ = nullptr;
  QLineEdit* path_ = nullptr;
};

/// "Trace as CSV…": which run (with compare on: one controller, or all of them as one file
/// each, trace-<controller>.csv, in a folder) and where.
class TraceExportDialog : public QDialog {
  Q_OBJECT
 public:
  /// `controllers`: the runs on display, runs[0] first.
  TraceExportDialog(const std::vector<ControllerType>& controllers, const QString& defaultFolder,
                    QWidget* parent = nullptr);
  /// Index of the chosen run, or −1 for every run into the folder path().
  int run() const;
  QString path() const;

 private:
  void onRunChanged();
  QComboBox* run_ = nullptr;
  QLabel* pathLabel_ = nullptr;
  QLineEdit* path_ = nullptr;
  std::vector<ControllerType> controllers_;
  QString folder_;
};

/// "Animation…": frame size, frame rate, view, whether to also make animation.gif (written
/// in-process by app/gui/export/gif_writer.hpp, so always available) and the folder of the frames.
class AnimationExportDialog : public QDialog {
  Q_OBJECT
 public:
  /// `duration`: the run's simulated time [s], for the frame count shown.
  AnimationExportDialog(const QSize& viewSize, double duration, const QString& defaultFolder,
                        QWidget* parent = nullptr);
  AnimationOptions options() const;
  QString folder() const;

 private:
  void updateFrameCount();
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QRadioButton* fit_ = nullptr;
  QCheckBox* gif_ = nullptr;
  QLabel* frames_ = nullptr;
  QLineEdit* path_ = nullptr;
  double duration_ = 0.0;
};

/// File ▸ Export ▸ Video…: the file (its extension picks .mp4, .webm or .gif), frame size,
/// frame rate and speed (app/gui/export/run_video.hpp).
class VideoExportDialog : public QDialog {
  Q_OBJECT
 public:
  VideoExportDialog(const QString& defaultPath, QWidget* parent = nullptr);
  RunVideoOptions options() const;
  QString path() const;

 private:
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QDoubleSpinBox* speed_ = nullptr;
  QLineEdit* path_ = nullptr;
};

/// File ▸ Export ▸ Interactive replay…: the .html file (engine/io/replay_report.hpp).
class ReplayExportDialog : public QDialog {
  Q_OBJECT
 public:
  ReplayExportDialog(const QString& defaultPath, QWidget* parent = nullptr);
  QString path() const;

 private:
  QLineEdit* path_ = nullptr;
};

}  // namespace posturelab::gui
