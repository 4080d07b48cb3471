// SPDX-License-Identifier: GPL-3.0-or-later
// Plot export: the renderer's formats, sizes and resolutions; `posturelab-cli run --plots`; the
// File ▸ Export ▸ Plots dialog driven with real events; GUI and CLI figures pixel-identical;
// failing writes; legends beside the data, never over it.

#include <QApplication>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFontInfo>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <memory>

#include <sys/resource.h>

#include "app/gui/main_window.hpp"
#include "app/gui/export/plot_exporter.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/simulation.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/plot_export.hpp"
#include "widgets/run_figures.hpp"
#include "widgets/torque_plot.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/file_bytes.hpp"

#include <qcustomplot.h>

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Turns a hang into a failure [ms]; not a timing limit.
constexpr int kWait = 60000;

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

struct Outcome {
  int exitCode = -1;
  QString out, err;
};

Outcome runCli(const QStringList& arguments) {
  QProcess process;
  // the CLI chooses the offscreen platform itself: make sure it is not inherited from us
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.remove(QStringLiteral("QT_QPA_PLATFORM"));
  environment.remove(QStringLiteral("DISPLAY"));
  process.setProcessEnvironment(environment);
  process.start(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
  if (!process.waitForFinished(kWait)) return {};
  return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
          QString::fromUtf8(process.readAllStandardError())};
}

SimulationRun simulatePaper(ControllerType controller) {
  auto scene = loadSceneFile(paperScene().toStdString());
  if (!scene) qFatal("%s", scene.error().c_str());
  auto run = simulate(*scene, controller);
  if (!run) qFatal("%s", run.error().c_str());
  return std::move(run.value());
}

using posturelab::testing::readBytes;

/// The first PDF MediaBox as "w h" in points.
QString mediaBox(const QByteArray& pdf) {
  const int at = pdf.indexOf("/MediaBox");
  if (at < 0) return {};
  const int open = pdf.indexOf('[', at), close = pdf.indexOf(']', at);
  const QStringList numbers = QString::fromLatin1(pdf.mid(open + 1, close - open - 1))
                                  .split(QLatin1Char(' '), Qt::SkipEmptyParts);
  if (numbers.size() != 4) return {};
  return QStringLiteral("%1 %2").arg(numbers[2].toDouble()).arg(numbers[3].toDouble());
}

/// Pixels that differ between two images of the same size (−1 if the sizes differ or either
/// image is empty, e.g. a file that did not load: two of those are not "identical").
long differingPixels(const QImage& a, const QImage& b) {
  if (a.isNull() || b.isNull() || a.size() != b.size()) return -1;
  const QImage x = a.convertToFormat(QImage::Format_ARGB32);
  const QImage y = b.convertToFormat(QImage::Format_ARGB32);
  long count = 0;
  for (int row = 0; row < x.height(); ++row)
    for (int col = 0; col < x.width(); ++col) count += x.pixel(col, row) != y.pixel(col, row);
  return count;
}

/// Count of pixels whose colour is not (near) white or grey: data curves.
long colouredPixels(const QImage& image) {
  long count = 0;
  for (int row = 0; row < image.height(); ++row)
    for (int col = 0; col < image.width(); ++col) {
      const QColor c = image.pixelColor(col, row);
      count += c.hsvSaturation() > 80 && c.value() > 60;
    }
  return count;
}

}  // namespace

class TestGuiPlotExport : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();

  void pngHasRequestedPixelsAndResolution();
  void svgAndPdfHaveRequestedPage();
  void badOptionsAreRefusedByName();
  void failingWriteLeavesOldFile();
  void legendsStayBesideTheData();

  void cliWritesEveryFigureInEveryFormat();
  void cliWritesThePhasePlaneOfATimeOptimalScene();
  void cliRefusesBadPlotOptions();

  void dialogExportMatchesCliPixelForPixel();
  void compareExportMatchesCliAll();
  void asShownExportFollowsPlayback();
  void exportIntoMissingFolderTellsUser();

 private:
  std::unique_ptr<MainWindow> openWindow();
  testing::IsolatedSettings settings_;
};

