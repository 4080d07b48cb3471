// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab's command line (CLI11): --help and --version answered without a display, the
// help within 80 columns, --opt=value, one scene at most, unknown options refused, the dock
// --show-dock raises for --screenshot.
#include <QtTest>

#include <QDir>
#include <QFile>

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>

#include <sstream>

#include "app/cli/help_formatter.hpp"
#include "app/gui/command_line.hpp"

using namespace posturelab::gui;

namespace {

struct Outcome {
  int code = -1;
  QString out, err;
};

/// The real binary with no display at all: no DISPLAY, WAYLAND_DISPLAY or QT_QPA_PLATFORM.
Outcome runHeadless(const QStringList& arguments) {
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) environment.remove(name);
  QProcess process;
  process.setProcessEnvironment(environment);
  process.start(QStringLiteral(POSTURELAB_GUI_PATH), arguments);
  if (!process.waitForFinished(60000)) return {};
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

/// The real binary on the offscreen platform.
Outcome runOffscreen(const QStringList& arguments) {
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("QT_QPA_PLATFORM", "offscreen");
  QProcess process;
  process.setProcessEnvironment(environment);
  process.start(QStringLiteral(POSTURELAB_GUI_PATH), arguments);
  if (!process.waitForFinished(300000)) return {};
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

}  // namespace

class TestGuiCommandLine : public QObject {
  Q_OBJECT
 private slots:
  void helpAndVersionNeedNoDisplay() {
    const Outcome version = runHeadless({"--version"});
    QCOMPARE(version.code, 0);
    QVERIFY2(version.out.startsWith("posturelab ") && version.out.count('\n') == 1, qPrintable(version.out));
    QVERIFY(version.err.isEmpty());
    const Outcome help = runHeadless({"--help"});
    QCOMPARE(help.code, 0);
    QVERIFY2(help.out.contains("Usage: posturelab [OPTIONS] [SCENE]") && help.out.contains("--screenshot FILE.png"),
             qPrintable(help.out));
    QCOMPARE(runHeadless({"-h"}).out, help.out);
    // Without --help the missing display is reported (exit 1), as before.
    const Outcome window = runHeadless({});
    QCOMPARE(window.code, 1);
    QVERIFY2(window.err.contains("no display"), qPrintable(window.err));
  }

  void helpFitsEightyColumns() {
    std::istringstream lines(commandLineHelp());
    std::string line;
    int count = 0;
    while (std::getline(lines, line)) {
      ++count;
      QVERIFY2(posturelab::cli::displayWidth(line) <= 80, line.c_str());
      // Option columns hold the option and its value's name, not CLI11's constraint lists.
      QVERIFY2(line.find("Needs:") == std::string::npos && line.find("Excludes:") == std::string::npos,
               line.c_str());
    }
    QVERIFY(count > 5);
  }

  void answersOnlyHelpAndVersion() {
    const char* version[] = {"posturelab", "-platform", "offscreen", "--version"};
    QCOMPARE(answerHelpOrVersion(4, version), std::optional<int>(0));
    const char* scene[] = {"posturelab", "-platform", "offscreen", "scene.json"};
    QVERIFY(!answerHelpOrVersion(4, scene).has_value());
  }

  void parsesSceneAndScreenshot() {
    const auto joined = parseCommandLine({"posturelab", "--screenshot=shot.png", "a.json"});
    QVERIFY2(joined.ok(), joined.error().c_str());
    QCOMPARE(joined->screenshotPath, QStringLiteral("shot.png"));
    QCOMPARE(joined->scenePath, QStringLiteral("a.json"));
    const auto spaced = parseCommandLine({"posturelab", "a.json", "--screenshot", "shot.png"});
    QVERIFY(spaced.ok());
    QCOMPARE(spaced->screenshotPath, QStringLiteral("shot.png"));
    const auto none = parseCommandLine({"posturelab"});
    QVERIFY(none.ok() && none->scenePath.isEmpty() && none->screenshotPath.isEmpty());
  }

  void parsesTheDockToShow() {
    const auto plain = parseCommandLine({"posturelab", "--screenshot", "shot.png"});
    QVERIFY(plain.ok() && plain->shownDock == ShownDock::PostureSpace);
    const auto phase = parseCommandLine({"posturelab", "--screenshot", "shot.png", "--show-dock", "phase-plane"});
    QVERIFY2(phase.ok(), phase.error().c_str());
    QVERIFY(phase->shownDock == ShownDock::PhasePlane);
    QCOMPARE(dockObjectName(phase->shownDock), QStringLiteral("phasePlaneDock"));
    const auto stability = parseCommandLine({"posturelab", "--screenshot=shot.png", "--show-dock=stability"});
    QVERIFY(stability.ok() && stability->shownDock == ShownDock::Stability);
    // Only with --screenshot, and only a dock of the tabs.
    QVERIFY(!parseCommandLine({"posturelab", "--show-dock", "properties"}).ok());
    const auto unknown = parseCommandLine({"posturelab", "--screenshot", "shot.png", "--show-dock", "torques"});
    QVERIFY(!unknown.ok());
    QVERIFY2(QString::fromStdString(unknown.error()).contains(QStringLiteral("--show-dock")), unknown.error().c_str());
  }

