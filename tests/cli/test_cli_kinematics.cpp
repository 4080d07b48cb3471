// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli ik / fk run as real processes: JSON, agreement with the engine, exit codes.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"
#include "support/cli_process.hpp"

namespace {

/// JSON carries the shortest round-trip decimal: values agree with the engine to the last bit
/// up to the one rounding of the text; allow a few ulps.
constexpr double kAgreement = 1e-14;

using Run = posturelab::testing::ProcessOutcome<QByteArray>;

Run runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QByteArray>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

bool close(double a, double b) { return std::abs(a - b) <= kAgreement * (1.0 + std::abs(b)); }

}  // namespace

class TestCliKinematics : public QObject {
  Q_OBJECT
 private slots:
  void ikAgreesWithTheEngine() {
    const Run run = runCli({"ik", "--links", "7", "--link-length", "0.5", "--x", "2", "--y", "-1", "--alpha0", "0.3",
                            "--branch", "-"});
    QCOMPARE(run.code, 0);
    QVERIFY(run.err.isEmpty());
    const auto json = nlohmann::json::parse(run.out.toStdString());
    const auto lambda = posturelab::inverseKinematics({2.0, -1.0}, 0.3, 3.5, posturelab::IkBranch::Minus);
    QVERIFY(lambda.ok());
    QVERIFY(close(json["a1"], (*lambda)[0]) && close(json["a2"], (*lambda)[1]));
    QCOMPARE(json["alpha0"].get<double>(), 0.3);
    const auto range = posturelab::reachableAlpha0({2.0, -1.0}, 3.5);
    QVERIFY(close(json["alpha0_range"][0], range->lo) && close(json["alpha0_range"][1], range->hi));
    const posturelab::PostureJacobian map(7, 0.5);
    const Eigen::VectorXd q = map.jointAngles(*lambda);
    QCOMPARE(json["q"].size(), std::size_t{7});
    for (int i = 0; i < 7; ++i) QVERIFY(close(json["q"][static_cast<std::size_t>(i)], q[i]));
    const Eigen::Vector2d tip = posturelab::tipPosition(map.linkLengths(), q);
    QVERIFY(close(json["tip"][0], tip.x()) && close(json["tip"][1], tip.y()));
    QVERIFY(close(json["curve_end"][0], 2.0) && close(json["curve_end"][1], -1.0));
    QVERIFY(!json.contains("closed_form"));
  }

  void ikExactTipPutsTheTipOnTarget() {
    const Run run = runCli({"ik", "--links", "10", "--link-length", "0.08", "--x", "0.5", "--y", "0.3", "--alpha0",
                            "0.3", "--exact-tip"});
    QCOMPARE(run.code, 0);
    const auto json = nlohmann::json::parse(run.out.toStdString());
    QVERIFY(json.contains("closed_form") && json.contains("posture_shift") && json.contains("tip_error"));
    QVERIFY(std::abs(json["tip"][0].get<double>() - 0.5) < 1e-12 && std::abs(json["tip"][1].get<double>() - 0.3) < 1e-12);
    QVERIFY(json["tip_error"].get<double>() <= 0.8e-12);
    const auto closedForm = posturelab::inverseKinematics({0.5, 0.3}, 0.3, 0.8);
    QVERIFY(close(json["closed_form"]["a1"], (*closedForm)[0]));
  }

  void fkAgreesWithTheEngine() {
    const Run run = runCli({"fk", "--links", "4", "--link-length", "0.25", "--posture", "0.6", "-0.4", "1.2"});
    QCOMPARE(run.code, 0);
    const auto json = nlohmann::json::parse(run.out.toStdString());
    const posturelab::PostureJacobian map(4, 0.25);
    const posturelab::Posture lambda(0.6, -0.4, 1.2);
    const Eigen::VectorXd q = map.jointAngles(lambda);
    Eigen::Matrix2Xd joints;
    posturelab::jointPositions(map.linkLengths(), q, Eigen::Vector2d::Zero(), joints);
    QCOMPARE(json["joints"].size(), std::size_t{5});
    for (int i = 0; i < 5; ++i)
      for (int c = 0; c < 2; ++c)
        QVERIFY(close(json["joints"][static_cast<std::size_t>(i)][static_cast<std::size_t>(c)], joints(c, i)));
    for (int i = 0; i < 4; ++i) QVERIFY(close(json["q"][static_cast<std::size_t>(i)], q[i]));
    QVERIFY(close(json["tip"][0], joints(0, 4)) && close(json["tip"][1], joints(1, 4)));
    const Eigen::Vector2d end = posturelab::serpenoidEndPoint(lambda, 1.0);
    QVERIFY(close(json["curve_end"][0], end.x()) && close(json["curve_end"][1], end.y()));
  }

  void unreachableExitsOneWithOneLine_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("beyond") << QStringList{"ik", "--links", "7", "--link-length", "0.5", "--x", "4", "--y", "0", "--alpha0", "0"}
                            << "beyond";
    QTest::newRow("alpha0") << QStringList{"ik", "--links", "7", "--link-length", "0.5", "--x", "2", "--y", "1", "--alpha0", "3"}
                            << "interval";
    QTest::newRow("one link") << QStringList{"ik", "--links", "1", "--link-length", "0.5", "--x", "0.2", "--y", "0.1",
                                             "--alpha0", "0.4", "--exact-tip"}
                              << "converge";
  }
  void unreachableExitsOneWithOneLine() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    const Run run = runCli(arguments);
    QCOMPARE(run.code, 1);
    QVERIFY(run.out.isEmpty());
    QCOMPARE(run.err.count('\n'), 1);
    QVERIFY2(run.err.contains(mentions.toUtf8()), run.err.constData());
  }

  void badArgumentsExitTwo_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("no links") << QStringList{"ik", "--link-length", "0.5", "--x", "1", "--y", "0", "--alpha0", "0"} << "--links";
    QTest::newRow("zero links") << QStringList{"fk", "--links", "0", "--link-length", "0.5", "--posture", "0", "0", "0"} << "--links";
    QTest::newRow("too many") << QStringList{"fk", "--links", "100001", "--link-length", "0.5", "--posture", "0", "0", "0"} << "--links";
    QTest::newRow("length") << QStringList{"fk", "--links", "3", "--link-length", "-1", "--posture", "0", "0", "0"} << "--link-length";
    QTest::newRow("posture") << QStringList{"fk", "--links", "3", "--link-length", "1", "--posture", "0", "x", "0"} << "--posture";
    QTest::newRow("short posture") << QStringList{"fk", "--links", "3", "--link-length", "1", "--posture", "0", "0"} << "--posture";
    QTest::newRow("branch") << QStringList{"ik", "--links", "3", "--link-length", "1", "--x", "1", "--y", "0", "--alpha0", "0", "--branch", "up"} << "--branch";
    QTest::newRow("unknown") << QStringList{"ik", "--links", "3", "--link-length", "1", "--x", "1", "--y", "0", "--alpha0", "0", "--z", "1"} << "--z";
    QTest::newRow("nan") << QStringList{"ik", "--links", "3", "--link-length", "1", "--x", "nan", "--y", "0", "--alpha0", "0"} << "--x";
  }
  void badArgumentsExitTwo() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    const Run run = runCli(arguments);
    QCOMPARE(run.code, 2);
    QCOMPARE(run.err.count('\n'), 1);
    QVERIFY2(run.err.contains(mentions.toUtf8()), run.err.constData());
  }
};

QTEST_APPLESS_MAIN(TestCliKinematics)
#include "test_cli_kinematics.moc"
