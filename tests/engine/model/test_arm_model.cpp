// SPDX-License-Identifier: GPL-3.0-or-later
// ArmModel: defaults, derived constants, and validation messages that name the link and field.
#include <QtTest>

#include <cmath>
#include <limits>
#include <string>

#include "posturelab/model/arm_model.hpp"

using namespace posturelab;

namespace {

constexpr double kExact = 1e-15;

bool mentions(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

}  // namespace

class TestArmModel : public QObject {
  Q_OBJECT
 private slots:
  void defaultsAreTheUniformBeam() {
    ArmDefinition definition;
    definition.links.push_back(LinkDefinition{0.2, 1.5, {}, {}, 0.0});
    const auto model = ArmModel::create(definition);
    QVERIFY2(model.ok(), model.error().c_str());
    QCOMPARE(model->links(), 1);
    QCOMPARE(model->comOffsets()[0], 0.1);
    QVERIFY(std::abs(model->inertias()[0] - 1.5 * 0.04 / 12.0) < kExact);
    QCOMPARE_EQ(model->frictions()[0], 0.0);
    QCOMPARE_EQ(model->gravity(), 0.0);
    const LinkDefinition link;
    QCOMPARE(link.length, 0.08);
    QCOMPARE(link.mass, 0.3);
    QVERIFY(!link.comOffset && !link.inertia);
  }
  void derivedConstantsFollowTheParallelAxisTheorem() {
    ArmDefinition definition;
    definition.gravity = 9.81;
    definition.links.push_back(LinkDefinition{0.1, 2.0, 0.03, 0.004, 0.01});
    definition.links.push_back(LinkDefinition{0.3, 0.5, 0.3, 0.002, 0.0});
    const auto model = ArmModel::create(definition);
    QVERIFY2(model.ok(), model.error().c_str());
    // I_joint = I + m c², first moment m c.
    QVERIFY(std::abs(model->jointInertias()[0] - (0.004 + 2.0 * 0.03 * 0.03)) < kExact);
    QVERIFY(std::abs(model->jointInertias()[1] - (0.002 + 0.5 * 0.09)) < kExact);
    QVERIFY(std::abs(model->firstMoments()[0] - 0.06) < kExact);
    QVERIFY(std::abs(model->firstMoments()[1] - 0.15) < kExact);
    QVERIFY(std::abs(model->totalLength() - 0.4) < kExact);
    QCOMPARE(model->gravity(), 9.81);
  }
  void uniformBuildsEqualLinks() {
    const auto model = ArmModel::uniform(10, 0.08, 0.3);
    QVERIFY2(model.ok(), model.error().c_str());
    QCOMPARE(model->links(), 10);
    QVERIFY(std::abs(model->totalLength() - 0.8) < 1e-14);
    QVERIFY(!ArmModel::uniform(0, 0.08, 0.3).ok());
    QVERIFY(mentions(ArmModel::uniform(3, -0.08, 0.3).error(), "link 1: length"));
  }
  void refusalsNameTheLinkAndField_data() {
    QTest::addColumn<int>("field");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("expected");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("length zero") << 0 << 0.0 << "link 2: length";
    QTest::newRow("length nan") << 0 << nan << "link 2: length";
    QTest::newRow("mass negative") << 1 << -1.0 << "link 2: mass";
    QTest::newRow("mass inf") << 1 << inf << "link 2: mass";
    QTest::newRow("centre of mass beyond the link") << 2 << 0.2 << "link 2: centre of mass";
    QTest::newRow("centre of mass negative") << 2 << -0.01 << "link 2: centre of mass";
    QTest::newRow("inertia zero") << 3 << 0.0 << "link 2: inertia";
    QTest::newRow("friction negative") << 4 << -0.1 << "link 2: friction";
    QTest::newRow("friction nan") << 4 << nan << "link 2: friction";
  }
  void refusalsNameTheLinkAndField() {
    QFETCH(int, field);
    QFETCH(double, value);
    QFETCH(QString, expected);
    ArmDefinition definition;
    definition.links.assign(3, LinkDefinition{0.1, 0.5, {}, {}, 0.0});
    LinkDefinition& link = definition.links[1];
    switch (field) {
      case 0: link.length = value; break;
      case 1: link.mass = value; break;
      case 2: link.comOffset = value; break;
      case 3: link.inertia = value; break;
      default: link.friction = value; break;
    }
    const auto model = ArmModel::create(definition);
    QVERIFY(!model.ok());
    QVERIFY2(mentions(model.error(), expected.toStdString()), model.error().c_str());
  }
  void refusesBadArms() {
    QVERIFY(mentions(ArmModel::create(ArmDefinition{}).error(), "at least one link"));
    ArmDefinition definition;
    definition.links.assign(2, LinkDefinition{});
    definition.gravity = -9.81;
    QVERIFY(mentions(ArmModel::create(definition).error(), "gravity"));
    definition.gravity = std::numeric_limits<double>::infinity();
    QVERIFY(mentions(ArmModel::create(definition).error(), "gravity"));
  }
};

QTEST_APPLESS_MAIN(TestArmModel)
#include "test_arm_model.moc"