void TestGuiPlotExport::initTestCase() {
  QVERIFY(settings_.install("test_gui_plot_export"));
}

std::unique_ptr<MainWindow> TestGuiPlotExport::openWindow() {
  auto window = testing::windowOnFile(paperScene(), QSize(1400, 900), kWait);
  if (window == nullptr || !window->result()) return nullptr;
  return window;
}

void TestGuiPlotExport::pngHasRequestedPixelsAndResolution() {
  const SimulationRun run = simulatePaper(ControllerType::Feedforward);
  widgets::FigureOptions figure;
  figure.page.width = 800;
  figure.page.height = 500;
  for (double dpi : {96.0, 192.0, 300.0}) {
    figure.page.dotsPerInch = dpi;
    auto bytes = widgets::renderTorqueFigure(run, widgets::PlotFormat::Png, figure);
    QVERIFY2(bytes.ok(), bytes.error().c_str());
    QImage image;
    QVERIFY(image.loadFromData(*bytes, "PNG"));
    // pixels = logical size × dpi / 96, rounded as Qt rounds the scaled pixmap
    QCOMPARE(image.width(), qRound(800 * dpi / 96.0));
    QCOMPARE(image.height(), qRound(500 * dpi / 96.0));
    QCOMPARE(qRound(image.dotsPerMeterX() * 0.0254), qRound(dpi));
    // the ten torque curves are drawn: plenty of saturated pixels
    QVERIFY2(colouredPixels(image) > image.width() * 2, "the torque curves should be drawn");
  }
}

void TestGuiPlotExport::svgAndPdfHaveRequestedPage() {
  const SimulationRun run = simulatePaper(ControllerType::Feedforward);
  widgets::FigureOptions figure;
  figure.page.width = 900;
  figure.page.height = 450;
  figure.page.dotsPerInch = 192;
  figure.page.title = QStringLiteral("paper torques");
  auto svg = widgets::renderTorqueFigure(run, widgets::PlotFormat::Svg, figure);
  QVERIFY2(svg.ok(), svg.error().c_str());
  QSvgRenderer renderer(*svg);
  QVERIFY(renderer.isValid());
  QCOMPARE(renderer.viewBox(), QRect(0, 0, 900, 450));
  // 900 × 450 px at 96 per inch = 238.125 × 119.0625 mm, whatever the PNG resolution
  QVERIFY2(svg->contains("width=\"238.125mm\" height=\"119.063mm\""), svg->left(200).constData());
  // fonts at their on-screen size: the plot font in logical px, not scaled by the dpi
  QVERIFY2(svg->contains(QStringLiteral("font-size=\"%1\"")
                             .arg(QFontInfo(QApplication::font()).pixelSize())
                             .toUtf8()),
           "the SVG text should be at the screen font size");
  QVERIFY(svg->contains("<title>paper torques</title>"));
  // vector curves, not an embedded picture
  QVERIFY(svg->count("<path") + svg->count("<polyline") > 20);
  QVERIFY(!svg->contains("<image"));

  auto pdf = widgets::renderErrorFigure({&run}, widgets::PlotFormat::Pdf, figure);
  QVERIFY2(pdf.ok(), pdf.error().c_str());
  QVERIFY(pdf->startsWith("%PDF-"));
  // 900 × 450 logical px at 96 per inch = 9.375 × 4.6875 in = 675 × 337.5 pt
  const QString box = mediaBox(*pdf);
  const QStringList wh = box.split(QLatin1Char(' '));
  QCOMPARE(wh.size(), 2);
  QVERIFY2(qAbs(wh[0].toDouble() - 675.0) < 1.0 && qAbs(wh[1].toDouble() - 337.5) < 1.0,
           qPrintable(QStringLiteral("MediaBox %1").arg(box)));
}

