// SPDX-License-Identifier: GPL-3.0-or-later
// The arm's room to itself: closed forms for a straight arm, a folded arm and crossing links.
#include <QtTest>

#include <atomic>
#include <cmath>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/world/self_clearance.hpp"

using namespace posturelab;

class TestSelfClearance : public QObject {
  Q_OBJECT
 private slots:
  void straightArmKeepsOneLinkLengthMinusTheWidth() {
    // Links 1 and 3 of a straight arm are one link length L apart, end to end.
    const Eigen::VectorXd lengths = Eigen::VectorXd::Constant(10, 0.08);
    Eigen::Matrix2Xd joints;
    jointPositions(lengths, Eigen::VectorXd::Zero(10), Eigen::Vector2d(0.3, -0.2), joints);
    QVERIFY(std::abs(selfClearance(joints, 0.01) - (0.08 - 0.02)) < 1e-12);
  }

  void foldedArmGapIsTheFoldWidth() {
    // A hairpin: links 1–2 along +x, then a U turn of two quarter links, back along −x at
    // height h: links 1 and 5 are parallel at distance h.
    Eigen::Matrix2Xd joints(2, 6);
    const double h = 0.05;
    joints << 0.0, 0.1, 0.2, 0.2, 0.1, 0.0,  //
        0.0, 0.0, 0.0, h, h, h;
    QVERIFY(std::abs(selfClearance(joints, 0.01) - (h - 0.02)) < 1e-12);
    // Capsules wider than the fold touch: 0, never negative.
    QCOMPARE_EQ(selfClearance(joints, 0.03), 0.0);
  }

  void crossingLinksHaveNoRoom() {
    Eigen::Matrix2Xd joints(2, 5);
    joints << 0.0, 1.0, 1.0, 0.5, 0.5,  //
        0.0, 0.0, 1.0, 1.0, -0.5;
    QCOMPARE_EQ(segmentDistance(joints.col(0), joints.col(1), joints.col(3), joints.col(4)), 0.0);
    QCOMPARE_EQ(selfClearance(joints, 0.0), 0.0);
  }

  void shortArmsHaveNoPairs() {
    Eigen::Matrix2Xd joints(2, 3);
    joints << 0.0, 1.0, 2.0, 0.0, 0.0, 0.0;
    QVERIFY(std::isinf(selfClearance(joints, 0.1)));
  }

  void segmentDistanceClosedForms() {
    // Parallel, offset: the perpendicular gap; collinear apart: the end gap; skew: an end point.
    QVERIFY(std::abs(segmentDistance({0, 0}, {1, 0}, {0.2, 0.3}, {0.8, 0.3}) - 0.3) < 1e-15);
    QVERIFY(std::abs(segmentDistance({0, 0}, {1, 0}, {1.5, 0}, {2, 0}) - 0.5) < 1e-15);
    QVERIFY(std::abs(segmentDistance({0, 0}, {1, 0}, {2, 1}, {2, 3}) - std::sqrt(2.0)) < 1e-15);
  }

  void aCancelStopsItBeforeThePairs() {
    // 100000 links: 5·10⁹ pairs, tens of seconds; a set cancel flag is read before the first
    // row and the answer is NaN (a closing workbench once waited 150 s for it, monkey seed 23).
    constexpr int n = 100000;
    Eigen::Matrix2Xd joints(2, n + 1);
    jointPositions(Eigen::VectorXd::Constant(n, 0.01), Eigen::VectorXd::Zero(n), Eigen::Vector2d::Zero(), joints);
    const std::atomic<bool> cancel{true};
    QVERIFY(std::isnan(selfClearance(joints, 0.001, &cancel)));
    // Not set: the same pairs for a short arm as without a flag.
    const std::atomic<bool> running{false};
    const Eigen::Matrix2Xd shortArm = joints.leftCols(11);
    QCOMPARE(selfClearance(shortArm, 0.001, &running), selfClearance(shortArm, 0.001));
  }
};

QTEST_APPLESS_MAIN(TestSelfClearance)
#include "test_self_clearance.moc"
