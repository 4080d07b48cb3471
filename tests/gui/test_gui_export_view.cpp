// SPDX-License-Identifier: GPL-3.0-or-later
// File ▸ Export for the workspace, on the real main window: workspace PNG / SVG (painted by the
// widget's own painter, compared with WorkspaceView::grab()), trace CSV (byte-identical to the
// engine's traceToCsv and to posturelab-cli run --out), animation frames and GIF (worker
// thread, cancel), failing writes (RLIMIT_FSIZE) and the menu actions with their dialogs.
// Export times are printed (qInfo), never asserted.

#include <QAbstractButton>
#include <QCheckBox>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <memory>

#include <algorithm>
#include <cstring>

#include <gif_lib.h>

#include "app/gui/export/animation_exporter.hpp"
#include "app/gui/export/export_dialogs.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/presenters/playback_frame.hpp"
#include "app/gui/export/trace_export.hpp"
#include "app/gui/export/view_export_controller.hpp"
#include "app/gui/export/workspace_image_export.hpp"
#include "posturelab/io/trace_csv.hpp"
#include "widgets/trace_series.hpp"
#include "widgets/view_palette.hpp"
#include "widgets/workspace_view.hpp"
#include "support/file_size_limit.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/top_level_widgets.hpp"
#include "support/file_bytes.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a simulation, an export or the CLI before failing [ms] (turns a hang
/// into a failure; not a timing limit).
constexpr int kWait = 120000;
/// Largest RGB channel difference between the exported PNG and grab() at the widget's own
/// size and view: 0. Both are the same painter on an ARGB32-premultiplied raster of the same
/// size, font and DPI, so not one pixel may differ.
constexpr int kGrabChannelTolerance = 0;
/// A pixel counts as "arm blue" within this channel distance of the palette's arm colour
/// (anti-aliasing at the capsule's centre line leaves it exact; SVG rasterisation may shift it).
constexpr int kArmColourTolerance = 12;
/// File size limit for the failing-write tests [bytes]: far below any trace or image here.
constexpr rlim_t kTinyFileLimit = 200;

using posturelab::testing::readBytes;

using posturelab::testing::writeBytes;

int channelDistance(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

/// Largest channel difference over all pixels, and how many pixels differ at all; {256, -1}
/// when either image is empty (a file that did not load) or the sizes differ.
std::pair<int, int> compareImages(const QImage& a, const QImage& b) {
  if (a.isNull() || b.isNull() || a.size() != b.size()) return {256, -1};
  int worst = 0, differing = 0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  for (int row = 0; row < x.height(); ++row)
    for (int col = 0; col < x.width(); ++col) {
      const int d = channelDistance(x.pixel(col, row), y.pixel(col, row));
      worst = std::max(worst, d);
      if (d > 0) ++differing;
    }
  return {worst, differing};
}

/// The middle of link `link` (0-based) of `joints` [m], in pixels of `view`.
QPointF linkMiddle(const QVector<QPointF>& joints, int link, const widgets::WorkspaceTransform& view) {
  return view.toPixel((joints[link] + joints[link + 1]) / 2.0);
}

bool isArmBlue(QRgb pixel) { return channelDistance(pixel, widgets::viewPalette().arm.rgb()) <= kArmColourTolerance; }
/// Arm blue within one pixel of `at` (a thin capsule's centre falls between pixels).
bool armBlueNear(const QImage& image, QPoint at) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (image.rect().contains(at + QPoint(dx, dy)) && isArmBlue(image.pixel(at + QPoint(dx, dy)))) return true;
  return false;
}

/// Runs the CLI; true when it exits 0.
bool runCli(const QStringList& arguments, QString* output = nullptr) {
  QProcess cli;
  cli.setProcessChannelMode(QProcess::MergedChannels);
  cli.start(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
  if (!cli.waitForFinished(kWait)) return false;
  if (output != nullptr) *output = QString::fromLocal8Bit(cli.readAll());
  return cli.exitStatus() == QProcess::NormalExit && cli.exitCode() == 0;
}

/// The top-level widget of type T named `name` once it is shown (events processed meanwhile).
template <class T>
T* waitForTopLevel(const char* name) {
  return posturelab::testing::waitForTopLevel<T>(name, kWait);
}

/// The viewBox attribute of an SVG file's root element.
QString svgViewBox(const QByteArray& svg) {
  QXmlStreamReader xml(svg);
  while (!xml.atEnd())
    if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("svg"))
      return xml.attributes().value("viewBox").toString();
  return {};
}

}  // namespace

