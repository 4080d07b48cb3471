// SPDX-License-Identifier: GPL-3.0-or-later
// The memory estimate of a run and the budget: what the trace needs, the one-line refusal,
// simulate() refusing before it allocates, sizes as the user types them.
#include <QtTest>

#include "posturelab/sim/run_memory.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

class TestRunMemory : public QObject {
  Q_OBJECT
 private slots:
  void traceDominatesTheEstimate() {
    const Scene paper = Scene::paperDefaults();
    const RunMemoryEstimate one = estimateRunMemory(paper);
    QCOMPARE(one.traceRows, std::uint64_t{1601});            // 8 s / 5 ms + 1
    QCOMPARE(one.traceColumns, std::uint64_t{16 + 7 * 10 + 3});  // … collision, contact_force, contact_links
    QCOMPARE(one.trace, std::uint64_t{1601} * 89 * 8);
    QVERIFY(checkRunMemory(one, kDefaultMemoryLimit).ok());
    const RunMemoryEstimate four = estimateRunMemory(paper, 4);
    QCOMPARE(four.trace, 4 * one.trace);
    // The estimate is what the trace really allocates.
    const auto run = simulate(paper, ControllerType::Feedforward);
    QVERIFY2(run.ok(), run.error().c_str());
    QCOMPARE(static_cast<std::uint64_t>(run->trace.capacity()) * static_cast<std::uint64_t>(run->trace.columns()) *
                 sizeof(double),
             one.trace);
  }

  void tenMillionStepsAreRefusedWithTheEstimate() {
    Scene scene = Scene::paperDefaults();
    scene.timing.duration = 1e4;
    scene.simulation.dt = 1e-3;  // 10 000 000 steps: ≈ 7.1 GB of trace
    QVERIFY(validateScene(scene).ok());
    const auto fits = checkRunMemory(estimateRunMemory(scene), kDefaultMemoryLimit);
    QVERIFY(!fits.ok());
    QCOMPARE(QString::fromStdString(fits.error()),
             QString("needs ≈ 7.2 GB for the trace (10000001 rows × 89 columns); the limit is 2 GiB: raise "
                     "--memory-limit, or use a larger /simulation/dt, a shorter /timing/duration or fewer links"));
    // simulate() refuses before allocating anything, with the same words.
    const auto run = simulate(scene, ControllerType::Pd);
    QVERIFY(!run.ok());
    QCOMPARE(run.error(), fits.error());
    // A larger budget lets the estimate pass (nothing is run here).
    QVERIFY(checkRunMemory(estimateRunMemory(scene), std::uint64_t{8} << 30).ok());
  }

  void hundredThousandLinksAreRefused() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links.assign(100000, LinkDefinition{0.01, 0.01, std::nullopt, std::nullopt, 0.0});
    scene.obstacles.clear();
    QVERIFY(validateScene(scene).ok());
    const auto fits = checkRunMemory(estimateRunMemory(scene), kDefaultMemoryLimit);
    QVERIFY(!fits.ok());
    QVERIFY2(QString::fromStdString(fits.error()).startsWith("needs ≈ 9.4 GB for the trace (1601 rows × 700019 columns)"),
             fits.error().c_str());
  }

  void sizesParse() {
    QCOMPARE(parseMemorySize("2G").value(), std::uint64_t{2} << 30);
    QCOMPARE(parseMemorySize("2GiB").value(), std::uint64_t{2} << 30);
    QCOMPARE(parseMemorySize("1.5gib").value(), std::uint64_t{3} << 29);
    QCOMPARE(parseMemorySize("500MB").value(), std::uint64_t{500'000'000});
    QCOMPARE(parseMemorySize("4096").value(), std::uint64_t{4096});
    for (const char* bad : {"", "G", "-1G", "0", "2X", "1e30T", "nan"})
      QVERIFY2(!parseMemorySize(bad).ok(), bad);
    QCOMPARE(formatBinaryBytes(std::uint64_t{2} << 30), std::string("2 GiB"));
    QCOMPARE(formatBytes(7'100'000'000), std::string("7.1 GB"));
    QCOMPARE(formatBytes(512), std::string("512 B"));
  }
};

QTEST_APPLESS_MAIN(TestRunMemory)
#include "test_run_memory.moc"
