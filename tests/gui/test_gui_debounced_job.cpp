// SPDX-License-Identifier: GPL-3.0-or-later
// The job class of the workbench's runners (app/gui/runners/debounced_job.hpp): requests within
// the debounce coalesce into one job, a new job cancels the one in flight and supersedes it
// (neither its progress nor its result is delivered), generations increase, busyChanged flips
// once per burst, and the destructor cancels and waits. The runners built on it are checked
// end to end: a superseded simulation request is not announced, the last one is.

#include <QSignalSpy>
#include <QTest>

#include <atomic>
#include <memory>
#include <thread>

#include "app/gui/runners/debounced_job.hpp"
#include "app/gui/runners/obstacle_map_runner.hpp"
#include "app/gui/runners/simulation_runner.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Turns a hang into a failure [ms]; not a timing limit.
constexpr int kHangGuard = 30000;

/// Work that counts its runs and, when delivered, its deliveries.
JobWork countingWork(std::shared_ptr<std::atomic<int>> runs, std::shared_ptr<int> deliveries) {
  return [runs, deliveries](const JobContext&) -> std::function<void()> {
    ++*runs;
    return [deliveries] { ++*deliveries; };
  };
}

/// Work that blocks until it is cancelled (started and sawCancel tell what happened), then
/// reports progress (which must not arrive) and returns a delivery (which must not run).
JobWork blockingWork(std::shared_ptr<std::atomic<bool>> started, std::shared_ptr<std::atomic<bool>> sawCancel,
                     std::shared_ptr<int> deliveries) {
  return [started, sawCancel, deliveries](const JobContext& context) -> std::function<void()> {
    started->store(true);
    while (!context.cancel->load()) std::this_thread::yield();
    sawCancel->store(true);
    context.progress(5, 10);
    return [deliveries] { ++*deliveries; };
  };
}

}  // namespace

class TestGuiDebouncedJob : public QObject {
  Q_OBJECT

 private slots:
  void requestsWithinDebounceCoalesce() {
    DebouncedJob job(20);
    QSignalSpy busy(&job, &DebouncedJob::busyChanged);
    std::shared_ptr<std::atomic<int>> runs[3];
    std::shared_ptr<int> deliveries[3];
    for (int k = 0; k < 3; ++k) {
      runs[k] = std::make_shared<std::atomic<int>>(0);
      deliveries[k] = std::make_shared<int>(0);
      job.request(countingWork(runs[k], deliveries[k]));
    }
    QVERIFY(job.isBusy());
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QCOMPARE(runs[0]->load(), 0);
    QCOMPARE(runs[1]->load(), 0);
    QCOMPARE(runs[2]->load(), 1);
    QCOMPARE(*deliveries[2], 1);
    QCOMPARE(job.generation(), 1);
    QCOMPARE(job.delivered(), 1);
    QCOMPARE(busy.count(), 2);  // true once, false once
    QCOMPARE(busy.at(0).at(0).toBool(), true);
    QCOMPARE(busy.at(1).at(0).toBool(), false);
  }

  void newJobCancelsAndSupersedesTheRunningOne() {
    DebouncedJob job(1);
    QSignalSpy progress(&job, &DebouncedJob::progress);
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto oldDeliveries = std::make_shared<int>(0);
    job.request(blockingWork(started, sawCancel, oldDeliveries));
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    QCOMPARE(job.generation(), 1);

    auto newDeliveries = std::make_shared<int>(0);
    job.request([newDeliveries](const JobContext& context) -> std::function<void()> {
      context.progress(7, 10);
      return [newDeliveries] { ++*newDeliveries; };
    });
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QVERIFY(sawCancel->load());      // starting job 2 cancelled job 1
    QCOMPARE(*oldDeliveries, 0);     // job 1 was superseded: its result is dropped
    QCOMPARE(*newDeliveries, 1);
    QCOMPARE(job.generation(), 2);
    QCOMPARE(job.delivered(), 1);
    // Only the newest job's progress arrives.
    for (const QList<QVariant>& emitted : progress) QCOMPARE(emitted.at(0).toInt(), 7);
    QCOMPARE(progress.count(), 1);
  }

  void generationsIncreaseAcrossBursts() {
    DebouncedJob job(1);
    std::vector<int> seen;
    for (int burst = 0; burst < 3; ++burst) {
      job.request([&seen](const JobContext& context) -> std::function<void()> {
        const int generation = context.generation;
        return [&seen, generation] { seen.push_back(generation); };
      });
      QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    }
    QCOMPARE(seen, (std::vector<int>{1, 2, 3}));
    QCOMPARE(job.delivered(), 3);
  }

  void destructorCancelsAndWaits() {
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto deliveries = std::make_shared<int>(0);
    {
      DebouncedJob job(1);
      job.request(blockingWork(started, sawCancel, deliveries));
      QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    }  // ~DebouncedJob: cancel, wait for the worker
    QVERIFY(sawCancel->load());
    QCoreApplication::processEvents();
    QCOMPARE(*deliveries, 0);
  }

  void supersededSimulationIsNotAnnounced() {
    SimulationRunner runner;
    int finished = 0;
    connect(&runner, &SimulationRunner::finished, this, [&finished] { ++finished; });
    Scene first = Scene::paperDefaults();
    first.timing.duration = 4.0;
    Scene second = Scene::paperDefaults();
    second.timing.duration = 2.0;
    runner.request(first);
    runner.request(second);  // within the debounce: the first never runs
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(finished, 1);
    const auto result = runner.lastResult();
    QVERIFY(result != nullptr);
    QVERIFY2(result->error.empty(), result->error.c_str());
    QCOMPARE(result->scene.timing.duration, 2.0);
    QCOMPARE(result->runs.size(), std::size_t{1});
    QVERIFY(result->world != nullptr);  // the paper scene has obstacles: its world is shared
  }

  void obstacleMapDeliversTheLastSlice() {
    ObstacleMapRunner runner;
    std::vector<PostureSlice> finished;
    connect(&runner, &ObstacleMapRunner::finished, this,
            [&finished](const PostureSlice& slice) { finished.push_back(slice); });
    const Scene scene = Scene::paperDefaults();
    runner.request(scene, 0.1, 1.5);
    runner.request(scene, 0.2, 1.5);
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(finished.size(), std::size_t{1});
    const PostureSlice& slice = finished.front();
    QCOMPARE(slice.spec.alpha0, 0.2);
    QCOMPARE(static_cast<int>(slice.cells.size()), ObstacleMapRunner::kGridNodes * ObstacleMapRunner::kGridNodes);
  }
};

QTEST_MAIN(TestGuiDebouncedJob)
#include "test_gui_debounced_job.moc"