class TestGuiExportView : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanupTestCase();
  void init();

  void pngHasRequestedSizeAndScale();
  void svgParsesWithViewBoxAndArm();
  void pngEqualsGrabWithoutChrome();
  void fitSceneShowsTheWholeReach();
  void traceCsvMatchesEngineAndCli();
  void traceCsvPerControllerWithCompare();
  void traceCsvThroughMenuDialog();
  void failingWriteKeepsOldFile();
  void imageIntoFileParentFails();
  void workspaceImageThroughMenuDialog();
  void animationFramesCountSizeAndMotion();
  void animationCancelLeavesWholeFrames();
  void animationAsksBeforeOverwritingFrames();
  void animationGifHasFrameCount();
  void animationThroughMenuDialogAndTiming();

 private:
  ViewExportController* controller() const { return window_->findChild<ViewExportController*>("viewExportController"); }
  widgets::WorkspaceView* view() const { return window_->workspaceView(); }
  /// Waits for the animation exporter's `finished`.
  bool waitAnimation(QSignalSpy& finished) {
    return finished.count() > 0 || finished.wait(kWait);
  }
  QString scenePath() const { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }
  testing::IsolatedSettings settings_;
  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

void TestGuiExportView::initTestCase() {
  QVERIFY(settings_.install("test_gui_export_view"));
  QVERIFY(files_.isValid());
  window_ = testing::windowOnFile(scenePath(), QSize(1400, 900), kWait);
  QVERIFY(window_ != nullptr);
  QVERIFY(controller() != nullptr);
}

void TestGuiExportView::cleanupTestCase() { window_.reset(); }

void TestGuiExportView::init() {
  // Every test starts from the paper run, compare off, nothing selected, mid-run.
  if (window_->compareAction()->isChecked()) {
    window_->setCompare(false);
    QVERIFY(window_->waitUntilIdle(kWait));
  }
  window_->selectWaypoint(-1);
  view()->setSelectedObstacle(-1);
  window_->clock()->setTime(3.0);
  QCoreApplication::processEvents();
  QVERIFY(window_->result() != nullptr);
  QCOMPARE(window_->result()->runs.size(), std::size_t{1});
}

void TestGuiExportView::pngHasRequestedSizeAndScale() {
  const QString path = files_.filePath("size.png");
  WorkspaceImageOptions options;
  options.size = QSize(800, 500);
  QVERIFY(controller()->exportImage(path, options));
  QImage image(path);
  QCOMPARE(image.size(), QSize(800, 500));

  options.scale = 2.0;
  QVERIFY(controller()->exportImage(path, options));
  image = QImage(path);
  QCOMPARE(image.size(), QSize(1600, 1000));
  // DPI × scale in the file: the same physical size as the 1× image
  const double dpi = image.dotsPerMeterX() * 0.0254;
  QVERIFY2(std::abs(dpi - 2.0 * view()->logicalDpiX()) < 1.0, qPrintable(QString::number(dpi)));
}

