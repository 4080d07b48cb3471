// SPDX-License-Identifier: GPL-3.0-or-later
// Contacts (engine/plant/contact.hpp): the total normal force and the number of distinct links
// of a row's points, and the ContactLog's compressed rows, against counts made here by hand.

#include <QTest>

#include <vector>

#include "posturelab/plant/contact.hpp"

using namespace posturelab;

namespace {

ContactPoint at(int link, int obstacle, double force) {
  ContactPoint c;
  c.link = link;
  c.obstacle = obstacle;
  c.normalForce = force;
  return c;
}

}  // namespace

class TestContact : public QObject {
  Q_OBJECT
 private slots:
  void totalForceAndLinksOfARow() {
    const std::vector<ContactPoint> none;
    QCOMPARE_EQ(totalNormalForce(none), 0.0);
    QCOMPARE(linksInContact(none), 0);
    // Links 3, 1, 3, 7, 1: three distinct links; forces 0.5 + 1.25 + 2 + 0 + 0.25.
    const std::vector<ContactPoint> row{at(3, 0, 0.5), at(1, 2, 1.25), at(3, 1, 2.0), at(7, 0, 0.0), at(1, 0, 0.25)};
    QCOMPARE_EQ(totalNormalForce(row), 4.0);
    QCOMPARE(linksInContact(row), 3);
  }

  void theLogKeepsEveryRowInOrder() {
    ContactLog log;
    log.reserve(4);
    QCOMPARE(log.rows(), 0);
    const std::vector<ContactPoint> first{at(2, 0, 1.0)};
    const std::vector<ContactPoint> third{at(4, 1, 2.0), at(5, 1, 3.0)};
    log.appendRow(first);
    log.appendRow({});
    log.appendRow(third);
    QCOMPARE(log.rows(), 3);
    QCOMPARE(log.row(0).size(), std::size_t{1});
    QCOMPARE(log.row(0).front().link, 2);
    QVERIFY(log.row(1).empty());
    QCOMPARE(log.row(2).size(), std::size_t{2});
    QCOMPARE(log.row(2)[1].link, 5);
    QCOMPARE_EQ(totalNormalForce(log.row(2)), 5.0);
    QCOMPARE(log.points().size(), std::size_t{3});
    // Outside the rows: empty, never another row's points.
    QVERIFY(log.row(-1).empty());
    QVERIFY(log.row(3).empty());
  }
};

QTEST_APPLESS_MAIN(TestContact)
#include "test_contact.moc"
