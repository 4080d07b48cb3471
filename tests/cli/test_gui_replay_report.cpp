// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli report (issue 25; a test_gui_ test for QImage, which reads the screenshot), the real binary, its pages opened in a real browser:
// Debian's chromium, headless, from file:// with the network off (every host resolves to
// nothing and every request goes to a closed proxy port). `#t=` lands on the trace row of
// the frame nearest that time (the readout's data attributes against trace-<controller>.csv
// of `posturelab-cli run`), the screenshot shows the arm, a hostile scene runs none of its
// text as code, the page loads nothing from elsewhere, the sizes stay within the issue's
// limits, and bad arguments are refused. Without chromium the test fails saying so.
#include <QtTest/QtTest>

#include <QColor>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <cmath>

#include "support/cli_process.hpp"
#include "support/file_bytes.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

QString scenePath(const char* name) { return QStringLiteral(POSTURELAB_SCENES_DIR "/") + name; }

/// The browser, or empty.
QString chromium() { return QStandardPaths::findExecutable(QStringLiteral("chromium")); }

/// Chromium's arguments for a headless run with no network at all: a closed proxy port for
/// every request and every host name resolving to nothing; its own profile in `profile`.
QStringList offlineBrowser(const QString& profile) {
  return {QStringLiteral("--headless"), QStringLiteral("--no-sandbox"), QStringLiteral("--disable-gpu"),
          QStringLiteral("--no-first-run"), QStringLiteral("--disable-extensions"),
          QStringLiteral("--disable-background-networking"), QStringLiteral("--user-data-dir=") + profile,
          QStringLiteral("--proxy-server=127.0.0.1:9"), QStringLiteral("--host-resolver-rules=MAP * ~NOTFOUND"),
          QStringLiteral("--virtual-time-budget=5000")};
}

/// The DOM of `url` after its scripts ran.
QString dumpDom(const QTemporaryDir& dir, const QString& url) {
  QStringList arguments = offlineBrowser(dir.filePath("profile"));
  arguments << QStringLiteral("--dump-dom") << url;
  const Outcome result = posturelab::testing::runProcess<QString>(chromium(), arguments);
  if (result.code != 0) qWarning("chromium: rc %d: %s", result.code, qPrintable(result.err.left(2000)));
  return result.out;
}

QString fileUrl(const QString& path) { return QUrl::fromLocalFile(path).toString(); }

/// The value of attribute `name` of the readout element in a dumped DOM (empty when absent).
QString readoutAttribute(const QString& dom, const QString& name) {
  const QRegularExpression element(QStringLiteral("<output[^>]*id=\"readout\"[^>]*>"));
  const QString tag = element.match(dom).captured(0);
  const QRegularExpression attribute(QStringLiteral("\\b") + QRegularExpression::escape(name) + QStringLiteral("=\"([^\"]*)\""));
  return attribute.match(tag).captured(1);
}

/// The rows of a trace CSV: header names and every row's values.
struct Csv {
  QStringList header;
  QList<QList<double>> rows;
  int column(const QString& name) const { return static_cast<int>(header.indexOf(name)); }
};

Csv readCsv(const QString& path) {
  Csv csv;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return csv;
  csv.header = QString::fromUtf8(file.readLine()).trimmed().split(',');
  while (!file.atEnd()) {
    const QStringList cells = QString::fromUtf8(file.readLine()).trimmed().split(',');
    QList<double> row;
    for (const QString& cell : cells) row.push_back(cell.toDouble());
    csv.rows.push_back(row);
  }
  return csv;
}

QJsonObject paperObject() {
  return QJsonDocument::fromJson(posturelab::testing::readBytes(scenePath("paper.json"))).object();
}

/// Writes the report of `scene` to dir/name (a single controller or "all"); fails the test on error.
QString writeReport(const QTemporaryDir& dir, const QString& scene, const QString& name, const QString& controller) {
  const QString out = dir.filePath(name);
  const Outcome result = runCli({"report", scene, "--out", out, "--controller", controller});
  if (result.code != 0) qWarning("report: rc %d: %s", result.code, qPrintable(result.err));
  return result.code == 0 ? out : QString();
}

}  // namespace

