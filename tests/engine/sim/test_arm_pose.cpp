// SPDX-License-Identifier: GPL-3.0-or-later
// ArmPose (engine/sim/arm_pose.hpp): the joint positions relative to the base and the tip in
// the world frame that every trace row takes from one forward kinematics, bit for bit those of
// jointPositions and tipPosition (engine/kinematics/forward_kinematics.hpp), and checked against
// the closed form of a straight and of a right-angled arm.

#include <QTest>

#include <cmath>
#include <cstring>
#include <numbers>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/sim/arm_pose.hpp"

using namespace posturelab;

class TestArmPose : public QObject {
  Q_OBJECT
 private slots:
  void sameBitsAsForwardKinematics_data() {
    QTest::addColumn<int>("links");
    for (int n : {1, 3, 10, 33, 100}) QTest::addRow("%d links", n) << n;
  }
  void sameBitsAsForwardKinematics() {
    QFETCH(int, links);
    Eigen::VectorXd lengths(links), q(links);
    for (int i = 0; i < links; ++i) {
      lengths[i] = 0.05 + 0.01 * (i % 4);
      q[i] = 0.3 * std::sin(1.7 * i + 0.2);
    }
    const Eigen::Vector2d base(0.25, -0.5);
    ArmPose pose(links);
    computeArmPose(lengths, q, base, pose);
    Eigen::Matrix2Xd relative;
    jointPositions(lengths, q, Eigen::Vector2d::Zero(), relative);
    QCOMPARE(pose.joints.cols(), Eigen::Index{links + 1});
    QCOMPARE(std::memcmp(pose.joints.data(), relative.data(), sizeof(double) * 2 * (links + 1)), 0);
    const Eigen::Vector2d tip = tipPosition(lengths, q, base);
    QCOMPARE_EQ(pose.tip.x(), tip.x());
    QCOMPARE_EQ(pose.tip.y(), tip.y());
  }

  void closedForms() {
    const Eigen::Vector2d base(1.0, 2.0);
    ArmPose pose(2);
    // Straight along x: joints at 0, L1, L1 + L2 from the base.
    computeArmPose(Eigen::Vector2d(0.5, 0.25), Eigen::Vector2d(0.0, 0.0), base, pose);
    QCOMPARE_EQ(pose.joints(0, 2), 0.75);
    QCOMPARE_EQ(pose.joints(1, 2), 0.0);
    QCOMPARE_EQ(pose.tip.x(), 1.75);
    QCOMPARE_EQ(pose.tip.y(), 2.0);
    // Link 1 straight up, link 2 turned back by −π/2: the tip at (L2, L1) from the base.
    computeArmPose(Eigen::Vector2d(0.5, 0.25), Eigen::Vector2d(std::numbers::pi / 2, -std::numbers::pi / 2), base, pose);
    QVERIFY(std::abs(pose.tip.x() - 1.25) < 1e-15);
    QVERIFY(std::abs(pose.tip.y() - 2.5) < 1e-15);
  }
};

QTEST_APPLESS_MAIN(TestArmPose)
#include "test_arm_pose.moc"
