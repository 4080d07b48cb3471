// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/plot_export_dialog.hpp"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace posturelab::gui {

PlotExportDialog::PlotExportDialog(const PlotExportChoice& initial, QWidget* parent)
    : QDialog(parent) {
  setObjectName("plotExportDialog");
  setWindowTitle(tr("Export plots"));

  torques_ = new QCheckBox(tr("Joint torques"), this);
  errors_ = new QCheckBox(tr("Tracking errors"), this);
  torques_->setChecked(initial.torques);
  errors_->setChecked(initial.errors);
  auto* which = new QHBoxLayout;
  which->addWidget(torques_);
  which->addWidget(errors_);
  which->addStretch(1);

  png_ = new QCheckBox(QStringLiteral("PNG"), this);
  pdf_ = new QCheckBox(QStringLiteral("PDF"), this);
  svg_ = new QCheckBox(QStringLiteral("SVG"), this);
  png_->setChecked(initial.png);
  pdf_->setChecked(initial.pdf);
  svg_->setChecked(initial.svg);
  auto* formats = new QHBoxLayout;
  for (QCheckBox* box : {png_, pdf_, svg_}) formats->addWidget(box);
  formats->addStretch(1);

  width_ = new QSpinBox(this);
  height_ = new QSpinBox(this);
  for (QSpinBox* box : {width_, height_}) {
    box->setRange(100, 10000);
    box->setSuffix(tr(" px"));
  }
  width_->setValue(initial.page.width);
  height_->setValue(initial.page.height);
  auto* size = new QHBoxLayout;
  size->addWidget(width_);
  size->addWidget(new QLabel(QStringLiteral("×"), this));
  size->addWidget(height_);
  size->addStretch(1);

  dpi_ = new QSpinBox(this);
  dpi_->setRange(48, 1200);
  dpi_->setSuffix(tr(" dpi"));
  dpi_->setValue(static_cast<int>(std::lround(initial.page.dotsPerInch)));
  dpi_->setToolTip(tr("PNG: pixels per inch (96 = screen, 300 = print). PDF, SVG: sets the page "
                      "size; the drawing is vector."));
  pixels_ = new QLabel(this);

  wholeRun_ = new QRadioButton(tr("Whole run, axes fitted (as posturelab-cli run --plots)"), this);
  asShown_ = new QRadioButton(tr("As shown (the docks' zoom and playback time)"), this);
  wholeRun_->setChecked(initial.wholeRun);
  asShown_->setChecked(!initial.wholeRun);

  folder_ = new QLineEdit(initial.folder, this);
  folder_->setObjectName("folderEdit");
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_, 1);
  folderRow->addWidget(browse);
  stem_ = new QLineEdit(initial.stem, this);
  stem_->setObjectName("stemEdit");
  stem_->setToolTip(tr("Files: <name>-torques-<controller>.<format>, <name>-errors.<format>"));

  problem_ = new QLabel(this);
  problem_->setObjectName("problemLabel");
  problem_->setStyleSheet(QStringLiteral("color: #b00020"));

  auto* form = new QFormLayout;
  form->addRow(tr("Plots:"), which);
  form->addRow(tr("Formats:"), formats);
  form->addRow(tr("Size:"), size);
  form->addRow(tr("Resolution:"), dpi_);
  form->addRow(QString(), pixels_);
  form->addRow(tr("Content:"), wholeRun_);
  form->addRow(QString(), asShown_);
  form->addRow(tr("Folder:"), folderRow);
  form->addRow(tr("File name:"), stem_);

  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons_->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(problem_);
  layout->addWidget(buttons_);

  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, &PlotExportDialog::browse);
  for (QCheckBox* box : {torques_, errors_, png_, pdf_, svg_})
    connect(box, &QCheckBox::toggled, this, &PlotExportDialog::updateState);
  for (QSpinBox* box : {width_, height_, dpi_})
    connect(box, &QSpinBox::valueChanged, this, &PlotExportDialog::updateState);
  for (QLineEdit* edit : {folder_, stem_})
    connect(edit, &QLineEdit::textChanged, this, &PlotExportDialog::updateState);
  updateState();
}

PlotExportChoice PlotExportDialog::choice() const {
  PlotExportChoice c;
  c.torques = torques_->isChecked();
  c.errors = errors_->isChecked();
  c.png = png_->isChecked();
  c.pdf = pdf_->isChecked();
  c.svg = svg_->isChecked();
  c.wholeRun = wholeRun_->isChecked();
  c.page.width = width_->value();
  c.page.height = height_->value();
  c.page.dotsPerInch = dpi_->value();
  c.folder = folder_->text().trimmed();
  c.stem = stem_->text().trimmed();
  return c;
}

void PlotExportDialog::browse() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Export plots into"),
                                                           folder_->text());
  if (!folder.isEmpty()) folder_->setText(folder);
}

void PlotExportDialog::updateState() {
  const PlotExportChoice c = choice();
  const double scale = c.page.dotsPerInch / widgets::kLogicalDotsPerInch;
  pixels_->setText(tr("PNG %1 × %2 pixels; PDF/SVG page %3 × %4 in")
                       .arg(std::lround(c.page.width * scale))
                       .arg(std::lround(c.page.height * scale))
                       .arg(c.page.width / widgets::kLogicalDotsPerInch, 0, 'f', 2)
                       .arg(c.page.height / widgets::kLogicalDotsPerInch, 0, 'f', 2));
  QString problem;
  if (!c.torques && !c.errors)
    problem = tr("Choose at least one plot.");
  else if (!c.png && !c.pdf && !c.svg)
    problem = tr("Choose at least one format.");
  else if (auto invalid = widgets::checkExportOptions(c.page))
    problem = QString::fromStdString(*invalid);
  else if (c.folder.isEmpty() || !QFileInfo(c.folder).isDir())
    problem = tr("Choose an existing folder.");
  else if (c.stem.isEmpty() || c.stem.contains(QLatin1Char('/')))
    problem = tr("Give a file name without '/'.");
  problem_->setText(problem);
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

}  // namespace posturelab::gui