void TestGuiExportView::svgParsesWithViewBoxAndArm() {
  const QString path = files_.filePath("workspace.svg");
  WorkspaceImageOptions options;
  options.format = ImageFormat::Svg;
  options.size = QSize(900, 600);
  QVERIFY(controller()->exportImage(path, options));
  QSvgRenderer renderer(path);
  QVERIFY(renderer.isValid());
  QCOMPARE(renderer.viewBox(), QRect(0, 0, 900, 600));
  // width/height are written in mm with a few digits: they read back within a pixel
  QVERIFY2(std::abs(renderer.defaultSize().width() - 900) <= 1 && std::abs(renderer.defaultSize().height() - 600) <= 1,
           qPrintable(QString("%1 x %2").arg(renderer.defaultSize().width()).arg(renderer.defaultSize().height())));
  QCOMPARE(svgViewBox(readBytes(path)), QStringLiteral("0 0 900 600"));

  // The arm: rasterise the SVG and find arm blue in the middle of every link of the arm shown.
  QImage raster(900, 600, QImage::Format_ARGB32_Premultiplied);
  raster.fill(Qt::white);
  {
    QPainter painter(&raster);
    renderer.render(&painter);
  }
  const WorkspaceSnapshot snapshot = snapshotOf(*view());
  const widgets::WorkspaceTransform transform = exportTransform(snapshot, options.size, ExportView::Current);
  const QVector<QPointF>& arm = snapshot.frame.actualArm;
  QVERIFY(arm.size() == 11);
  for (int link = 0; link + 1 < arm.size(); ++link) {
    const QPoint at = linkMiddle(arm, link, transform).toPoint();
    QVERIFY2(isArmBlue(raster.pixel(at)), qPrintable(QString("link %1 at (%2, %3): #%4")
                                                          .arg(link + 1)
                                                          .arg(at.x())
                                                          .arg(at.y())
                                                          .arg(raster.pixel(at), 8, 16)));
  }
}

void TestGuiExportView::pngEqualsGrabWithoutChrome() {
  const QString path = files_.filePath("grab.png");
  WorkspaceImageOptions options;
  options.size = view()->size();
  QCOMPARE(view()->devicePixelRatio(), 1.0);

  // With an obstacle and a waypoint selected the widget shows handles; the export does not.
  window_->selectWaypoint(1);
  view()->setSelectedObstacle(0);
  QCoreApplication::processEvents();
  QVERIFY(view()->chrome().waypointIndex == 1 && view()->chrome().selectedObstacle == 0);
  const QImage withChrome = view()->grab().toImage();
  QVERIFY(controller()->exportImage(path, options));
  const QImage exported(path);
  QCOMPARE(exported.size(), withChrome.size());
  QVERIFY(compareImages(exported, withChrome).second > 0);

  // The same view with nothing selected has no chrome: the export must equal its grab().
  view()->setSelectedObstacle(-1);
  window_->selectWaypoint(-1);
  QCoreApplication::processEvents();
  const QImage grabbed = view()->grab().toImage();
  QVERIFY(controller()->exportImage(path, options));
  const auto [worst, differing] = compareImages(QImage(path), grabbed);
  qInfo("export vs grab() at %dx%d: %d pixels differ, worst channel difference %d", grabbed.width(),
        grabbed.height(), differing, worst);
  QVERIFY(worst <= kGrabChannelTolerance);
}

void TestGuiExportView::fitSceneShowsTheWholeReach() {
  // Zoomed far in, "current view" misses the base; "fit the scene" shows the reach disc.
  const QPointF centre = view()->viewCentre();
  const double zoom = view()->pixelsPerMetre();
  view()->setView(QPointF(0.6, 0.4), 5000.0);
  WorkspaceImageOptions options;
  options.size = QSize(400, 300);
  options.view = ExportView::FitScene;
  const WorkspaceSnapshot snapshot = snapshotOf(*view());
  const widgets::WorkspaceTransform fitted = exportTransform(snapshot, options.size, ExportView::FitScene);
  const QRectF bounds = widgets::workspaceBounds(snapshot.frame);
  for (const QPointF corner : {bounds.topLeft(), bounds.bottomRight()}) {
    const QPointF p = fitted.toPixel(corner);
    QVERIFY(p.x() >= 0 && p.x() <= 400 && p.y() >= 0 && p.y() <= 300);
  }
  const QString path = files_.filePath("fit.png");
  QVERIFY(controller()->exportImage(path, options));
  const QImage image(path);
  const QPoint base = fitted.toPixel(snapshot.frame.actualArm.front()).toPoint();
  QVERIFY(QRect(0, 0, 400, 300).contains(base));
  const QPoint link = linkMiddle(snapshot.frame.actualArm, 4, fitted).toPoint();
  QVERIFY(isArmBlue(image.pixel(link)));
  view()->setView(centre, zoom);
}

