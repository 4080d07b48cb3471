// SPDX-License-Identifier: GPL-3.0-or-later
// The interactive replay's text (engine/io/html_text.hpp, replay_report.hpp): scene text is
// escaped for where it lands, the data block parses back to the same values, the policy hash
// is the page script's SHA-256 (checked against QCryptographicHash, not our code), and the
// frames keep at least 60 per second of run time and every exact trace value.
#include <QtTest>

#include <QCryptographicHash>
#include <algorithm>
#include <cstdint>
#include <functional>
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

  void plottedJointsAreEvenlySpacedAndBounded() {
    QCOMPARE(replayPlottedJoints(10), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    QCOMPARE(replayPlottedJoints(kReplayPlottedJoints).size(), std::size_t(kReplayPlottedJoints));
    for (int links : {25, 100, 1000, 100000}) {
      const std::vector<int> joints = replayPlottedJoints(links);
      QCOMPARE(joints.size(), std::size_t(kReplayPlottedJoints));
      QCOMPARE(joints.front(), 0);
      QCOMPARE(joints.back(), links - 1);
      QVERIFY(std::adjacent_find(joints.begin(), joints.end(), std::greater_equal<>()) == joints.end());
    }
  }

  // A 100-link arm's page plots 24 of its joints, each one the trace's own (to 6 digits), and
  // says which; the page is no larger than its estimate, and not far below it.
  void longArmPlotsSomeJointsWithinTheEstimate() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links.assign(100, LinkDefinition{0.008, 0.03, std::nullopt, std::nullopt, 0.0});
    scene.controller.kp = 1e-3;
    scene.controller.kv = 1e-5;
    auto run = runScene(scene, ControllerType::Feedforward);
    QVERIFY(run.ok());
    ReplayReportInput input;
    input.scene = &scene;
    input.runs = {&*run, &*run};
    input.version = "test";
    const auto page = replayReportHtml(input);
    QVERIFY2(page.ok(), page.ok() ? "" : page.error().c_str());
    const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
    const std::size_t from = page->find(open) + open.size();
    const auto data = nlohmann::json::parse(page->substr(from, page->find("</script>", from) - from));
    const auto& plot = data["runs"][0]["plot"];
    QCOMPARE(plot["tau"].size(), std::size_t(kReplayPlottedJoints));
    QCOMPARE(plot["tauJoints"].get<std::vector<int>>(), replayPlottedJoints(100));
    for (std::size_t k = 0; k < plot["tau"].size(); ++k) {
      const int joint = plot["tauJoints"][k].get<int>();
      double largest = -1e300;
      for (int row = 0; row < run->trace.rows(); ++row)
        largest = std::max(largest, run->trace.value(row, run->trace.column(JointGroup::Tau, joint)));
      double plotted = -1e300;
      for (const auto& v : plot["tau"][k]) plotted = std::max(plotted, v.get<double>());
      QVERIFY(std::abs(plotted - largest) <= 1e-5 * std::abs(largest) + 1e-300);
    }
    QVERIFY(page->find("The torque plot shows 24 of the 100 joints") != std::string::npos);
    const std::uint64_t estimate = replayPageBytesEstimate(scene, 2, 0);
    QVERIFY2(page->size() <= estimate, qPrintable(QString("page %1 B, estimate %2 B").arg(page->size()).arg(estimate)));
    QVERIFY2(estimate <= 3 * page->size(), qPrintable(QString("page %1 B, estimate %2 B").arg(page->size()).arg(estimate)));
  }

  // A page larger than the budget is refused before any run: by the check and by the page itself.
  void aPageOverTheBudgetIsRefused() {
    Scene scene = Scene::paperDefaults();
    QVERIFY(checkReplayPageSize(scene, 4, 2000).ok());
    scene.arm.definition.links.assign(20000, LinkDefinition{4e-5, 1.5e-4, std::nullopt, std::nullopt, 0.0});
    const auto refused = checkReplayPageSize(scene, 1, 0);
    QVERIFY(!refused.ok());
    QVERIFY(refused.errorKind() == FailureKind::Memory);
    for (const char* part : {"20000 links", "535 frames", "1 run ", "32 MiB", "fewer links"})
      QVERIFY2(refused.error().find(part) != std::string::npos, qPrintable(QString::fromStdString(refused.error())));
    QVERIFY(replayPageBytesEstimate(scene, 1, 0) > kReplayPageBudgetBytes);
    // an absurd frame count (every row a frame at dt = 0.1 s) saturates instead of wrapping round
    scene.simulation.dt = 0.1;
    scene.timing.duration = 1e300;
    QCOMPARE(replayPageBytesEstimate(scene, 4, 0), UINT64_MAX);
    QVERIFY(!checkReplayPageSize(scene, 4, 0).ok());
    const Scene paper = Scene::paperDefaults();
    auto run = runScene(paper, ControllerType::Feedforward);
    QVERIFY(run.ok());
    ReplayReportInput input;
    input.scene = &scene;
    input.runs = {&*run};
    QVERIFY(!replayReportHtml(input).ok());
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
