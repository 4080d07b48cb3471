// SPDX-License-Identifier: GPL-3.0-or-later
// World::summarize's self-contact test (sweep and prune along the wider axis) against the
// all-pairs answer of World::query, on straight, curled and folded arms.
#include <QtTest>

#include <random>

#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/world/world.hpp"

using namespace posturelab;

class TestWorldSelfContact : public QObject {
  Q_OBJECT
 private slots:
  void sweepAgreesWithAllPairs() {
    for (const int n : {3, 10, 40, 200}) {
      WorldDefinition definition;
      definition.linkLengths = Eigen::VectorXd::Constant(n, 1.0 / n);
      const auto world = World::create(definition);
      QVERIFY2(world.ok(), world.error().c_str());
      const PostureJacobian map(definition.linkLengths);
      WorldWorkspace ws(*world);
      WorldReport report = world->makeReport();
      std::mt19937_64 rng(static_cast<std::uint64_t>(n));
      std::uniform_real_distribution<double> a(-12.0, 12.0), alpha(-3.2, 3.2);
      int touching = 0, free = 0;
      for (int k = 0; k < 400; ++k) {
        // straight arms along and across the axes, then curled and folded ones
        const Posture lambda = k < 8 ? Posture(0.0, 0.0, k * 0.25 * 3.14159265358979)
                                     : Posture(a(rng), a(rng), alpha(rng));
        world->query(map, lambda, ws, report);
        const bool allPairs = !report.selfContacts.empty();
        QCOMPARE(world->summarize(map, lambda, ws).selfContact, allPairs);
        (allPairs ? touching : free) += 1;
      }
      if (n >= 10) QVERIFY2(touching > 0 && free > 0, "the samples must include both answers");
    }
  }
};

QTEST_APPLESS_MAIN(TestWorldSelfContact)
#include "test_world_self_contact.moc"
