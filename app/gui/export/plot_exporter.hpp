// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// File ▸ Export ▸ Plots…: writes the torque and error figures of the run on display to PNG,
/// PDF and SVG through the same renderer as `posturelab-cli run --plots` (widgets/run_figures),
/// or the docks' plots as shown. Every file is written atomically (widgets/atomic_save.hpp); a failure leaves
/// the old file intact and says which file and why.

#include <functional>

#include <QObject>
#include <QString>
#include <QStringList>

#include "app/gui/export/plot_export_dialog.hpp"
#include "posturelab/core/result.hpp"

class QAction;

namespace posturelab::gui {

class MainWindow;

/// Owns the "Plots…" action and its dialog.
class PlotExporter : public QObject {
  Q_OBJECT
 public:
  explicit PlotExporter(MainWindow* window);

  /// "Plots…" in File ▸ Export; disabled until a run is on display.
  QAction* action() const { return action_; }
  /// The dialog while it is open (null otherwise), for tests.
  PlotExportDialog* dialog() const { return dialog_; }

  /// Called before each file with (files done, files in all); returning false cancels.
  using Progress = std::function<bool(int done, int total)>;

  /// Writes the figures `choice` asks for; the paths written, or the first failure or the
  /// cancellation (files written before it stay, each of them complete). QCustomPlot is a
  /// widget, so each figure is drawn on the GUI thread (tens of ms each); `progress` runs between
  /// files so a dialog can show progress and cancel.
  Result<QStringList> exportPlots(const PlotExportChoice& choice, const Progress& progress = {});

 signals:
  /// An export ended: the files written, or the reason it failed.
  void exported(bool ok, const QString& message);

 public slots:
  /// Opens the dialog (window-modal, returns at once); OK runs exportPlots.
  void openDialog();

 private:
  void finish(const PlotExportChoice& choice);

  MainWindow* window_;
  QAction* action_;
  PlotExportDialog* dialog_ = nullptr;
  PlotExportChoice last_;
};

}  // namespace posturelab::gui
