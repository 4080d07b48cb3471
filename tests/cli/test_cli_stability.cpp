// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli stability, the real binary: stability.csv's header, rows and digits, the
// paper's gains marginal under explicit Euler, the suggestion line, one-line refusals.
#include <QtTest/QtTest>

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <cmath>

#include "support/cli_process.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

}  // namespace

class TestCliStability : public QObject {
  Q_OBJECT

 private slots:
  void writesTheMapOfEveryIntegrator() {
    QTemporaryDir dir;
    const QString out = dir.filePath("map");
    // 16 × 16 with Kp = 0.5 … 8 and Kv = 0.0025 … 0.04: point (7, 7) is the paper's (4, 0.02).
    const Outcome result = runCli({"stability", paperScene(), "--kp", "0.5:8:16", "--kv", "0.0025:0.04:16",
                                   "--integrator", "all", "--out", out});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    QVERIFY(result.err.isEmpty());
    QVERIFY2(result.out.contains("largest stable gains"), qPrintable(result.out));
    QFile csv(out + "/stability.csv");
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().split('\n');
    QCOMPARE(lines.front(), QByteArray("integrator,kp,kv,spectral_radius"));
    QCOMPARE(lines.size(), 1 + 3 * 256 + 1);
    QVERIFY(lines.back().isEmpty());
    int paperRows = 0;
    for (int k = 1; k + 1 < lines.size(); ++k) {
      const QList<QByteArray> cells = lines[k].split(',');
      QCOMPARE(cells.size(), 4);
      const QByteArray integrator = cells[0];
      QVERIFY(integrator == "euler" || integrator == "semi-implicit-euler" || integrator == "rk4");
      QCOMPARE(integrator, QByteArray(k <= 256 ? "euler" : k <= 512 ? "semi-implicit-euler" : "rk4"));
      bool ok = false;
      const double kp = cells[1].toDouble(&ok);
      QVERIFY(ok);
      const double kv = cells[2].toDouble(&ok);
      QVERIFY(ok);
      const double rho = cells[3].toDouble(&ok);
      QVERIFY(ok && std::isfinite(rho) && rho >= 0.0);
      if (std::abs(kp - 4.0) < 1e-12 && std::abs(kv - 0.02) < 1e-12) {
        ++paperRows;
        if (integrator == "euler") QVERIFY2(std::abs(rho - 1.0) <= 1e-9, cells[3].constData());  // marginal
        else QVERIFY(rho > 1.0);  // semi-implicit and rk4 with held torque do not hold there
      }
    }
    QCOMPARE(paperRows, 3);
    // 17 significant digits: 0.0025 + 6·0.0025 is not a short decimal in binary.
    QVERIFY2(csv.fileName().size() > 0 && lines[7].split(',')[2].size() >= 17, lines[7].constData());
  }

  void logAxesAndTheScenesIntegrator() {
    QTemporaryDir dir;
    const Outcome result = runCli({"stability", paperScene(), "--kp", "0.1:10:3", "--kv", "0.001:0.1:3", "--log",
                                   "--out", dir.path()});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    QFile csv(dir.filePath("stability.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().split('\n');
    QCOMPARE(lines.size(), 1 + 9 + 1);
    QVERIFY(lines[4].startsWith("euler,1,"));  // the middle of 0.1 … 10 on a log axis
  }

  void plotsAHeatMapPerIntegrator() {
    QTemporaryDir dir;
    const Outcome result = runCli({"stability", paperScene(), "--kp", "0.5:8:9", "--kv", "0.0025:0.04:9",
                                   "--integrator", "all", "--out", dir.path(), "--plots", "png,svg"});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    for (const char* integrator : {"euler", "semi-implicit-euler", "rk4"}) {
      QFile png(dir.filePath(QStringLiteral("stability-%1.png").arg(integrator)));
      QVERIFY2(png.open(QIODevice::ReadOnly), integrator);
      QVERIFY(png.read(8) == QByteArray("\x89PNG\r\n\x1a\n", 8));
      QFile svg(dir.filePath(QStringLiteral("stability-%1.svg").arg(integrator)));
      QVERIFY2(svg.open(QIODevice::ReadOnly), integrator);
      QVERIFY(svg.readAll().contains("<svg"));
    }
    // A bad format is refused before anything is written.
    QTemporaryDir other;
    const Outcome bad = runCli({"stability", paperScene(), "--kp", "1:2:2", "--kv", "0.01:0.02:2", "--out",
                                other.filePath("o"), "--plots", "gif"});
    QCOMPARE(bad.code, 2);
    QVERIFY(bad.err.contains("--plots"));
    QVERIFY(!QFile::exists(other.filePath("o/stability.csv")));
  }

  void badInputIsOneLineAndExitTwo_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("names");
    QTest::newRow("axis without count") << QStringList{"--kp", "1:2", "--kv", "0.01:0.02:2"} << "--kp";
    QTest::newRow("count zero") << QStringList{"--kp", "1:2:0", "--kv", "0.01:0.02:2"} << "--kp";
    QTest::newRow("log from zero") << QStringList{"--kp", "1:2:3", "--kv", "0:0.02:2", "--log"} << "--kv";
    QTest::newRow("not a number") << QStringList{"--kp", "1:x:3", "--kv", "0.01:0.02:2"} << "--kp";
    QTest::newRow("unknown integrator") << QStringList{"--kp", "1:2:3", "--kv", "0.01:0.02:2", "--integrator", "leapfrog"}
                                        << "integrator";
  }

  void badInputIsOneLineAndExitTwo() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, names);
    QTemporaryDir dir;
    const Outcome result = runCli(QStringList{"stability", paperScene()} + arguments + QStringList{"--out", dir.filePath("o")});
    QCOMPARE(result.code, 2);
    QCOMPARE(result.err.count('\n'), 1);
    QVERIFY2(result.err.contains(names), qPrintable(result.err));
    QVERIFY(!QFile::exists(dir.filePath("o/stability.csv")));
  }
};

QTEST_APPLESS_MAIN(TestCliStability)
#include "test_cli_stability.moc"
