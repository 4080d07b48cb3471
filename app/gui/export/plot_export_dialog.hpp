// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The "Export plots" dialog: which plots (torques, errors), which formats (PNG, PDF, SVG),
/// size [logical px] and resolution [dpi], whole run or as shown, folder and file name stem.

#include <QDialog>
#include <QString>

#include "widgets/plot_export.hpp"

class QCheckBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QSpinBox;

namespace posturelab::gui {

/// What the user chose in the dialog.
struct PlotExportChoice {
  bool torques = true;  ///< the joint-torque figure (one per run on display)
  bool errors = true;   ///< the tracking-error figure
  bool png = true;
  bool pdf = false;
  bool svg = false;
  /// true: redraw the whole run as `posturelab-cli run --plots` does (fitted axes, no cursor);
  /// false: the docks' plots as shown (their zoom and playback time).
  bool wholeRun = true;
  widgets::PlotExportOptions page;  ///< size and resolution
  QString folder;                   ///< existing folder the files go into
  QString stem;                     ///< file names: <stem>-torques-<controller>.<fmt>, <stem>-errors.<fmt>
};

/// Modal dialog over the main window; OK is enabled once a plot, a format and a folder are set.
class PlotExportDialog : public QDialog {
  Q_OBJECT
 public:
  PlotExportDialog(const PlotExportChoice& initial, QWidget* parent = nullptr);

  PlotExportChoice choice() const;

  // the controls, for tests that drive the dialog with real events
  QCheckBox* torquesBox() const { return torques_; }
  QCheckBox* errorsBox() const { return errors_; }
  QCheckBox* pngBox() const { return png_; }
  QCheckBox* pdfBox() const { return pdf_; }
  QCheckBox* svgBox() const { return svg_; }
  QSpinBox* widthBox() const { return width_; }
  QSpinBox* heightBox() const { return height_; }
  QSpinBox* dpiBox() const { return dpi_; }
  QRadioButton* wholeRunButton() const { return wholeRun_; }
  QRadioButton* asShownButton() const { return asShown_; }
  QLineEdit* folderEdit() const { return folder_; }
  QLineEdit* stemEdit() const { return stem_; }
  QDialogButtonBox* buttons() const { return buttons_; }

 private:
  void browse();
  void updateState();

  QCheckBox* torques_ = nullptr;
  QCheckBox* errors_ = nullptr;
  QCheckBox* png_ = nullptr;
  QCheckBox* pdf_ = nullptr;
  QCheckBox* svg_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QSpinBox* dpi_ = nullptr;
  QRadioButton* wholeRun_ = nullptr;
  QRadioButton* asShown_ = nullptr;
  QLineEdit* folder_ = nullptr;
  QLineEdit* stem_ = nullptr;
  QLabel* pixels_ = nullptr;
  QLabel* problem_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace posturelab::gui
