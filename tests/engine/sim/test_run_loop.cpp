// SPDX-License-Identifier: GPL-3.0-or-later
// The run loop's cost and memory (issue 18): no heap allocation from row to row, a streamed
// trace byte for byte the in-memory one, and a streamed run holding one block of rows
// whatever its number of steps. Nothing here is timed.
//
// Two guards watch the loop, as in tests/engine/control/test_controller.cpp: every operator
// new of the process is counted, and Eigen's heap guard (EIGEN_RUNTIME_NO_MALLOC) is switched
// off over the loop, which aborts the test from inside the engine when asserts are on (asan).
// The window is opened and closed from the run's own progress callback, which the loop calls
// every kProgressInterval rows; every test checks that its window opened and closed (a window
// never opened would compare −1 with −1).
//
// Which preset proves what: operator new is counted in both. Eigen allocates with malloc,
// which only its guard sees: in the asan preset (Debug, asserts on) an Eigen heap allocation
// anywhere in the engine inside the window fails the engine's own eigen_assert and aborts the
// test; in the release preset NDEBUG compiles the engine's check away, and the guard counts
// only what this file's own Eigen code allocates (eigenAllocations()). An Eigen allocation
// in the engine's loop is therefore caught by the asan preset only.
#define EIGEN_RUNTIME_NO_MALLOC
#include "support/eigen_malloc_guard.hpp"
#include "support/allocation_counter.hpp"

#include <sstream>
#include <vector>

#include <QtTest/QtTest>

#include "posturelab/io/trace_csv.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/run_memory.hpp"
#include "posturelab/run/run_scene.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/world_collision_monitor.hpp"

using namespace posturelab;

namespace {

/// A sink that keeps nothing: counts rows and checks that blocks come in order.
class CountingSink final : public TraceSink {
 public:
  void write(const Trace& block, int firstRow) override {
    inOrder = inOrder && firstRow == rows;
    largestBlock = std::max(largestBlock, block.rows());
    rows += block.rows();
    ++blocks;
  }
  int rows = 0;
  int blocks = 0;
  int largestBlock = 0;
  bool inOrder = true;
};

/// Allocations (operator new, and failed Eigen guard checks) between the loop's progress calls
/// at row `from` (a multiple of kProgressInterval) and at the last multiple within the rows.
struct LoopWindow {
  int from = 0;
  long newAtStart = -1, newAtEnd = -1;
  int eigenAtStart = 0, eigenAtEnd = 0;
  std::function<void(long long, long long)> callback() {
    return [this](long long k, long long total) {
      const long long lastInLoop = (total / kProgressInterval) * kProgressInterval;
      if (k == from && newAtStart < 0) {
        eigenAtStart = testing::failedEigenChecks.load();
        newAtStart = testing::heapAllocations.load();
        Eigen::internal::set_is_malloc_allowed(false);
      } else if (k == lastInLoop && newAtEnd < 0 && newAtStart >= 0) {
        newAtEnd = testing::heapAllocations.load();
        eigenAtEnd = testing::failedEigenChecks.load();
        Eigen::internal::set_is_malloc_allowed(true);
      }
    };
  }
  /// True when the window opened and closed within the run.
  bool closed() const { return newAtStart >= 0 && newAtEnd >= newAtStart; }
  long allocations() const { return newAtEnd - newAtStart; }
  int eigenAllocations() const { return eigenAtEnd - eigenAtStart; }
};

SimulationRun runWatched(const Scene& scene, ControllerType controller, TraceSink* sink, LoopWindow& window) {
  auto monitor = WorldCollisionMonitor::fromScene(scene);
  SimulationOptions options;
  options.collisions = &*monitor;
  options.traceSink = sink;
  options.control.progress = window.callback();
  auto run = simulate(scene, controller, options);
  Eigen::internal::set_is_malloc_allowed(true);
  return std::move(run).value();
}

}  // namespace