void TestGuiPlotExport::badOptionsAreRefusedByName() {
  const SimulationRun run = simulatePaper(ControllerType::Pd);
  widgets::FigureOptions figure;
  figure.page.width = 40;
  auto tooSmall = widgets::renderTorqueFigure(run, widgets::PlotFormat::Png, figure);
  QVERIFY(!tooSmall.ok());
  QVERIFY2(QString::fromStdString(tooSmall.error()).contains("40x600"), tooSmall.error().c_str());
  figure.page.width = 1000;
  figure.page.dotsPerInch = 5000;
  auto tooFine = widgets::renderTorqueFigure(run, widgets::PlotFormat::Svg, figure);
  QVERIFY(!tooFine.ok());
  QVERIFY2(QString::fromStdString(tooFine.error()).contains("dpi"), tooFine.error().c_str());
  figure.page.dotsPerInch = 1200;
  figure.page.width = 10000;
  figure.page.height = 10000;
  auto tooMany = widgets::renderTorqueFigure(run, widgets::PlotFormat::Png, figure);
  QVERIFY(!tooMany.ok());
  QVERIFY2(QString::fromStdString(tooMany.error()).contains("megapixels"), tooMany.error().c_str());
  QVERIFY(!widgets::renderErrorFigure({}, widgets::PlotFormat::Png, {}).ok());
}

void TestGuiPlotExport::failingWriteLeavesOldFile() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString path = dir.filePath(QStringLiteral("old.png"));
  QVERIFY(widgets::saveBytesAtomically(path, "old bytes").ok());
  // a target whose parent is a regular file cannot be created, not even by root
  const QString impossible = path + QStringLiteral("/new.png");
  auto failed = widgets::saveBytesAtomically(impossible, "new bytes");
  QVERIFY(!failed.ok());
  QVERIFY2(QString::fromStdString(failed.error()).contains(QStringLiteral("new.png")),
           failed.error().c_str());
  QCOMPARE(readBytes(path), QByteArray("old bytes"));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"old.png"});

  // a full disk, simulated by a 64-byte file size limit (root is bound by it too): the write
  // sits in QSaveFile's buffer until the flush, which must fail the save
  const QByteArray figure(1500, 'x');
  {
    struct sigaction ignore = {}, previous = {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGXFSZ, &ignore, &previous);
    rlimit saved = {};
    getrlimit(RLIMIT_FSIZE, &saved);
    rlimit tiny = saved;
    tiny.rlim_cur = 64;
    QVERIFY(setrlimit(RLIMIT_FSIZE, &tiny) == 0);
    failed = widgets::saveBytesAtomically(path, figure);
    setrlimit(RLIMIT_FSIZE, &saved);
    sigaction(SIGXFSZ, &previous, nullptr);
  }
  QVERIFY2(!failed.ok(), "a write beyond the size limit must fail");
  QVERIFY2(QString::fromStdString(failed.error()).contains(QStringLiteral("old.png")),
           failed.error().c_str());
  QCOMPARE(readBytes(path), QByteArray("old bytes"));
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"old.png"});
  QVERIFY(widgets::saveBytesAtomically(path, figure).ok());  // with room again it goes through
  QCOMPARE(readBytes(path), figure);
}

void TestGuiPlotExport::legendsStayBesideTheData() {
  const SimulationRun ff = simulatePaper(ControllerType::Feedforward);
  const SimulationRun pd = simulatePaper(ControllerType::Pd);
  const SimulationRun ol = simulatePaper(ControllerType::OpenLoop);
  widgets::TorquePlot torques;
  torques.resize(700, 260);  // about the dock's size in a 1600 × 1000 window
  widgets::showRunTorques(torques, ff);
  torques.show();
  QVERIFY(QTest::qWaitForWindowExposed(&torques));
  torques.plot()->replot();
  QCPLegend* legend = torques.plot()->legend;
  QCOMPARE(legend->itemCount(), 10);  // one entry per joint
  // two columns of five, already after the first run is shown (the docks show each run once)
  QCOMPARE(legend->columnCount(), 2);
  QCOMPARE(legend->rowCount(), 5);
  QVERIFY2(!legend->outerRect().intersects(torques.plot()->axisRect()->rect()),
           "the torque legend should not cover the axis rect");
  QVERIFY(legend->outerRect().bottom() <= torques.plot()->height());

  widgets::ErrorPlot errors;
  errors.resize(700, 260);
  errors.setCompare(true);
  widgets::showRunErrors(errors, {&ff, &pd, &ol});
  errors.show();
  QVERIFY(QTest::qWaitForWindowExposed(&errors));
  errors.plot()->replot();
  QCOMPARE(errors.plot()->legend->itemCount(), 3);
  for (QCPAxisRect* rect : errors.plot()->axisRects())
    QVERIFY2(!errors.plot()->legend->outerRect().intersects(rect->rect()),
             "the error legend should not cover either panel");
}

