// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// File ▸ Export for the arm as a model for other tools: "Arm as MJCF (MuJoCo)…" and "Arm as
/// URDF…" — the scene on display written by the engine's writers (engine/io/mjcf_export.hpp,
/// urdf_export.hpp), the same bytes as `posturelab-cli export`, saved atomically. The file
/// dialog is window-modal, non-native and opened without blocking (objectName
/// "modelExportFileDialog", found by tests). Failures show a message box (objectName
/// "exportErrorBox") and a status bar message naming the file and the reason.

#include <QObject>
#include <QString>

class QAction;

namespace posturelab::gui {

class MainWindow;

/// The formats the arm is exported to.
enum class ArmModelFormat { Mjcf, Urdf };

class ModelExportController : public QObject {
  Q_OBJECT
 public:
  /// Adds the two actions to window->exportMenu().
  explicit ModelExportController(MainWindow* window);

  QAction* mjcfAction() const { return mjcf_; }
  QAction* urdfAction() const { return urdf_; }

  /// Writes the scene on display in `format` to `path`; reports as the menu actions do.
  bool exportArm(ArmModelFormat format, const QString& path);

 signals:
  /// After each export: whether it worked and the message shown in the status bar.
  void exported(bool ok, const QString& message);

 private:
  void showFileDialog(ArmModelFormat format);
  void report(bool ok, const QString& message);

  MainWindow* window_;
  QAction* mjcf_ = nullptr;
  QAction* urdf_ = nullptr;
};

}  // namespace posturelab::gui
