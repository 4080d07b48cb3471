// SPDX-License-Identifier: GPL-3.0-or-later
// The interactive replay's text (engine/io/html_text.hpp, replay_report.hpp): scene text is
// escaped for where it lands, the data block parses back to the same values, the policy hash
// is the page script's SHA-256 (checked against QCryptographicHash, not our code), and the
// frames keep at least 60 per second of run time and every exact trace value.
#include <QtTest>

#include <QCryptographicHash>
#include <nlohmann/json.hpp>

#include "posturelab/io/html_text.hpp"
#include "posturelab/io/replay_report.hpp"
#include "posturelab/io/replay_resources.hpp"
#include "posturelab/run/run_scene.hpp"

using namespace posturelab;

class TestReplayReport : public QObject {
  Q_OBJECT
 private slots:
  void scriptJsonHasNoMarkupAndParsesBack() {
    const nlohmann::json value = {{"name", "</script><script>alert(1)</script> <!-- & \u2028\u2029 é"}};
    const std::string safe = html::scriptJson(value.dump());
    for (const char* bad : {"<", ">", "&", "\u2028", "\u2029"}) QVERIFY2(safe.find(bad) == std::string::npos, bad);
    QCOMPARE(nlohmann::json::parse(safe), value);
  }

  void htmlTextEscapesMarkup() {
    QCOMPARE(html::text("<b a=\"1\">'x' & y</b>"),
             std::string("&lt;b a=&quot;1&quot;&gt;&apos;x&apos; &amp; y&lt;/b&gt;"));
  }

  void cspHashIsTheScriptsSha256() {
    // SHA-256 of the empty string, base64: a published test vector
    QCOMPARE(html::cspHashSource("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"),
             std::string("'sha256-47DEQpj8HBSa+/TImW+5JCeuQeRkm5NMpJWZG3hSuFU='"));
    const EmbeddedText script = replayScript();
    const QByteArray digest = QCryptographicHash::hash(QByteArray(script.text.data(), static_cast<qsizetype>(script.text.size())),
                                                       QCryptographicHash::Sha256);
    QCOMPARE(QByteArray(script.sha256.data(), static_cast<qsizetype>(script.sha256.size())), digest.toHex());
    QCOMPARE(html::cspHashSource(script.sha256), "'sha256-" + digest.toBase64().toStdString() + "'");
  }

  void framesKeepTheDisplayRate() {
    const std::vector<int> rows = replayFrameRows(1601, 0.005);  // the paper run: s = 3
    QCOMPARE(rows.front(), 0);
    QCOMPARE(rows[1], 3);
    QCOMPARE(rows.back(), 1600);
    QCOMPARE(replayFrameRows(8001, 0.001)[1], 16);  // 62.5 frames/s
    QCOMPARE(replayFrameRows(11, 0.1).size(), std::size_t{11});  // slower than 60 Hz: every row
  }

  // The page's data block holds the trace's t and tip exactly at each frame row.
  void dataBlockHasTheExactRows() {
    Scene scene = Scene::paperDefaults();
    scene.name = "</script><script>x()</script>@DATA@";
    auto run = runScene(scene, ControllerType::Feedforward);
    QVERIFY(run.ok());
    ReplayReportInput input;
    input.scene = &scene;
    input.sceneText = "{\"name\": \"</pre><script>y()</script>\"}";
    input.runs = {&*run};
    input.version = "test";
    const auto page = replayReportHtml(input);
    QVERIFY(page.ok());
    QVERIFY(page->find("<script>x()") == std::string::npos);
    QVERIFY(page->find("<script>y()") == std::string::npos);
    const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
    const std::size_t from = page->find(open) + open.size();
    const auto data = nlohmann::json::parse(page->substr(from, page->find("</script>", from) - from));
    QCOMPARE(data["scene"].get<std::string>(), scene.name);
    const auto& r = data["runs"][0];
    const std::vector<int> rows = replayFrameRows(run->trace.rows(), run->dt);
    QCOMPARE(r["t"].size(), rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      QCOMPARE(r["t"][k].get<double>(), run->trace.value(rows[k], kColT));
      QCOMPARE(r["tipX"][k].get<double>(), run->trace.value(rows[k], kColTipX));
      QCOMPARE(r["tipY"][k].get<double>(), run->trace.value(rows[k], kColTipY));
    }
    // the plot envelope keeps the largest torque of joint 1 exactly to 6 digits
    double largest = -1e300;
    for (int k = 0; k < run->trace.rows(); ++k) largest = std::max(largest, run->trace.value(k, run->trace.column(JointGroup::Tau, 0)));
    double plotted = -1e300;
    for (const auto& v : r["plot"]["tau"][0]) plotted = std::max(plotted, v.get<double>());
    QVERIFY(std::abs(plotted - largest) <= 1e-5 * std::abs(largest));
  }

  void noRunIsRefused() {
    ReplayReportInput input;
    const Scene scene = Scene::paperDefaults();
    input.scene = &scene;
    QVERIFY(!replayReportHtml(input).ok());
  }
};

QTEST_GUILESS_MAIN(TestReplayReport)
#include "test_replay_report.moc"