void TestGuiExportView::traceCsvMatchesEngineAndCli() {
  const auto result = window_->result();
  const QString path = files_.filePath("gui-trace.csv");
  QVERIFY(controller()->exportTrace(0, path));
  const QByteArray gui = readBytes(path);
  QVERIFY(!gui.isEmpty());
  const std::string engine = traceToCsv(result->runs[0].trace);
  QCOMPARE(gui, QByteArray::fromStdString(engine));

  const QString out = files_.filePath("cli-feedforward");
  QString log;
  QVERIFY2(runCli({"run", scenePath(), "--controller", "feedforward", "--out", out}, &log), qPrintable(log));
  const QByteArray cli = readBytes(QDir(out).filePath("trace-feedforward.csv"));
  QVERIFY(!cli.isEmpty());
  QCOMPARE(gui.size(), cli.size());
  QVERIFY(gui == cli);
  // docs/design.md §4's header starts the file
  QVERIFY(gui.startsWith("t,z,zdot,zddot,a1_des,a2_des,alpha0_des,a1,a2,alpha0,posture_error,"
                         "tip_x_des,tip_y_des,tip_x,tip_y,tip_error,q_des_1,"));
}

void TestGuiExportView::traceCsvPerControllerWithCompare() {
  window_->setCompare(true);
  QVERIFY(window_->waitUntilIdle(kWait));
  const auto result = window_->result();
  QCOMPARE(result->runs.size(), std::size_t{4});
  const QString folder = files_.filePath("gui-all");
  QVERIFY(controller()->exportTrace(-1, folder));
  const QString out = files_.filePath("cli-all");
  QString log;
  QVERIFY2(runCli({"run", scenePath(), "--controller", "all", "--out", out}, &log), qPrintable(log));
  for (const SimulationRun& run : result->runs) {
    const QString name = traceFileName(run.controller);
    const QByteArray gui = readBytes(QDir(folder).filePath(name));
    QVERIFY2(!gui.isEmpty(), qPrintable(name));
    QVERIFY2(gui == readBytes(QDir(out).filePath(name)), qPrintable(name));
  }
}

void TestGuiExportView::traceCsvThroughMenuDialog() {
  const QString path = files_.filePath("menu-trace.csv");
  QMetaObject::invokeMethod(controller()->traceCsvAction(), &QAction::trigger, Qt::QueuedConnection);
  auto* dialog = waitForTopLevel<TraceExportDialog>("traceExportDialog");
  QVERIFY(dialog != nullptr);
  auto* combo = dialog->findChild<QComboBox*>("runCombo");
  QVERIFY(combo != nullptr);
  QCOMPARE(combo->count(), 1);  // compare off: only the run shown, no "all"
  auto* edit = dialog->findChild<QLineEdit*>("pathEdit");
  QVERIFY(edit != nullptr);
  QVERIFY(edit->text().endsWith("trace-feedforward.csv"));
  edit->clear();
  QTest::keyClicks(edit, path);
  QSignalSpy exported(controller(), &ViewExportController::exported);
  dialog->findChild<QDialogButtonBox*>("buttonBox")->button(QDialogButtonBox::Ok)->click();
  QVERIFY(exported.count() == 1 || exported.wait(kWait));
  QVERIFY(exported.at(0).at(0).toBool());
  QCOMPARE(readBytes(path), QByteArray::fromStdString(traceToCsv(window_->result()->runs[0].trace)));
}