class TestGuiReplayReport : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY2(!chromium().isEmpty(),
             "chromium is not installed: this test opens reports in Debian's chromium (packaging/install-deps.sh installs it)");
  }

  // #t=T selects the frame nearest T; its readout carries that trace row's t and tip to 17
  // significant digits: the same doubles as the row of trace-feedforward.csv with that t.
  void hashTimeLandsOnTheTraceRow_data() {
    QTest::addColumn<double>("time");
    QTest::newRow("4.2 s (a frame)") << 4.2;
    QTest::newRow("1.234 s (between frames)") << 1.234;
    QTest::newRow("past the end") << 100.0;
  }
  void hashTimeLandsOnTheTraceRow() {
    QFETCH(double, time);
    QTemporaryDir dir;
    const QString page = writeReport(dir, scenePath("paper.json"), "run.html", "feedforward");
    QVERIFY(!page.isEmpty());
    const Outcome run = runCli({"run", scenePath("paper.json"), "--controller", "feedforward", "--out", dir.filePath("run"), "--quiet"});
    QCOMPARE(run.code, 0);
    const Csv csv = readCsv(dir.filePath("run/trace-feedforward.csv"));
    QVERIFY(csv.rows.size() > 1000);

    const QString dom = dumpDom(dir, fileUrl(page) + "#t=" + QString::number(time));
    const QString t = readoutAttribute(dom, "data-t");
    QVERIFY2(!t.isEmpty(), qPrintable(dom.left(600)));
    const double shownT = readoutAttribute(dom, "data-t").toDouble();
    const double tipX = readoutAttribute(dom, "data-tip-x").toDouble();
    const double tipY = readoutAttribute(dom, "data-tip-y").toDouble();
    // the row of the trace with exactly that t
    const int colT = csv.column("t"), colX = csv.column("tip_x"), colY = csv.column("tip_y");
    int found = -1;
    for (int k = 0; k < csv.rows.size(); ++k)
      if (csv.rows[k][colT] == shownT) found = k;
    QVERIFY2(found >= 0, qPrintable("no trace row at t = " + readoutAttribute(dom, "data-t")));
    QCOMPARE(csv.rows[found][colX], tipX);
    QCOMPARE(csv.rows[found][colY], tipY);
    // and it is the frame nearest the time asked: frames are every 3rd row at dt = 5 ms, and the last row
    const double dt = csv.rows[1][colT] - csv.rows[0][colT];
    const double end = csv.rows.back()[colT];
    const double wanted = std::min(time, end);
    QVERIFY2(std::abs(shownT - wanted) <= 1.5 * dt + 1e-12,
             qPrintable(QString("t = %1 for #t=%2").arg(shownT, 0, 'g', 17).arg(time)));
    QVERIFY(found % 3 == 0 || found == csv.rows.size() - 1);
  }

  // The screenshot has the arm: the feedforward run's colour (#1a73e8) on many pixels.
  void screenshotShowsTheArm() {
    QTemporaryDir dir;
    const QString page = writeReport(dir, scenePath("paper.json"), "run.html", "feedforward");
    QVERIFY(!page.isEmpty());
    const QString shot = dir.filePath("shot.png");
    QStringList arguments = offlineBrowser(dir.filePath("profile"));
    arguments << QStringLiteral("--window-size=1400,1000") << QStringLiteral("--screenshot=") + shot
              << fileUrl(page) + "#t=6";
    const Outcome result = posturelab::testing::runProcess<QString>(chromium(), arguments);
    QVERIFY2(result.code == 0, qPrintable(result.err.left(2000)));
    const QImage image(shot);
    QVERIFY2(!image.isNull(), "no screenshot");
    int arm = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (std::abs(c.red() - 0x1a) < 12 && std::abs(c.green() - 0x73) < 12 && std::abs(c.blue() - 0xe8) < 12) ++arm;
      }
    QVERIFY2(arm > 300, qPrintable(QString("%1 pixels of the arm's colour").arg(arm)));
  }

  // Nothing of a scene runs: its name, obstacle names and unknown keys carry scripts and
  // markup that would change the title or add elements; none of that happens, and the page's
  // own script still ran (the readout is filled).
  void hostileSceneRunsNoneOfItsCode() {
    QTemporaryDir dir;
    QJsonObject scene = paperObject();
    const QString attack = QStringLiteral(
        "</script><script>document.title='OWN'+'ED';document.body.appendChild(document.createElement('blink'))</script>");
    scene["name"] = attack + " @DATA@ <!-- \u2028 &amp; '\"";
    QJsonArray obstacles = scene["obstacles"].toArray();
    for (int k = 0; k < obstacles.size(); ++k) {
      QJsonObject obstacle = obstacles[k].toObject();
      obstacle["name"] = QStringLiteral("<img src=x onerror=\"document.title='OWN'+'ED'\"><b id=\"injected\">") + QString::number(k);
      obstacle["x-note"] = attack;
      obstacles[k] = obstacle;
    }
    scene["obstacles"] = obstacles;
    scene["x-" + attack] = attack;
    const QString path = dir.filePath("hostile.json");
    QVERIFY(posturelab::testing::writeBytes(path, QJsonDocument(scene).toJson()));
    const QString page = writeReport(dir, path, "hostile.html", "all");
    QVERIFY(!page.isEmpty());
    const QString dom = dumpDom(dir, fileUrl(page) + "#t=2");
    QVERIFY2(dom.contains("</html>"), qPrintable(dom.left(400)));
    QVERIFY2(!dom.contains("OWNED"), "the scene's script ran");  // the title it would have set
    QVERIFY(!dom.contains("<blink", Qt::CaseInsensitive));
    QVERIFY(!dom.contains("<img", Qt::CaseInsensitive));
    QVERIFY(!dom.contains("id=\"injected\""));
    QVERIFY(!readoutAttribute(dom, "data-t").isEmpty());
    QVERIFY(dom.contains("— PostureLab replay</title>"));
    // the name is on the page, as text
    QVERIFY(dom.contains("&lt;/script&gt;&lt;script&gt;document.title="));
  }

  // Everything is inline: no attribute of the page points anywhere, and the policy lets
  // nothing be loaded and only the page's own script and style run.
  void pageNeedsNothingElse() {
    QTemporaryDir dir;
    const QString page = writeReport(dir, scenePath("paper.json"), "run.html", "all");
    const QString html = QString::fromUtf8(posturelab::testing::readBytes(page));
    QVERIFY(!html.contains(QRegularExpression("\\s(src|href)\\s*=", QRegularExpression::CaseInsensitiveOption)));
    QVERIFY(!html.contains("http://") && !html.contains("https://"));
    const QRegularExpression policy(QStringLiteral("Content-Security-Policy\" content=\"([^\"]*)\""));
    const QString csp = policy.match(html).captured(1).replace("&apos;", "'");
    QVERIFY2(csp.startsWith("default-src 'none'; script-src 'sha256-"), qPrintable(csp));
    QVERIFY(!csp.contains("unsafe"));
  }

  // The limits: the paper scene with all four controllers ≤ 2 MB, the 100-link arm's
  // 8 s run with all four ≤ 10 MB.
  void sizesStayWithinTheLimits_data() {
    QTest::addColumn<QString>("scene");
    QTest::addColumn<qint64>("limit");
    QTest::newRow("paper, all") << scenePath("paper.json") << qint64(2'000'000);
    QTest::newRow("100 links, all") << scenePath("arm-100.json") << qint64(10'000'000);
  }
  void sizesStayWithinTheLimits() {
    QFETCH(QString, scene);
    QFETCH(qint64, limit);
    QTemporaryDir dir;
    const QString page = dir.filePath("run.html");
    // the 100-link arm's open-loop run diverges (exit 1); its report is written all the same
    const Outcome result = runCli({"report", scene, "--out", page, "--controller", "all"});
    QVERIFY2(result.code == 0 || result.code == 1, qPrintable(result.err));
    QVERIFY(QFileInfo::exists(page));
    const qint64 size = QFileInfo(page).size();
    QVERIFY2(size <= limit, qPrintable(QString("%1 bytes").arg(size)));
    QVERIFY(size > 10'000);
  }

  // The largest page the budget accepts (a 3300-link arm under computed torque, one run: ≈ 28 MB of the 32 MiB)
  // opens in chromium and #t= lands where it does for the paper arm; one of 10000 links is
  // refused before it runs, saying why, and nothing is written.
  void theLargestAcceptedPageOpensAndALargerOneIsRefused() {
    QTemporaryDir dir;
    QFile file(scenePath("arm-1000.json"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QJsonObject scene = QJsonDocument::fromJson(file.readAll()).object();
    auto withLinks = [&](int links) {
      QJsonObject arm = scene["arm"].toObject();
      arm["links"] = links;
      arm["link_length"] = 0.8 / links;
      arm["link_mass"] = 3.0 / links;
      scene["arm"] = arm;
      const QString path = dir.filePath(QString("arm-%1.json").arg(links));
      QFile out(path);
      if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(scene).toJson()) <= 0) return QString();
      return path;
    };
    const QString large = withLinks(10000);
    const Outcome refused = runCli({"report", large, "--out", dir.filePath("large.html"), "--controller", "computed-torque"});
    QCOMPARE(refused.code, 2);
    for (const char* part : {"10000 links", "32 MiB", "fewer links"})
      QVERIFY2(refused.err.contains(part), qPrintable(refused.err));
    QVERIFY(!QFileInfo::exists(dir.filePath("large.html")));

    const QString page = writeReport(dir, withLinks(3300), "largest.html", "computed-torque");
    QVERIFY(!page.isEmpty());
    const qint64 size = QFileInfo(page).size();
    QVERIFY2(size >= 24'000'000 && size <= (qint64(32) << 20), qPrintable(QString("%1 bytes").arg(size)));
    const QString dom = dumpDom(dir, fileUrl(page) + "#t=4.2");
    QVERIFY2(std::abs(readoutAttribute(dom, "data-t").toDouble() - 4.2) <= 1e-9,
             qPrintable("readout: " + readoutAttribute(dom, "data-t")));
    QVERIFY(std::isfinite(readoutAttribute(dom, "data-tip-x").toDouble()));
    QVERIFY(dom.contains("The torque plot shows 24 of the 3300 joints"));
  }

  void badArgumentsAreRefused_data() {
    QTest::addColumn<QString>("out");
    QTest::addColumn<QString>("needle");
    QTest::newRow("extension") << "run.pdf" << "the extension .pdf";
    QTest::newRow("no folder") << "missing/run.html" << "does not exist";
  }
  void badArgumentsAreRefused() {
    QFETCH(QString, out);
    QFETCH(QString, needle);
    QTemporaryDir dir;
    const Outcome result = runCli({"report", scenePath("paper.json"), "--out", dir.filePath(out)});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains(needle), qPrintable(result.err));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).size(), 0);
  }
};

QTEST_GUILESS_MAIN(TestGuiReplayReport)
#include "test_gui_replay_report.moc"