  void parsesMeasureDrag() {
    const auto plain = parseCommandLine({"posturelab", "--measure-drag", "a.json"});
    QVERIFY2(plain.ok(), plain.error().c_str());
    QVERIFY(plain->measureDrag && !plain->compare);
    QCOMPARE(plain->scenePath, QStringLiteral("a.json"));
    QCOMPARE(plain->dragSeconds, 5.0);
    const auto all = parseCommandLine({"posturelab", "--measure-drag=a.json", "--compare", "--seconds", "2.5"});
    QVERIFY2(all.ok(), all.error().c_str());
    QVERIFY(all->measureDrag && all->compare);
    QCOMPARE(all->dragSeconds, 2.5);
    QVERIFY(!parseCommandLine({"posturelab"})->measureDrag);
    // --compare and --seconds belong to --measure-drag; one scene only; no screenshot beside it.
    QVERIFY(!parseCommandLine({"posturelab", "--compare"}).ok());
    QVERIFY(!parseCommandLine({"posturelab", "--seconds", "2"}).ok());
    QVERIFY(!parseCommandLine({"posturelab", "--measure-drag", "a.json", "--seconds", "0"}).ok());
    QVERIFY(!parseCommandLine({"posturelab", "--measure-drag", "a.json", "--seconds", "-1"}).ok());
    QVERIFY(!parseCommandLine({"posturelab", "--measure-drag", "a.json", "b.json"}).ok());
    QVERIFY(!parseCommandLine({"posturelab", "--measure-drag", "a.json", "--screenshot", "x.png"}).ok());
  }

  void measureDragPrintsJson() {
    const QString scene = QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json");
    const Outcome run = runOffscreen({"--measure-drag", scene, "--compare", "--seconds", "0.5"});
    QVERIFY2(run.code == 0, qPrintable(run.err));
    const QStringList lines = run.out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1);  // one JSON object on stdout, nothing else
    QJsonParseError error;
    const QJsonDocument json = QJsonDocument::fromJson(lines.front().toUtf8(), &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    const QJsonObject object = json.object();
    for (const char* key : {"scene", "compare", "frames", "seconds", "fps", "median_latency_ms", "p95_latency_ms"})
      QVERIFY2(object.contains(key), key);
    QCOMPARE(object["scene"].toString(), scene);
    QCOMPARE(object["compare"].toBool(), true);
    QVERIFY(object["frames"].toInt() >= 1);
    QVERIFY(object["seconds"].toDouble() > 0.0);
    QVERIFY(object["fps"].toDouble() > 0.0);
    QVERIFY(object["median_latency_ms"].toDouble() > 0.0);
    QVERIFY(object["p95_latency_ms"].toDouble() >= object["median_latency_ms"].toDouble());
    // A scene without obstacles has nothing to drag: one line on stderr, exit 1.
    const QString empty = QDir::temp().filePath("posturelab-measure-no-obstacle.json");
    QFile file(empty);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"format": "posturelab-scene", "version": 1,
                  "arm": {"links": 4, "link_length": 0.1, "link_mass": 0.1},
                  "path": {"waypoints": [[0, 0, 0], [0.3, 0.1, 0.2]]}})");
    file.close();
    const Outcome none = runOffscreen({"--measure-drag", empty, "--seconds", "0.2"});
    QFile::remove(empty);
    QCOMPARE(none.code, 1);
    QVERIFY(none.out.isEmpty());
    QVERIFY2(none.err.contains("no obstacle"), qPrintable(none.err));
  }

  void refusesWhatItDoesNotKnow() {
    const auto two = parseCommandLine({"posturelab", "a.json", "b.json"});
    QVERIFY(!two.ok());
    QVERIFY2(QString::fromStdString(two.error()).contains("b.json"), two.error().c_str());
    const auto unknown = parseCommandLine({"posturelab", "--nope"});
    QVERIFY(!unknown.ok());
    QVERIFY2(QString::fromStdString(unknown.error()).contains("--nope"), unknown.error().c_str());
    QVERIFY(!parseCommandLine({"posturelab", "--screenshot"}).ok());
    const Outcome process = runHeadless({"--nope"});
    QCOMPARE(process.code, 1);  // the display check comes first when nothing asks for help
  }
};

QTEST_MAIN(TestGuiCommandLine)
#include "test_gui_command_line.moc"