void TestGuiExportView::failingWriteKeepsOldFile() {
  const QString path = files_.filePath("kept.csv");
  const QByteArray old = "old contents\n";
  QVERIFY(writeBytes(path, old));
  bool ok = true;
  {
    testing::FileSizeLimit limit(kTinyFileLimit);
    QVERIFY(limit.installed());
    ok = controller()->exportTrace(0, path);
  }
  QVERIFY(!ok);
  QCOMPARE(readBytes(path), old);
  // no temporary left next to it
  QCOMPARE(QDir(files_.path()).entryList({"kept.csv*"}, QDir::Files | QDir::Hidden).size(), 1);
  const QString message = window_->statusBar()->currentMessage();
  QVERIFY2(message.contains(path), qPrintable(message));
  auto* box = window_->findChild<QMessageBox*>("exportErrorBox");
  QVERIFY(box != nullptr);
  QVERIFY2(box->text().contains(path), qPrintable(box->text()));
  box->close();
  QCoreApplication::processEvents();

  // the same for a PNG
  const QString png = files_.filePath("kept.png");
  QVERIFY(writeBytes(png, old));
  {
    testing::FileSizeLimit limit(kTinyFileLimit);
    ok = controller()->exportImage(png, WorkspaceImageOptions{});
  }
  QVERIFY(!ok);
  QCOMPARE(readBytes(png), old);
  QVERIFY(window_->statusBar()->currentMessage().contains(png));
  if (auto* other = window_->findChild<QMessageBox*>("exportErrorBox")) other->close();
  QCoreApplication::processEvents();
}

void TestGuiExportView::imageIntoFileParentFails() {
  // The parent "folder" is a regular file: no write can succeed, even as root.
  const QString notFolder = files_.filePath("plain-file");
  QVERIFY(writeBytes(notFolder, "x"));
  const QString path = notFolder + "/image.svg";
  WorkspaceImageOptions options;
  options.format = ImageFormat::Svg;
  const auto done = exportWorkspaceImage(path, *view(), options);
  QVERIFY(!done.ok());
  QVERIFY2(QString::fromStdString(done.error()).contains(path), done.error().c_str());
  QCOMPARE(readBytes(notFolder), QByteArray("x"));
}

void TestGuiExportView::workspaceImageThroughMenuDialog() {
  const QString path = files_.filePath("menu-image.png");
  // File ▸ Export ▸ Workspace image… from the menu itself
  QMenu* menu = window_->exportMenu();
  QVERIFY(menu->actions().contains(controller()->workspaceImageAction()));
  QVERIFY(menu->actions().contains(controller()->traceCsvAction()));
  QVERIFY(menu->actions().contains(controller()->animationAction()));
  QMetaObject::invokeMethod(controller()->workspaceImageAction(), &QAction::trigger, Qt::QueuedConnection);
  auto* dialog = waitForTopLevel<WorkspaceExportDialog>("workspaceExportDialog");
  QVERIFY(dialog != nullptr);
  // defaults: the view's size, PNG, current view
  QCOMPARE(dialog->findChild<QSpinBox*>("widthSpin")->value(), view()->width());
  QCOMPARE(dialog->findChild<QSpinBox*>("heightSpin")->value(), view()->height());
  dialog->findChild<QSpinBox*>("widthSpin")->setValue(333);
  dialog->findChild<QSpinBox*>("heightSpin")->setValue(222);
  dialog->findChild<QDoubleSpinBox*>("scaleSpin")->setValue(1.5);
  QTest::mouseClick(dialog->findChild<QRadioButton*>("fitSceneRadio"), Qt::LeftButton);
  auto* edit = dialog->findChild<QLineEdit*>("pathEdit");
  edit->setText(path);
  QSignalSpy exported(controller(), &ViewExportController::exported);
  QTest::keyClick(edit, Qt::Key_Return);
  QVERIFY(exported.count() == 1 || exported.wait(kWait));
  QVERIFY(exported.at(0).at(0).toBool());
  QCOMPARE(QImage(path).size(), QSize(500, 333));  // 333 × 222 at 1.5 ×

  // SVG through the same dialog: the suffix follows the format
  QMetaObject::invokeMethod(controller()->workspaceImageAction(), &QAction::trigger, Qt::QueuedConnection);
  dialog = waitForTopLevel<WorkspaceExportDialog>("workspaceExportDialog");
  QVERIFY(dialog != nullptr);
  dialog->findChild<QLineEdit*>("pathEdit")->setText(path);
  dialog->findChild<QComboBox*>("formatCombo")->setCurrentIndex(1);
  QCOMPARE(dialog->findChild<QLineEdit*>("pathEdit")->text(), files_.filePath("menu-image.svg"));
  QVERIFY(!dialog->findChild<QDoubleSpinBox*>("scaleSpin")->isEnabled());
  dialog->findChild<QDialogButtonBox*>("buttonBox")->button(QDialogButtonBox::Ok)->click();
  QVERIFY(exported.count() == 2 || exported.wait(kWait));
  QVERIFY(QSvgRenderer(files_.filePath("menu-image.svg")).isValid());
}