void TestGuiPlotExport::cliWritesEveryFigureInEveryFormat() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString out = dir.filePath(QStringLiteral("out"));
  const Outcome result = runCli({"run", paperScene(), "--controller", "all", "--out", out,
                                 "--plots", "png,pdf,svg", "--plot-size", "640x400",
                                 "--plot-dpi", "144"});
  QVERIFY2(result.exitCode == 0, qPrintable(result.err));
  QStringList expected{"summary.json"};
  for (const char* controller : {"open-loop", "pd", "feedforward", "computed-torque"}) {
    expected << QStringLiteral("trace-%1.csv").arg(controller);
    for (const char* format : {"png", "pdf", "svg"})
      expected << QStringLiteral("torques-%1.%2").arg(controller, format);
  }
  for (const char* format : {"png", "pdf", "svg"}) expected << QStringLiteral("errors.%1").arg(format);
  expected << QStringLiteral(".posturelab-run.lock");  // the folder's lock (engine/core/output_lock.hpp)
  QStringList found = QDir(out).entryList(QDir::Files | QDir::Hidden);
  found.sort();
  expected.sort();
  QCOMPARE(found, expected);  // and no temporaries left behind
  QImage png(QDir(out).filePath(QStringLiteral("errors.png")));
  QCOMPARE(png.size(), QSize(960, 600));  // 640 × 400 px × 144/96
  QSvgRenderer svg(QDir(out).filePath(QStringLiteral("torques-pd.svg")));
  QVERIFY(svg.isValid());
  QCOMPARE(svg.viewBox(), QRect(0, 0, 640, 400));
  QVERIFY(readBytes(QDir(out).filePath(QStringLiteral("errors.pdf"))).startsWith("%PDF-"));
  QVERIFY2(result.err.trimmed().isEmpty() || result.err.contains("collision"),
           qPrintable("unexpected messages: " + result.err));
}

void TestGuiPlotExport::cliWritesThePhasePlaneOfATimeOptimalScene() {
  // paper-motors is time-optimal: one more figure, phase-plane.png (paper.json, bang-bang, has
  // none: cliWritesEveryFigureInEveryFormat lists its folder exactly).
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString out = dir.filePath(QStringLiteral("out"));
  const Outcome result = runCli({"run", QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"), "--controller",
                                 "feedforward", "--out", out, "--plots", "png", "--plot-size", "640x400"});
  QVERIFY2(result.exitCode == 0, qPrintable(result.err));
  QImage plane(QDir(out).filePath(QStringLiteral("phase-plane.png")));
  QVERIFY(!plane.isNull());
  QCOMPARE(plane.size(), QSize(640, 400));
  QVERIFY2(colouredPixels(plane) > plane.width(), "the profile and the boundary should be drawn");
  QVERIFY(QFile::exists(QDir(out).filePath(QStringLiteral("torques-feedforward.png"))));
}

void TestGuiPlotExport::cliRefusesBadPlotOptions() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString out = dir.filePath(QStringLiteral("out"));
  const struct {
    QStringList arguments;
    const char* mentions;
  } cases[] = {
      {{"--out", out, "--plots", "gif"}, "gif"},
      {{"--plots", "png"}, "--out"},
      {{"--out", out, "--plots", "png", "--plot-size", "20x20"}, "20x20"},
      {{"--out", out, "--plots", "png", "--plot-size", "wide"}, "--plot-size"},
      {{"--out", out, "--plots", "png", "--plot-dpi", "0"}, "dpi"},
      {{"--out", out, "--plots", "png", "--plot-joint", "11"}, "--plot-joint"},
      {{"--out", out, "--plot-log"}, "--plots"},
  };
  for (const auto& c : cases) {
    const Outcome result = runCli(QStringList{"run", paperScene()} + c.arguments);
    QVERIFY2(result.exitCode == 2, qPrintable(c.arguments.join(' ') + " → " + result.err));
    QVERIFY2(result.err.contains(QLatin1String(c.mentions)),
             qPrintable(c.arguments.join(' ') + " → " + result.err));
    QVERIFY2(!QDir(out).exists() || QDir(out).isEmpty(), "nothing may be written on bad input");
  }
}

