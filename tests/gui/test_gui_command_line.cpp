// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab's command line (CLI11): --help and --version answered without a display, the
// help within 80 columns, --opt=value, one scene at most, unknown options refused.
#include <QtTest>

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