void TestGuiExportView::animationFramesCountSizeAndMotion() {
  const QString folder = files_.filePath("frames");
  AnimationOptions options;
  options.size = QSize(320, 240);  // large enough that the legend does not cover the arm
  options.fps = 10.0;
  options.view = ExportView::FitScene;
  QSignalSpy finished(controller()->animationExporter(), &AnimationExporter::finished);
  QVERIFY(controller()->exportAnimation(folder, options));
  QVERIFY(waitAnimation(finished));
  const AnimationOutcome outcome = controller()->animationExporter()->outcome();
  QVERIFY2(outcome.ok, qPrintable(outcome.error));
  // 8 s × 10 fps: t = 0, 0.1, …, 8.0 → 81 frames (both ends included)
  const auto result = window_->result();
  const SimulationRun& run = result->runs[0];
  const double duration = (run.trace.rows() - 1) * run.dt;
  QCOMPARE(duration, 8.0);
  QCOMPARE(outcome.frames, 81);
  const QStringList names = QDir(folder).entryList(QDir::Files | QDir::Hidden, QDir::Name);
  QCOMPARE(names.size(), 81);
  QCOMPARE(names.front(), QStringLiteral("frame-0001.png"));
  QCOMPARE(names.back(), QStringLiteral("frame-0081.png"));

  const WorkspaceSnapshot snapshot = snapshotOf(*view());
  const widgets::WorkspaceTransform transform = exportTransform(snapshot, options.size, ExportView::FitScene);
  PlaybackFrameBuilder builder(result->scene, run);
  QImage previous;
  int moving = 0;
  for (int k = 0; k < outcome.frames; ++k) {
    const QImage frame(QDir(folder).filePath(names[k]));
    QCOMPARE(frame.size(), options.size);
    // the actual arm of row round(t/dt) at t = k/fps is drawn where the trace says
    const widgets::WorkspaceFrame expected = builder.frameAt(k / options.fps, snapshot.frame);
    QVERIFY2(armBlueNear(frame, linkMiddle(expected.actualArm, 2, transform).toPoint()), qPrintable(names[k]));
    if (k > 0) {
      // the arm moves on (0, T): the tip moves between successive frames, so does the image
      const int row = builder.rowAt(k / options.fps), before = builder.rowAt((k - 1) / options.fps);
      const QPointF tipNow(run.trace.value(row, kColTipX), run.trace.value(row, kColTipY));
      const QPointF tipBefore(run.trace.value(before, kColTipX), run.trace.value(before, kColTipY));
      if (QLineF(tipNow, tipBefore).length() * transform.pixelsPerMetre > 0.5) {
        QVERIFY2(frame != previous, qPrintable(QString("frame %1 equals frame %2").arg(k + 1).arg(k)));
        ++moving;
      }
    }
    previous = frame;
  }
  qInfo("%d of %d successive frame pairs with the tip moving by more than half a pixel, all different",
        moving, outcome.frames - 1);
  QVERIFY(moving >= outcome.frames / 2);
}