void TestGuiPlotExport::dialogExportMatchesCliPixelForPixel() {
  auto window = openWindow();
  QVERIFY(window);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());

  // File ▸ Export ▸ Plots… with the keyboard shortcut, then fill the dialog like a user
  PlotExporter* exporter = window->plotExporter();
  QVERIFY(exporter->action()->isEnabled());
  QTest::keyClick(window.get(), Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
  PlotExportDialog* dialog = exporter->dialog();
  QVERIFY2(dialog, "Ctrl+Shift+E should open the plot export dialog");
  QVERIFY(QTest::qWaitForWindowExposed(dialog));
  QVERIFY(dialog->pngBox()->isChecked());
  QVERIFY(dialog->wholeRunButton()->isChecked());
  dialog->folderEdit()->clear();
  QTest::keyClicks(dialog->folderEdit(), dir.path());
  dialog->stemEdit()->selectAll();
  QTest::keyClicks(dialog->stemEdit(), QStringLiteral("fig"));
  dialog->widthBox()->selectAll();
  QTest::keyClicks(dialog->widthBox(), QStringLiteral("1000"));
  dialog->heightBox()->selectAll();
  QTest::keyClicks(dialog->heightBox(), QStringLiteral("600"));
  // POSTURELAB_SCREENSHOT_DIR=folder keeps a picture of the filled dialog, to look at
  if (const QString shots = qEnvironmentVariable("POSTURELAB_SCREENSHOT_DIR"); !shots.isEmpty())
    dialog->grab().save(QDir(shots).filePath(QStringLiteral("plot-export-dialog.png")));
  QPushButton* ok = dialog->buttons()->button(QDialogButtonBox::Ok);
  QVERIFY2(ok->isEnabled(), qPrintable(dialog->findChild<QLabel*>("problemLabel")->text()));
  QSignalSpy done(exporter, &PlotExporter::exported);
  QTest::mouseClick(ok, Qt::LeftButton);
  QVERIFY(done.count() == 1 || done.wait(kWait));
  QVERIFY2(done.front().at(0).toBool(), qPrintable(done.front().at(1).toString()));
  QVERIFY(window->statusBar()->currentMessage().contains(QStringLiteral("Exported 2")));

  const QString out = dir.filePath(QStringLiteral("cli"));
  const Outcome result = runCli({"run", paperScene(), "--out", out, "--plots", "png"});
  QVERIFY2(result.exitCode == 0, qPrintable(result.err));
  const QImage guiTorques(dir.filePath(QStringLiteral("fig-torques-feedforward.png")));
  const QImage cliTorques(QDir(out).filePath(QStringLiteral("torques-feedforward.png")));
  const QImage guiErrors(dir.filePath(QStringLiteral("fig-errors.png")));
  const QImage cliErrors(QDir(out).filePath(QStringLiteral("errors.png")));
  QCOMPARE(guiTorques.size(), QSize(1000, 600));
  QCOMPARE(differingPixels(guiTorques, cliTorques), 0L);
  QCOMPARE(differingPixels(guiErrors, cliErrors), 0L);
}