class TestRunLoop : public QObject {
  Q_OBJECT

 private slots:
  void rowsAllocateNothing() {
    // Feedforward on the paper scene: no contact; the rows are kept in memory.
    const Scene paper = Scene::paperDefaults();
    LoopWindow window;
    const SimulationRun run = runWatched(paper, ControllerType::Feedforward, nullptr, window);
    QVERIFY(run.outcome.status == RunStatus::Ok);
    QVERIFY(window.closed());
    QCOMPARE(window.allocations(), 0L);
    QCOMPARE(window.eigenAllocations(), 0);
  }

  void theWindowSeesAnAllocation() {
    // The guards themselves: an operator new inside a window is counted; in the release
    // preset an Eigen heap allocation of this file too. (Not with asserts on: Eigen's inline
    // check exists once in the executable, and the engine's copy of it, which asserts, may be
    // the one kept.)
    LoopWindow window;
    const auto progress = window.callback();
    const int total = 2 * kProgressInterval;
    progress(0, total);
    // (volatile: the compiler may not drop the new/delete pair)
    double* volatile boxed = new double(1.0);
#ifdef NDEBUG
    Eigen::VectorXd heap = Eigen::VectorXd::Constant(64, *boxed);
#endif
    progress(total, total);
    Eigen::internal::set_is_malloc_allowed(true);
    delete boxed;
    QVERIFY(window.closed());
    QVERIFY(window.allocations() >= 1);
#ifdef NDEBUG
    QCOMPARE(heap.size(), Eigen::Index{64});
    QVERIFY(window.eigenAllocations() >= 1);
#endif
  }

  void collidingRowsAllocateNothingWhenStreamed() {
    // PD on the paper scene touches the overhead disc from step 716 on: every row after it is
    // a contact row (overlap test, contact points, collision columns). The first collision is
    // named once (its message allocates); the window starts after it.
    const Scene paper = Scene::paperDefaults();
    CountingSink sink;
    LoopWindow window;
    window.from = 3 * kProgressInterval;
    const SimulationRun run = runWatched(paper, ControllerType::Pd, &sink, window);
    QVERIFY(run.outcome.status == RunStatus::Collision);
    QVERIFY(run.outcome.step < window.from);
    QVERIFY(run.summary.contactTime > 0.5);  // contact rows inside the window
    QVERIFY(window.closed());
    QCOMPARE(window.allocations(), 0L);
    QCOMPARE(window.eigenAllocations(), 0);
    // In memory the contact log of the rows grows geometrically: a few allocations, not one a row.
    LoopWindow kept;
    kept.from = window.from;
    const SimulationRun inMemory = runWatched(paper, ControllerType::Pd, nullptr, kept);
    QVERIFY(kept.closed());
    QVERIFY(inMemory.contacts.points().size() > 100);
    QVERIFY2(kept.allocations() < 40, qPrintable(QString::number(kept.allocations())));
    QCOMPARE(inMemory.summary.contactTime, run.summary.contactTime);
  }