void TestGuiExportView::animationCancelLeavesWholeFrames() {
  const QString folder = files_.filePath("cancelled");
  AnimationOptions options;  // 640 × 480 at 30 fps: 241 frames
  AnimationExporter* exporter = controller()->animationExporter();
  QSignalSpy finished(exporter, &AnimationExporter::finished);
  // Cancel through the progress dialog's button once a few frames are on disk.
  bool clicked = false;
  connect(exporter, &AnimationExporter::progress, this, [&clicked](int written, int) {
    if (written != 3) return;
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* progress = qobject_cast<QProgressDialog*>(w); progress && w->objectName() == "animationProgressDialog")
        if (auto* button = progress->findChild<QPushButton*>()) {
          button->click();
          clicked = true;
        }
  });
  QVERIFY(controller()->exportAnimation(folder, options));
  QVERIFY(waitAnimation(finished));
  disconnect(exporter, &AnimationExporter::progress, this, nullptr);
  QVERIFY(clicked);
  const AnimationOutcome outcome = exporter->outcome();
  QVERIFY(outcome.cancelled);
  QVERIFY(!outcome.ok);
  QVERIFY(outcome.framesWritten >= 3 && outcome.framesWritten < outcome.frames);
  const QStringList names = QDir(folder).entryList(QDir::Files | QDir::Hidden, QDir::Name);
  QCOMPARE(names.size(), outcome.framesWritten);  // no temporaries, no partial frame
  for (int k = 0; k < names.size(); ++k) {
    QCOMPARE(names[k], animationFrameName(k, outcome.frames));
    QImageReader reader(QDir(folder).filePath(names[k]));
    QImage image = reader.read();
    QVERIFY2(!image.isNull(), qPrintable(names[k] + ": " + reader.errorString()));
    QCOMPARE(image.size(), options.size);
  }
  const QString message = window_->statusBar()->currentMessage();
  QVERIFY2(message.contains(QString("%1 of %2 frames").arg(outcome.framesWritten).arg(outcome.frames)),
           qPrintable(message));
}

void TestGuiExportView::animationAsksBeforeOverwritingFrames() {
  const QString folder = files_.filePath("existing");
  QVERIFY(QDir().mkpath(folder));
  const QString old = QDir(folder).filePath("frame-0001.png");
  QVERIFY(writeBytes(old, "not a frame"));
  AnimationOptions options;
  options.size = QSize(64, 48);
  options.fps = 2.0;
  // the exporter alone refuses
  AnimationExporter standalone;
  AnimationSource source{window_->result(), 0, snapshotOf(*view())};
  QVERIFY(!standalone.start(folder, source, options));
  QVERIFY(standalone.lastError().contains("frame-*.png"));

  // the controller asks; No keeps the frames
  QVERIFY(!controller()->exportAnimation(folder, options));
  auto* box = waitForTopLevel<QMessageBox>("overwriteFramesBox");
  QVERIFY(box != nullptr);
  box->button(QMessageBox::No)->click();
  QCoreApplication::processEvents();
  QCOMPARE(readBytes(old), QByteArray("not a frame"));

  // Yes replaces them
  QSignalSpy finished(controller()->animationExporter(), &AnimationExporter::finished);
  QVERIFY(!controller()->exportAnimation(folder, options));
  box = waitForTopLevel<QMessageBox>("overwriteFramesBox");
  QVERIFY(box != nullptr);
  box->button(QMessageBox::Yes)->click();
  QVERIFY(waitAnimation(finished));
  QVERIFY(controller()->animationExporter()->outcome().ok);
  QCOMPARE(existingFrames(folder).size(), 17);  // 8 s × 2 fps + 1
  QCOMPARE(QImage(old).size(), options.size);
}