void TestGuiPlotExport::compareExportMatchesCliAll() {
  auto window = openWindow();
  QVERIFY(window);
  window->setCompare(true);
  QVERIFY(window->waitUntilIdle(kWait));
  QCOMPARE(static_cast<int>(window->result()->runs.size()), 4);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  PlotExportChoice choice;
  choice.torques = false;
  choice.folder = dir.path();
  choice.stem = QStringLiteral("cmp");
  auto written = window->plotExporter()->exportPlots(choice);
  QVERIFY2(written.ok(), written.error().c_str());
  QCOMPARE(written->size(), 1);

  // what a user waits for (measured, not asserted): both figures in all three formats
  PlotExportChoice everything;
  everything.pdf = everything.svg = true;
  everything.folder = dir.path();
  everything.stem = QStringLiteral("all");
  QElapsedTimer clock;
  clock.start();
  auto all = window->plotExporter()->exportPlots(everything);
  QVERIFY2(all.ok(), all.error().c_str());
  QCOMPARE(all->size(), 6);
  qInfo("export of both figures (4 runs) as PNG+PDF+SVG at 1000x600: %lld ms", clock.elapsed());

  // cancelled after two files: two whole files, nothing else, and the reason says so
  QTemporaryDir cancelled;
  QVERIFY(cancelled.isValid());
  everything.folder = cancelled.path();
  auto stopped = window->plotExporter()->exportPlots(everything, [](int done, int) { return done < 2; });
  QVERIFY(!stopped.ok());
  QVERIFY2(QString::fromStdString(stopped.error()).contains("cancelled after 2 of 6"),
           stopped.error().c_str());
  QCOMPARE(QDir(cancelled.path()).entryList(QDir::Files | QDir::Hidden).size(), 2);

  const QString out = dir.filePath(QStringLiteral("cli"));
  const Outcome result = runCli({"run", paperScene(), "--controller", "all", "--out", out,
                                 "--plots", "png"});
  QVERIFY2(result.exitCode == 0, qPrintable(result.err));
  QCOMPARE(differingPixels(QImage(written->front()), QImage(QDir(out).filePath("errors.png"))), 0L);
}

void TestGuiPlotExport::asShownExportFollowsPlayback() {
  auto window = openWindow();
  QVERIFY(window);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  window->clock()->setTime(2.0);
  QCoreApplication::processEvents();
  PlotExportChoice choice;
  choice.errors = false;
  choice.folder = dir.path();
  choice.page.width = 700;
  choice.page.height = 300;
  choice.wholeRun = false;
  choice.stem = QStringLiteral("shown");
  auto shown = window->plotExporter()->exportPlots(choice);
  QVERIFY2(shown.ok(), shown.error().c_str());
  choice.wholeRun = true;
  choice.stem = QStringLiteral("whole");
  auto whole = window->plotExporter()->exportPlots(choice);
  QVERIFY2(whole.ok(), whole.error().c_str());
  const QImage shownImage(shown->front()), wholeImage(whole->front());
  QCOMPARE(shownImage.size(), QSize(700, 300));
  // "as shown" stops the curves at t = 2 s of 8 s: far fewer curve pixels than the whole run
  const long shownInk = colouredPixels(shownImage), wholeInk = colouredPixels(wholeImage);
  qInfo("curve pixels: as shown at t = 2 s %ld, whole run %ld", shownInk, wholeInk);
  QVERIFY2(shownInk < wholeInk * 0.6, "the as-shown figure should end at the playback time");
}

void TestGuiPlotExport::exportIntoMissingFolderTellsUser() {
  auto window = openWindow();
  QVERIFY(window);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString file = dir.filePath(QStringLiteral("not-a-folder"));
  QVERIFY(widgets::saveBytesAtomically(file, "x").ok());
  window->plotExporter()->openDialog();
  PlotExportDialog* dialog = window->plotExporter()->dialog();
  QVERIFY(dialog);
  dialog->folderEdit()->clear();
  QTest::keyClicks(dialog->folderEdit(), file);
  // the dialog refuses a folder that is not one
  QVERIFY(!dialog->buttons()->button(QDialogButtonBox::Ok)->isEnabled());
  QVERIFY(dialog->findChild<QLabel*>("problemLabel")->text().contains("folder"));
  dialog->reject();
  // called directly (a script), the export fails with the reason and writes nothing
  PlotExportChoice choice;
  choice.folder = file;
  choice.stem = QStringLiteral("x");
  auto failed = window->plotExporter()->exportPlots(choice);
  QVERIFY(!failed.ok());
  QVERIFY2(QString::fromStdString(failed.error()).contains("not-a-folder"), failed.error().c_str());
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"not-a-folder"});
}

QTEST_MAIN(TestGuiPlotExport)
#include "test_gui_plot_export.moc"
