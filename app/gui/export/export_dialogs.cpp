// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/export_dialogs.hpp"

#include <algorithm>

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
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

#include "app/gui/export/trace_export.hpp"

namespace posturelab::gui {

namespace {

/// A spin box for one side of an image [px].
QSpinBox* sideSpin(int value, const char* name, QWidget* parent) {
  auto* spin = new QSpinBox(parent);
  spin->setObjectName(name);
  spin->setRange(1, kMaxExportSide);
  spin->setSuffix(QStringLiteral(" px"));
  spin->setValue(std::max(1, value));
  return spin;
}

/// "W px × H px" in a row.
QHBoxLayout* sizeRow(QSpinBox* width, QSpinBox* height, QWidget* parent) {
  auto* row = new QHBoxLayout;
  row->addWidget(width);
  row->addWidget(new QLabel(QStringLiteral("×"), parent));
  row->addWidget(height);
  row->addStretch(1);
  return row;
}

/// "current view" / "fit the scene" radio buttons in a row; returns the "fit" button.
QRadioButton* viewChoice(QFormLayout* form, QWidget* parent) {
  auto* current = new QRadioButton(QObject::tr("Current view"), parent);
  current->setObjectName("currentViewRadio");
  current->setChecked(true);
  auto* fit = new QRadioButton(QObject::tr("Fit the scene"), parent);
  fit->setObjectName("fitSceneRadio");
  auto* group = new QButtonGroup(parent);
  group->addButton(current);
  group->addButton(fit);
  auto* row = new QHBoxLayout;
  row->addWidget(current);
  row->addWidget(fit);
  row->addStretch(1);
  form->addRow(QObject::tr("View:"), row);
  return fit;
}

/// The path line edit with a "Browse…" button calling `browse`.
template <class Browse>
QLineEdit* pathRow(QFormLayout* form, const QString& label, const QString& path, QWidget* parent,
                   QLabel** labelOut, Browse browse) {
  auto* edit = new QLineEdit(path, parent);
  edit->setObjectName("pathEdit");
  edit->setMinimumWidth(360);
  auto* button = new QPushButton(QObject::tr("Browse…"), parent);
  button->setObjectName("browseButton");
  QObject::connect(button, &QPushButton::clicked, parent, [edit, browse] {
    const QString chosen = browse(edit->text());
    if (!chosen.isEmpty()) edit->setText(chosen);
  });
  auto* row = new QHBoxLayout;
  row->addWidget(edit, 1);
  row->addWidget(button);
  auto* text = new QLabel(label, parent);
  form->addRow(text, row);
  if (labelOut != nullptr) *labelOut = text;
  return edit;
}

QDialogButtonBox* okCancel(QDialog* dialog, QLineEdit* path) {
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, dialog);
  buttons->setObjectName("buttonBox");
  QObject::connect(buttons, &QDialogButtonBox::accepted, dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  auto update = [buttons, path] { buttons->button(QDialogButtonBox::Ok)->setEnabled(!path->text().trimmed().isEmpty()); };
  QObject::connect(path, &QLineEdit::textChanged, dialog, update);
  update();
  return buttons;
}

QString controllerName(ControllerType type) {
  const std::string_view name = toString(type);
  return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

}  // namespace

// ---------------------------------------------------------------- workspace image

WorkspaceExportDialog::WorkspaceExportDialog(const QSize& viewSize, const QString& defaultPath, QWidget* parent)
    : QDialog(parent) {
  setObjectName("workspaceExportDialog");
  setWindowTitle(tr("Export workspace image"));
  auto* form = new QFormLayout;
  format_ = new QComboBox(this);
  format_->setObjectName("formatCombo");
  format_->addItem(tr("PNG image"), static_cast<int>(ImageFormat::Png));
  format_->addItem(tr("SVG drawing"), static_cast<int>(ImageFormat::Svg));
  form->addRow(tr("Format:"), format_);
  width_ = sideSpin(viewSize.width(), "widthSpin", this);
  height_ = sideSpin(viewSize.height(), "heightSpin", this);
  form->addRow(tr("Size:"), sizeRow(width_, height_, this));
  scale_ = new QDoubleSpinBox(this);
  scale_->setObjectName("scaleSpin");
  scale_->setRange(kMinScale, kMaxScale);
  scale_->setSingleStep(0.25);
  scale_->setDecimals(2);
  scale_->setValue(1.0);
  scale_->setSuffix(QStringLiteral(" ×"));
  scale_->setToolTip(tr("PNG pixels and DPI per logical pixel: 2 × gives a sharper image of the "
                        "same physical size"));
  form->addRow(tr("Scale (PNG):"), scale_);
  fit_ = viewChoice(form, this);
  path_ = pathRow(form, tr("File:"), defaultPath, this, nullptr, [this](const QString& current) {
    const bool svg = format_->currentData().toInt() == static_cast<int>(ImageFormat::Svg);
    return QFileDialog::getSaveFileName(this, tr("Export workspace image"), current,
                                        svg ? tr("SVG drawings (*.svg)") : tr("PNG images (*.png)"));
  });
  connect(format_, &QComboBox::currentIndexChanged, this, &WorkspaceExportDialog::onFormatChanged);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(okCancel(this, path_));
}

void WorkspaceExportDialog::onFormatChanged() {
  const bool svg = format_->currentData().toInt() == static_cast<int>(ImageFormat::Svg);
  scale_->setEnabled(!svg);
  const QFileInfo info(path_->text());
  if (!path_->text().isEmpty())
    path_->setText(QDir(info.path()).filePath(info.completeBaseName() + (svg ? ".svg" : ".png")));
}

WorkspaceImageOptions WorkspaceExportDialog::options() const {
  WorkspaceImageOptions options;
  options.format = static_cast<ImageFormat>(format_->currentData().toInt());
  options.size = QSize(width_->value(), height_->value());
  options.scale = scale_->value();
  options.view = fit_->isChecked() ? ExportView::FitScene : ExportView::Current;
  return options;
}

QString WorkspaceExportDialog::path() const { return path_->text().trimmed(); }

// ---------------------------------------------------------------- trace CSV

TraceExportDialog::TraceExportDialog(const std::vector<ControllerType>& controllers, const QString& defaultFolder,
                                     QWidget* parent)
    : QDialog(parent), controllers_(controllers), folder_(defaultFolder) {
  setObjectName("traceExportDialog");
  setWindowTitle(tr("Export trace as CSV"));
  auto* form = new QFormLayout;
  run_ = new QComboBox(this);
  run_->setObjectName("runCombo");
  for (std::size_t k = 0; k < controllers.size(); ++k)
    run_->addItem(k == 0 ? tr("%1 (shown)").arg(controllerName(controllers[k])) : controllerName(controllers[k]),
                  static_cast<int>(k));
  if (controllers.size() > 1) run_->addItem(tr("All controllers: one file each in a folder"), -1);
  form->addRow(tr("Run:"), run_);
  path_ = pathRow(form, tr("File:"), QString(), this, &pathLabel_, [this](const QString& current) {
    if (run() < 0) return QFileDialog::getExistingDirectory(this, tr("Folder for the trace files"), current);
    return QFileDialog::getSaveFileName(this, tr("Export trace as CSV"), current, tr("CSV files (*.csv)"));
  });
  connect(run_, &QComboBox::currentIndexChanged, this, &TraceExportDialog::onRunChanged);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  auto* note = new QLabel(tr("The columns posturelab-cli run --out writes (Help ▸ User guide: Trace and summary files)."), this);
  note->setWordWrap(true);
  layout->addWidget(note);
  layout->addWidget(okCancel(this, path_));
  onRunChanged();
}

void TraceExportDialog::onRunChanged() {
  const int k = run();
  pathLabel_->setText(k < 0 ? tr("Folder:") : tr("File:"));
  path_->setText(k < 0 ? folder_ : QDir(folder_).filePath(traceFileName(controllers_[static_cast<std::size_t>(k)])));
}

int TraceExportDialog::run() const { return run_->currentData().toInt(); }

QString TraceExportDialog::path() const { return path_->text().trimmed(); }

// ---------------------------------------------------------------- animation

AnimationExportDialog::AnimationExportDialog(const QSize& viewSize, double duration, const QString& defaultFolder,
                                             QWidget* parent)
    : QDialog(parent), duration_(duration) {
  setObjectName("animationExportDialog");
  setWindowTitle(tr("Export animation"));
  auto* form = new QFormLayout;
  width_ = sideSpin(viewSize.width(), "widthSpin", this);
  height_ = sideSpin(viewSize.height(), "heightSpin", this);
  form->addRow(tr("Frame size:"), sizeRow(width_, height_, this));
  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName("fpsSpin");
  fps_->setRange(kMinFps, kMaxFps);
  fps_->setDecimals(1);
  fps_->setValue(30.0);
  fps_->setSuffix(tr(" fps"));
  form->addRow(tr("Frame rate:"), fps_);
  frames_ = new QLabel(this);
  frames_->setObjectName("frameCountLabel");
  form->addRow(tr("Frames:"), frames_);
  fit_ = viewChoice(form, this);
  gif_ = new QCheckBox(tr("Also make animation.gif"), this);
  gif_->setObjectName("gifCheck");
  gif_->setToolTip(tr("Written with the frames, 256 colours per frame (frame delay in whole 1/100 s, as GIF "
                      "stores it)"));
  form->addRow(QString(), gif_);
  path_ = pathRow(form, tr("Folder:"), defaultFolder, this, nullptr, [this](const QString& current) {
    return QFileDialog::getExistingDirectory(this, tr("Folder for the frames"), current);
  });
  connect(fps_, &QDoubleSpinBox::valueChanged, this, &AnimationExportDialog::updateFrameCount);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(okCancel(this, path_));
  updateFrameCount();
}

void AnimationExportDialog::updateFrameCount() {
  const int n = animationFrameCount(duration_, fps_->value());
  frames_->setText(tr("%1 (frame-%2 … %3 of %4 s)")
                       .arg(n)
                       .arg(QStringLiteral("0001"))
                       .arg(animationFrameName(n - 1, n))
                       .arg(duration_, 0, 'f', 3));
}

AnimationOptions AnimationExportDialog::options() const {
  AnimationOptions options;
  options.size = QSize(width_->value(), height_->value());
  options.fps = fps_->value();
  options.view = fit_->isChecked() ? ExportView::FitScene : ExportView::Current;
  options.gif = gif_->isChecked();
  return options;
}

QString AnimationExportDialog::folder() const { return path_->text().trimmed(); }

VideoExportDialog::VideoExportDialog(const QString& defaultPath, QWidget* parent) : QDialog(parent) {
  setObjectName("videoExportDialog");
  setWindowTitle(tr("Export video"));
  auto* form = new QFormLayout;
  width_ = sideSpin(1280, "widthSpin", this);
  height_ = sideSpin(720, "heightSpin", this);
  width_->setRange(kMinVideoSide, kMaxVideoWidth);
  height_->setRange(kMinVideoSide, kMaxVideoHeight);
  width_->setSingleStep(2);
  height_->setSingleStep(2);
  form->addRow(tr("Frame size:"), sizeRow(width_, height_, this));
  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName("fpsSpin");
  fps_->setRange(kMinVideoFps, kMaxVideoFps);
  fps_->setDecimals(1);
  fps_->setValue(30.0);
  fps_->setSuffix(tr(" fps"));
  form->addRow(tr("Frame rate:"), fps_);
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName("speedSpin");
  speed_->setRange(kMinVideoSpeed, kMaxVideoSpeed);
  speed_->setDecimals(2);
  speed_->setValue(1.0);
  speed_->setSuffix(tr(" × real time"));
  form->addRow(tr("Speed:"), speed_);
  path_ = pathRow(form, tr("File:"), defaultPath, this, nullptr, [this](const QString& current) {
    return QFileDialog::getSaveFileName(this, tr("Video file"), current, tr("Videos (*.mp4 *.webm *.gif)"));
  });
  path_->setToolTip(tr(".mp4 (H.264), .webm (VP9) or .gif; every run shown is drawn, side by side"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(okCancel(this, path_));
}

RunVideoOptions VideoExportDialog::options() const {
  RunVideoOptions options;
  options.format = runVideoFormatOf(QFileInfo(path()).suffix().toLower().toStdString()).value_or(RunVideoFormat::Mp4);
  options.size = QSize(width_->value(), height_->value());
  options.fps = fps_->value();
  options.speed = speed_->value();
  return options;
}

QString VideoExportDialog::path() const { return path_->text(); }

ReplayExportDialog::ReplayExportDialog(const QString& defaultPath, QWidget* parent) : QDialog(parent) {
  setObjectName("replayExportDialog");
  setWindowTitle(tr("Export interactive replay"));
  auto* form = new QFormLayout;
  path_ = pathRow(form, tr("File:"), defaultPath, this, nullptr, [this](const QString& current) {
    return QFileDialog::getSaveFileName(this, tr("Interactive replay"), current, tr("Web pages (*.html)"));
  });
  path_->setToolTip(tr("One HTML file that opens in any browser, with nothing to download"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(okCancel(this, path_));
}

QString ReplayExportDialog::path() const { return path_->text(); }

}  // namespace posturelab::gui