  void streamedCsvIsTheInMemoryCsv() {
    const Scene paper = Scene::paperDefaults();
    const ControllerType controllers[] = {ControllerType::OpenLoop, ControllerType::Pd, ControllerType::Feedforward,
                                          ControllerType::ComputedTorque};
    const auto kept = runScene(paper, controllers);
    QVERIFY(kept.ok());
    QCOMPARE(kept->runs.size(), std::size_t{4});
    for (const int every : {1, 7, 300}) {
      std::vector<std::ostringstream> files(4);
      std::vector<std::unique_ptr<TraceCsvWriter>> writers;
      for (auto& file : files) writers.push_back(std::make_unique<TraceCsvWriter>(file, paper.links(), every));
      RunSceneOptions options;
      options.traceSink = [&writers](std::size_t c) -> TraceSink* { return writers[c].get(); };
      const auto streamed = runScene(paper, controllers, options);
      QVERIFY(streamed.ok());
      for (std::size_t c = 0; c < 4; ++c) {
        writers[c]->flush();
        const SimulationRun& a = kept->runs[c];
        const SimulationRun& b = streamed->runs[c];
        QCOMPARE(b.trace.rows(), 0);  // the rows went to the file
        QVERIFY(b.trace.capacity() <= kStreamBlockRows);
        QCOMPARE(writers[c]->rows(), traceCsvRows(a.trace, every));
        QVERIFY2(files[c].str() == traceToCsv(a.trace, every), toString(a.controller).data());
        QCOMPARE(b.summary.maxPostureError, a.summary.maxPostureError);
        QCOMPARE(b.summary.rmsPostureError, a.summary.rmsPostureError);
        QCOMPARE(b.summary.maxTipError, a.summary.maxTipError);
        QCOMPARE(b.summary.rmsTipError, a.summary.rmsTipError);
        QCOMPARE(b.summary.maxAbsTorque, a.summary.maxAbsTorque);
        QCOMPARE(b.summary.maxContactForce, a.summary.maxContactForce);
        QCOMPARE(b.summary.contactTime, a.summary.contactTime);
        QCOMPARE(b.outcome.message, a.outcome.message);
      }
    }
  }

  void streamedRunHoldsOneBlockWhateverItsLength() {
    Scene scene = Scene::paperDefaults();
    scene.obstacles.clear();
    scene.timing.duration = 100.0;  // 20 000 steps
    CountingSink sink;
    SimulationOptions options;
    options.traceSink = &sink;
    const auto run = simulate(scene, ControllerType::Feedforward, options);
    QVERIFY(run.ok());
    QCOMPARE(run->steps, 20000);
    QCOMPARE(sink.rows, 20001);
    QVERIFY(sink.inOrder);
    QCOMPARE(sink.largestBlock, kStreamBlockRows);
    QCOMPARE(run->trace.capacity(), kStreamBlockRows);
    QVERIFY(run->contacts.rows() == 0);  // not kept when streaming
    // The estimate says the same: streamed, the trace part does not grow with the steps.
    Scene longer = scene;
    longer.timing.duration = 1e4;  // 2 000 000 steps
    const RunMemoryEstimate a = estimateRunMemory(scene, 1, TraceStorage::Streamed);
    const RunMemoryEstimate b = estimateRunMemory(longer, 1, TraceStorage::Streamed);
    QCOMPARE(a.trace, b.trace);
    QCOMPARE(a.trace, std::uint64_t{kStreamBlockRows} * 89 * 8);
    QVERIFY(b.total() < std::uint64_t{64} << 20);
    QVERIFY(estimateRunMemory(longer).trace > 1000 * b.trace);
    // A long arm holds fewer rows: the block stays within kStreamBlockBytes, O(n).
    QCOMPARE(streamBlockRows(10), kStreamBlockRows);
    QCOMPARE(streamBlockRows(30000), 2);  // a row of 210 019 columns is 1.7 MB
    QCOMPARE(streamBlockRows(1000000), 1);
    Scene longArm = longer;
    longArm.arm.definition.links.assign(30000, LinkDefinition{0.8 / 30000, 3.0 / 30000, std::nullopt, std::nullopt, 0.0});
    QCOMPARE(estimateRunMemory(longArm, 1, TraceStorage::Streamed).traceRows, std::uint64_t{2});
    const auto fits = checkRunMemory(estimateRunMemory(longer, 4, TraceStorage::Streamed), std::uint64_t{1} << 20);
    QVERIFY(!fits.ok());
    QVERIFY2(QString::fromStdString(fits.error()).contains("(4 × 256 rows held while streaming × 89 columns)"),
             fits.error().c_str());
  }
};

QTEST_APPLESS_MAIN(TestRunLoop)
#include "test_run_loop.moc"