void TestGuiExportView::animationGifHasFrameCount() {
  // In-process GIF (giflib + libimagequant), read back with giflib: frame count, size, delay, loop.
  const QString folder = files_.filePath("gif");
  AnimationOptions options;
  options.size = QSize(120, 90);
  options.fps = 5.0;
  options.gif = true;
  QSignalSpy finished(controller()->animationExporter(), &AnimationExporter::finished);
  QVERIFY(controller()->exportAnimation(folder, options));
  QVERIFY(waitAnimation(finished));
  const AnimationOutcome outcome = controller()->animationExporter()->outcome();
  QVERIFY2(outcome.ok, qPrintable(outcome.error));
  QCOMPARE(outcome.frames, 41);
  QCOMPARE(outcome.gifPath, QDir(folder).filePath("animation.gif"));
  int error = 0;
  GifFileType* gif = DGifOpenFileName(outcome.gifPath.toLocal8Bit().constData(), &error);
  QVERIFY2(gif != nullptr, GifErrorString(error));
  QCOMPARE(DGifSlurp(gif), GIF_OK);
  QCOMPARE(gif->ImageCount, 41);
  QCOMPARE(gif->SWidth, options.size.width());
  QCOMPARE(gif->SHeight, options.size.height());
  bool loops = false;
  for (int k = 0; k < gif->ImageCount; ++k) {
    const SavedImage& frame = gif->SavedImages[k];
    QCOMPARE(frame.ImageDesc.Width, options.size.width());
    QCOMPARE(frame.ImageDesc.Height, options.size.height());
    QVERIFY(frame.ImageDesc.ColorMap != nullptr);  // each frame brings its palette
    GraphicsControlBlock control{};
    QCOMPARE(DGifSavedExtensionToGCB(gif, k, &control), GIF_OK);
    QCOMPARE(control.DelayTime, 20);  // 100/5 = 20 centiseconds per frame
    for (int e = 0; e < frame.ExtensionBlockCount; ++e) {
      const ExtensionBlock& block = frame.ExtensionBlocks[e];
      if (block.Function == APPLICATION_EXT_FUNC_CODE && block.ByteCount == 11 &&
          std::memcmp(block.Bytes, "NETSCAPE2.0", 11) == 0)
        loops = true;
    }
  }
  // The first frame is not all one colour: the arm and the obstacles were drawn.
  const SavedImage& first = gif->SavedImages[0];
  const auto pixels = static_cast<std::size_t>(first.ImageDesc.Width) * static_cast<std::size_t>(first.ImageDesc.Height);
  QVERIFY(std::any_of(first.RasterBits, first.RasterBits + pixels, [&](GifByteType b) { return b != first.RasterBits[0]; }));
  DGifCloseFile(gif, &error);
  QVERIFY(loops);
  // no temporary left behind
  QCOMPARE(QDir(folder).entryList({".animation.gif.tmp-*"}, QDir::Files | QDir::Hidden).size(), 0);
}

void TestGuiExportView::animationThroughMenuDialogAndTiming() {
  // The paper run at 640 × 480, 30 fps, through File ▸ Export ▸ Animation…; the time is printed.
  // No GIF here: animationGifHasFrameCount checks the GIF on small frames.
  // POSTURELAB_ANIMATION_DIR keeps the frames for a look (or a GIF by hand) after the test.
  const QString kept = qEnvironmentVariable("POSTURELAB_ANIMATION_DIR");
  const QString folder = kept.isEmpty() ? files_.filePath("paper-animation") : kept;
  QMetaObject::invokeMethod(controller()->animationAction(), &QAction::trigger, Qt::QueuedConnection);
  auto* dialog = waitForTopLevel<AnimationExportDialog>("animationExportDialog");
  QVERIFY(dialog != nullptr);
  auto* gif = dialog->findChild<QCheckBox*>("gifCheck");
  QVERIFY(gif != nullptr);
  QVERIFY(gif->isEnabled());
  QVERIFY(gif->toolTip().contains("256 colours"));
  gif->setChecked(false);
  QCOMPARE(dialog->findChild<QDoubleSpinBox*>("fpsSpin")->value(), 30.0);
  QVERIFY(dialog->findChild<QLabel*>("frameCountLabel")->text().startsWith("241"));
  dialog->findChild<QSpinBox*>("widthSpin")->setValue(640);
  dialog->findChild<QSpinBox*>("heightSpin")->setValue(480);
  dialog->findChild<QLineEdit*>("pathEdit")->setText(folder);
  QSignalSpy finished(controller()->animationExporter(), &AnimationExporter::finished);
  dialog->findChild<QDialogButtonBox*>("buttonBox")->button(QDialogButtonBox::Ok)->click();
  QVERIFY(waitAnimation(finished));
  const AnimationOutcome outcome = controller()->animationExporter()->outcome();
  QVERIFY2(outcome.ok, qPrintable(outcome.error));
  QCOMPARE(outcome.frames, 241);
  QCOMPARE(existingFrames(folder).size(), 241);
  QCOMPARE(QImage(QDir(folder).filePath("frame-0241.png")).size(), QSize(640, 480));
  qInfo("paper animation 640x480 at 30 fps: %d frames in %.2f s", outcome.frames, outcome.seconds);
  QVERIFY(window_->statusBar()->currentMessage().contains("241 frames"));
}

QTEST_MAIN(TestGuiExportView)
#include "test_gui_export_view.moc"
