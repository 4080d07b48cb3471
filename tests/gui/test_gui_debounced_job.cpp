// SPDX-License-Identifier: GPL-3.0-or-later
// The job class of the workbench's runners (app/gui/runners/debounced_job.hpp): requests within
// the debounce coalesce into one job, a new job cancels the one in flight and supersedes it
// (neither its progress nor its result is delivered), generations increase, busyChanged flips
// once per burst, and the destructor cancels and waits. The runners built on it are checked
// end to end: a superseded simulation request is not announced, the last one is; the map
// comes coarse first; a gain edit keeps the World and the map, an obstacle edit the motions.
// A job that superseded another runs to its end while newer requests wait (only the newest);
// the obstacle map's such job ends after its coarse map, so the waiting request starts then.
// cancel(): a running job sees its flag and its delivery (which says "cancelled") still
// arrives; a waiting request is dropped; a request after a cancel runs, superseding the
// cancelled job at once; supersede works as before afterwards; the runners report it.
// What a job hands the GUI thread arrives in the order posted, and a delivery may delete its
// job with more waiting.
//
// Nothing here depends on the machine's speed: requests made without returning to the event
// loop coalesce whatever the debounce (its timer fires only from the loop); the progress delay
// runs on a clock the jobs advance themselves (app/gui/runners/job_clock.hpp); "the debounce has
// fired" is a zero-interval timer started after it having fired (timers of equal timeout
// fire in the order they were started); and "did not run" is checked after such an event.

#include <QSignalSpy>
#include <QString>
#include <QTest>
#include <QTimer>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "app/gui/runners/debounced_job.hpp"
#include "app/gui/runners/job_clock.hpp"
#include "app/gui/runners/obstacle_map_runner.hpp"
#include "app/gui/runners/simulation_runner.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Turns a hang into a failure [ms]; not a timing limit.
constexpr int kHangGuard = 30000;

/// A clock for the progress delay that only moves when a job advances it (any thread).
class ManualClock {
 public:
  JobClock clock() {
    return [now = now_] { return std::chrono::steady_clock::time_point(std::chrono::milliseconds(now->load())); };
  }
  void advance(int milliseconds) { *now_ += milliseconds; }

 private:
  std::shared_ptr<std::atomic<long long>> now_ = std::make_shared<std::atomic<long long>>(0);
};

/// Returns once every zero-interval timer started before the call has fired (a QTimer of
/// interval 0 started now fires after them).
bool passZeroTimers() {
  QTimer after;
  after.setSingleShot(true);
  QSignalSpy fired(&after, &QTimer::timeout);
  after.start(0);
  return fired.wait(kHangGuard);
}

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
    while (!context.control.cancelled()) std::this_thread::yield();
    sawCancel->store(true);
    context.control.report(5, 10);
    return [deliveries] { ++*deliveries; };
  };
}

}  // namespace

class TestGuiDebouncedJob : public QObject {
  Q_OBJECT

 private slots:
  void cleanup() { setJobClock({}); }  // steady_clock again after a test that set its own

  void requestsWithinDebounceCoalesce() {
    // (the three requests come within one pass of the event loop: the debounce cannot end
    // between them, however slow the machine)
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
    ManualClock clock;
    setJobClock(clock.clock());
    QSignalSpy progress(&job, &DebouncedJob::progress);
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto oldDeliveries = std::make_shared<int>(0);
    // Job 1 has run long enough for its progress to show (clock) when it reports after its
    // cancel: only its being superseded drops that report.
    const JobWork blocking = blockingWork(started, sawCancel, oldDeliveries);
    job.request([blocking, clock](const JobContext& context) mutable {
      clock.advance(10 * DebouncedJob::kProgressDelayMilliseconds);
      return blocking(context);
    });
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    QCOMPARE(job.generation(), 1);

    auto newDeliveries = std::make_shared<int>(0);
    job.request([newDeliveries, clock](const JobContext& context) mutable -> std::function<void()> {
      clock.advance(DebouncedJob::kProgressDelayMilliseconds - 1);
      context.control.report(3, 10);  // too early: a short job shows no progress
      clock.advance(1);
      context.control.report(7, 10);  // the job has run kProgressDelayMilliseconds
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

  void obstacleMapDeliversTheLastSliceCoarseFirst() {
    ObstacleMapRunner runner;
    std::vector<PostureSlice> finished;
    connect(&runner, &ObstacleMapRunner::finished, this,
            [&finished](const PostureSlice& slice) { finished.push_back(slice); });
    const Scene scene = Scene::paperDefaults();
    runner.request(scene, 0.1, 1.5);
    runner.request(scene, 0.2, 1.5);
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(runner.jobsStarted(), 1);  // the two requests coalesced
    // The coarse grid first, then the full one, both of the last request.
    QCOMPARE(finished.size(), std::size_t{2});
    QCOMPARE(finished[0].spec.a1Count, ObstacleMapRunner::kCoarseNodes);
    QCOMPARE(static_cast<int>(finished[0].cells.size()), ObstacleMapRunner::kCoarseNodes * ObstacleMapRunner::kCoarseNodes);
    QCOMPARE(finished[1].spec.a1Count, ObstacleMapRunner::kGridNodes);
    QCOMPARE(static_cast<int>(finished[1].cells.size()), ObstacleMapRunner::kGridNodes * ObstacleMapRunner::kGridNodes);
    for (const PostureSlice& slice : finished) QCOMPARE(slice.spec.alpha0, 0.2);
    // Longer arms get a coarser first map (the same work per map): nodes² · n constant.
    QCOMPARE(ObstacleMapRunner::coarseNodes(10), ObstacleMapRunner::kCoarseNodes);
    QCOMPARE(ObstacleMapRunner::coarseNodes(40), ObstacleMapRunner::kCoarseNodes / 2);
    QCOMPARE(ObstacleMapRunner::coarseNodes(1000), ObstacleMapRunner::kCoarseMinNodes);
    // The coarse map agrees with the full one where their nodes coincide (the corners).
    QCOMPARE(finished[0].cellAt(0, 0), finished[1].cellAt(0, 0));
    QCOMPARE(finished[0].cellAt(ObstacleMapRunner::kCoarseNodes - 1, ObstacleMapRunner::kCoarseNodes - 1),
             finished[1].cellAt(ObstacleMapRunner::kGridNodes - 1, ObstacleMapRunner::kGridNodes - 1));
  }

  void obstacleMapRequestWaitingForASupersedingJobSkipsItsFullMap() {
    // The end of a drag: job 2 superseded job 1, and the last position's request waits for job 2
    // (DebouncedJob). Job 2 delivers its coarse map and ends there: the last position's maps
    // follow at once, not after a full map of a position already left (≈ 3 s on 1000 links).
    ObstacleMapRunner runner;
    std::vector<std::pair<double, int>> finished;  // (obstacle 0's x [m], nodes per axis)
    connect(&runner, &ObstacleMapRunner::finished, this, [&](const PostureSlice& slice) {
      finished.emplace_back(std::get<CircleObstacle>(runner.lastScene().obstacles[0].shape).center.x(), slice.spec.a1Count);
    });
    // 100 links: a coarse map long enough that job 2 cannot have shown it when the third
    // request comes (that request would then supersede job 2 at once, as DebouncedJob does).
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links.assign(100, LinkDefinition{0.008, 0.03, std::nullopt, std::nullopt, 0.0});
    QVERIFY(std::holds_alternative<CircleObstacle>(scene.obstacles[0].shape));
    auto& x = std::get<CircleObstacle>(scene.obstacles[0].shape).center.x();
    const double x0 = x;
    runner.request(scene, 0.1, 1.5);
    QTRY_VERIFY_WITH_TIMEOUT(runner.jobsStarted() == 1, kHangGuard);
    x = x0 + 0.01;
    runner.request(scene, 0.1, 1.5);  // supersedes job 1 at once
    QTRY_VERIFY_WITH_TIMEOUT(runner.jobsStarted() == 2, kHangGuard);
    x = x0 + 0.02;
    runner.request(scene, 0.1, 1.5);  // waits for job 2, which delivered nothing yet
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(runner.jobsStarted(), 3);
    for (const auto& [at, nodes] : finished)
      QVERIFY2(!(at == x0 + 0.01 && nodes == ObstacleMapRunner::kGridNodes), "a full map of the position left was computed");
    QVERIFY(finished.size() >= 2);
    QCOMPARE(finished[finished.size() - 2], std::make_pair(x0 + 0.02, ObstacleMapRunner::coarseNodes(100)));
    QCOMPARE(finished.back(), std::make_pair(x0 + 0.02, ObstacleMapRunner::kGridNodes));
  }

  void obstacleMapKeepsItsMapForAGainEdit() {
    ObstacleMapRunner runner;
    int finished = 0;
    connect(&runner, &ObstacleMapRunner::finished, this, [&finished] { ++finished; });
    Scene scene = Scene::paperDefaults();
    runner.request(scene, 0.1, 1.5);
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(runner.jobsStarted(), 1);
    scene.controller.kp = 2.5;
    scene.timing.duration = 5.0;
    runner.request(scene, 0.1, 1.5);  // same obstacles, arm and slice: nothing to do
    QVERIFY(!runner.isBusy());
    QCOMPARE(runner.jobsStarted(), 1);
    std::get<CircleObstacle>(scene.obstacles[0].shape).center.x() += 0.01;
    runner.request(scene, 0.1, 1.5);  // an obstacle moved: a new map
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(runner.jobsStarted(), 2);
    QCOMPARE(finished, 4);
  }

  void simulationRunnerRecomputesOnlyWhatAnEditTouches() {
    SimulationRunner runner;
    runner.setCompare(true);
    Scene scene = Scene::paperDefaults();
    runner.request(scene);
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(runner.cache().worldsBuilt(), 1);
    QCOMPARE(runner.cache().runsSimulated(), 4);
    const auto first = runner.lastResult();
    // A gain edit: the same World, every controller simulated again.
    scene.controller.kv = 0.03;
    runner.request(scene);
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(runner.cache().worldsBuilt(), 1);
    QCOMPARE(runner.cache().runsSimulated(), 8);
    QVERIFY(runner.lastResult()->world == first->world);
    // An obstacle moved (rigid plant): a new World; the motions that reached the end are
    // replayed, only a diverged one is simulated again.
    int reachedEnd = 0;
    for (const SimulationRun& run : runner.lastResult()->runs)
      reachedEnd += run.outcome.status == RunStatus::Ok || run.outcome.status == RunStatus::Collision;
    QVERIFY(reachedEnd >= 2);
    std::get<CircleObstacle>(scene.obstacles[0].shape).center.y() -= 0.02;
    runner.request(scene);
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(runner.cache().worldsBuilt(), 2);
    QCOMPARE(runner.cache().runsReplayed(), reachedEnd);
    QCOMPARE(runner.cache().runsSimulated(), 8 + 4 - reachedEnd);
    QCOMPARE(runner.lastResult()->runs.size(), std::size_t{4});
    QCOMPARE(runner.lastResult()->scene.obstacles[0].name, scene.obstacles[0].name);
  }

  void aSupersedingJobRunsToItsEnd() {
    DebouncedJob job(0);
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto firstDeliveries = std::make_shared<int>(0);
    job.request(blockingWork(started, sawCancel, firstDeliveries));
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    // Job 2 supersedes job 1 and then holds the worker until released.
    auto release = std::make_shared<std::atomic<bool>>(false);
    auto secondStarted = std::make_shared<std::atomic<bool>>(false);
    auto secondCancelled = std::make_shared<std::atomic<bool>>(false);
    std::vector<int> delivered;
    job.request([release, secondStarted, secondCancelled, &delivered](const JobContext& context) -> std::function<void()> {
      secondStarted->store(true);
      while (!release->load() && !context.control.cancelled()) std::this_thread::yield();
      secondCancelled->store(context.control.cancelled());
      return [&delivered] { delivered.push_back(2); };
    });
    QTRY_VERIFY_WITH_TIMEOUT(secondStarted->load(), kHangGuard);
    QVERIFY(sawCancel->load());
    // Requests 3 and 4 arrive while job 2 runs: it is not cancelled, only 4 waits for it.
    auto thirdRuns = std::make_shared<std::atomic<int>>(0);
    auto thirdDeliveries = std::make_shared<int>(0);
    job.request(countingWork(thirdRuns, thirdDeliveries));
    QVERIFY(passZeroTimers());  // request 3's debounce ended: it found job 2 running, waits
    job.request([&delivered](const JobContext&) -> std::function<void()> {
      return [&delivered] { delivered.push_back(4); };
    });
    QVERIFY(passZeroTimers());  // and request 4's, which replaced it
    QVERIFY(!secondCancelled->load());
    QCOMPARE(job.generation(), 2);
    release->store(true);
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QCOMPARE(delivered, (std::vector<int>{2, 4}));
    QCOMPARE(thirdRuns->load(), 0);
    QCOMPARE(*firstDeliveries, 0);
    QCOMPARE(job.superseded(), 1);
    QCOMPARE(job.generation(), 3);
  }

  void aJobThatShowedAPartialResultIsSupersededAtOnce() {
    DebouncedJob job(0);
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto firstDeliveries = std::make_shared<int>(0);
    job.request(blockingWork(started, sawCancel, firstDeliveries));
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    // Job 2 (superseding job 1) shows a coarse result, then works until cancelled.
    std::vector<QString> shown;
    auto secondCancelled = std::make_shared<std::atomic<bool>>(false);
    job.request([&shown, secondCancelled](const JobContext& context) -> std::function<void()> {
      context.deliverPartial([&shown] { shown.push_back("coarse 2"); });
      while (!context.control.cancelled()) std::this_thread::yield();
      secondCancelled->store(true);
      return [&shown] { shown.push_back("fine 2"); };
    });
    QTRY_VERIFY_WITH_TIMEOUT(!shown.empty(), kHangGuard);
    job.request([&shown](const JobContext&) -> std::function<void()> {
      return [&shown] { shown.push_back("fine 3"); };
    });
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QVERIFY(secondCancelled->load());
    QCOMPARE(shown, (std::vector<QString>{"coarse 2", "fine 3"}));
    QCOMPARE(job.superseded(), 2);
  }
  void cancelStopsTheRunningJobAndItIsStillDelivered() {
    DebouncedJob job(0);
    QSignalSpy busy(&job, &DebouncedJob::busyChanged);
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto deliveries = std::make_shared<int>(0);
    job.request(blockingWork(started, sawCancel, deliveries));
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    QCOMPARE(job.cancel(), DebouncedJob::Cancelled::Running);
    QVERIFY(job.isBusy());  // until the worker has stopped and delivered
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QVERIFY(sawCancel->load());
    QCOMPARE(*deliveries, 1);  // the job's own delivery reports the cancellation
    QCOMPARE(job.cancelled(), 1);
    QCOMPARE(job.superseded(), 0);
    QCOMPARE(busy.count(), 2);
    QCOMPARE(job.cancel(), DebouncedJob::Cancelled::Nothing);  // idle: nothing to cancel
    QCOMPARE(job.cancelled(), 1);
  }

  void cancelDropsAWaitingRequest() {
    // (request and cancel within one pass of the event loop: the debounce cannot end between)
    DebouncedJob job(0);
    QSignalSpy busy(&job, &DebouncedJob::busyChanged);
    auto runs = std::make_shared<std::atomic<int>>(0);
    auto deliveries = std::make_shared<int>(0);
    job.request(countingWork(runs, deliveries));
    QVERIFY(job.isBusy());
    QCOMPARE(job.cancel(), DebouncedJob::Cancelled::Request);
    QVERIFY(!job.isBusy());
    // Past the end of the debounce (a later zero timer has fired), and a job requested after
    // the cancel has run and been delivered: the dropped request would have run before it.
    QVERIFY(passZeroTimers());
    DebouncedJob witness(0);
    auto witnessRuns = std::make_shared<std::atomic<int>>(0);
    auto witnessDeliveries = std::make_shared<int>(0);
    witness.request(countingWork(witnessRuns, witnessDeliveries));
    QTRY_VERIFY_WITH_TIMEOUT(*witnessDeliveries == 1, kHangGuard);
    QCOMPARE(runs->load(), 0);
    QCOMPARE(*deliveries, 0);
    QCOMPARE(job.generation(), 0);
    QCOMPARE(busy.count(), 2);  // true at the request, false at the cancel
  }

  void aRequestAfterCancelRunsAndSupersedesTheCancelledJob() {
    DebouncedJob job(0);
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto oldDeliveries = std::make_shared<int>(0);
    job.request(blockingWork(started, sawCancel, oldDeliveries));
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    QCOMPARE(job.cancel(), DebouncedJob::Cancelled::Running);
    // At once, before the cancelled job has delivered: the new request replaces it.
    auto runs = std::make_shared<std::atomic<int>>(0);
    auto deliveries = std::make_shared<int>(0);
    job.request(countingWork(runs, deliveries));
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QCOMPARE(runs->load(), 1);
    QCOMPARE(*deliveries, 1);
    QCOMPARE(*oldDeliveries, 0);  // superseded: "cancelled" is not reported after a newer edit
    QCOMPARE(job.superseded(), 0);  // it was cancelled, not superseded
    QCOMPARE(job.generation(), 2);
    // And after the cancelled job is gone, the next one runs as usual.
    job.request(countingWork(runs, deliveries));
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QCOMPARE(runs->load(), 2);
    QCOMPARE(*deliveries, 2);
  }

  void supersedeStillWorksAfterACancel() {
    DebouncedJob job(0);
    auto started = std::make_shared<std::atomic<bool>>(false);
    auto sawCancel = std::make_shared<std::atomic<bool>>(false);
    auto firstDeliveries = std::make_shared<int>(0);
    job.request(blockingWork(started, sawCancel, firstDeliveries));
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), kHangGuard);
    QCOMPARE(job.cancel(), DebouncedJob::Cancelled::Running);
    // Job 2 replaces the cancelled job 1 and blocks; it did not supersede live work, so
    // request 3 supersedes it at once (it does not wait for job 2 to end).
    auto secondStarted = std::make_shared<std::atomic<bool>>(false);
    auto secondCancelled = std::make_shared<std::atomic<bool>>(false);
    auto secondDeliveries = std::make_shared<int>(0);
    job.request(blockingWork(secondStarted, secondCancelled, secondDeliveries));
    QTRY_VERIFY_WITH_TIMEOUT(secondStarted->load(), kHangGuard);
    auto runs = std::make_shared<std::atomic<int>>(0);
    auto deliveries = std::make_shared<int>(0);
    job.request(countingWork(runs, deliveries));
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    QVERIFY(secondCancelled->load());
    QCOMPARE(*secondDeliveries, 0);
    QCOMPARE(*firstDeliveries, 0);
    QCOMPARE(*deliveries, 1);
    QCOMPARE(job.superseded(), 1);
    QCOMPARE(job.cancelled(), 1);
    QCOMPARE(job.generation(), 3);
  }

  void simulationRunnerReportsACancelledRunAndKeepsItsResult() {
    SimulationRunner runner;
    QSignalSpy cancelled(&runner, &SimulationRunner::cancelled);
    QSignalSpy finished(&runner, &SimulationRunner::finished);
    runner.request(Scene::paperDefaults());
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    const auto before = runner.lastResult();
    QVERIFY(before != nullptr);
    // Minutes of work (2000 plant substeps per 1 ms control step, 60 s): cancelled once it reports.
    Scene slow = Scene::paperDefaults();
    slow.timing.duration = 60.0;
    slow.simulation.dt = 0.001;
    slow.simulation.substeps = 2000;
    QSignalSpy progress(&runner, &SimulationRunner::progress);
    runner.request(slow);
    QTRY_VERIFY_WITH_TIMEOUT(!progress.isEmpty(), kHangGuard);
    QVERIFY(runner.cancel());
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(cancelled.count(), 1);
    const double t = cancelled.at(0).at(0).toDouble();
    QVERIFY2(t > 0.0 && t < 60.0, qPrintable(QString::number(t)));
    QCOMPARE(finished.count(), 1);  // only the first request
    QVERIFY(runner.lastResult() == before);
    QCOMPARE(runner.jobsCancelled(), 1);
    QVERIFY(!runner.cancel());  // idle
  }

  void obstacleMapRunnerCancelKeepsNothingStale() {
    ObstacleMapRunner runner;
    QSignalSpy cancelled(&runner, &ObstacleMapRunner::cancelled);
    int finished = 0;
    connect(&runner, &ObstacleMapRunner::finished, this, [&finished] { ++finished; });
    const Scene scene = Scene::paperDefaults();
    runner.request(scene, 0.1, 1.5);
    QVERIFY(runner.cancel());  // before it started: dropped, reported at once
    QCOMPARE(cancelled.count(), 1);
    QVERIFY(!runner.isBusy());
    QCOMPARE(finished, 0);
    // The same inputs again compute (the cancelled request left no map of them).
    runner.request(scene, 0.1, 1.5);
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), kHangGuard);
    QCOMPARE(finished, 2);  // coarse and full
    QCOMPARE(runner.jobsStarted(), 1);
  }

  void aFloodOfNotesLetsTheEventLoopTurn() {
    // While the GUI thread is inside the job's first note, the worker posts 999 more and a
    // partial result. A call queued from inside that first note must run before them: one turn
    // of the event loop runs only the entries queued when it began (draining until the outbox
    // was empty ran all 1000 and the partial first, and a worker posting faster than the GUI
    // thread runs them could hold the event loop for as long as it ran).
    DebouncedJob job(0);
    std::mutex mutex;
    std::condition_variable changed;
    bool inFirstNote = false, allPosted = false;
    int notes = 0;
    bool partial = false;
    int notesBeforeTheQueuedCall = -1;
    bool partialBeforeTheQueuedCall = true;
    auto note = [&](int k) {
      ++notes;
      if (k != 0) return;
      std::unique_lock<std::mutex> lock(mutex);
      inFirstNote = true;
      changed.notify_all();
      changed.wait(lock, [&] { return allPosted; });
      QMetaObject::invokeMethod(
          &job,
          [&] {
            notesBeforeTheQueuedCall = notes;
            partialBeforeTheQueuedCall = partial;
          },
          Qt::QueuedConnection);
    };
    job.request([&](const JobContext& context) -> std::function<void()> {
      context.post([&] { note(0); });
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return inFirstNote; });
      }
      for (int k = 1; k < 1000; ++k) context.post([&, k] { note(k); });
      context.deliverPartial([&] { partial = true; });
      {
        const std::lock_guard<std::mutex> lock(mutex);
        allPosted = true;
      }
      changed.notify_all();
      return [] {};
    });
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy() && notesBeforeTheQueuedCall >= 0, kHangGuard);
    QCOMPARE(notes, 1000);
    QVERIFY(partial);
    QCOMPARE(notesBeforeTheQueuedCall, 1);
    QVERIFY(!partialBeforeTheQueuedCall);
  }

  void notesPartialsAndTheResultArriveInTheOrderPosted() {
    // Everything a job hands the GUI thread goes through one queue (the file comment of
    // debounced_job.hpp): a note, a partial result, another note and the result, posted in
    // that order by the worker, arrive in that order, and post() is not a partial result.
    DebouncedJob job(0);
    std::vector<QString> arrived;
    job.request([&arrived](const JobContext& context) -> std::function<void()> {
      context.post([&arrived] { arrived.push_back("note 1"); });
      context.deliverPartial([&arrived] { arrived.push_back("partial"); });
      for (int k = 2; k <= 50; ++k) context.post([&arrived, k] { arrived.push_back(QString("note %1").arg(k)); });
      return [&arrived] { arrived.push_back("result"); };
    });
    QTRY_VERIFY_WITH_TIMEOUT(!job.isBusy(), kHangGuard);
    std::vector<QString> expected{"note 1", "partial"};
    for (int k = 2; k <= 50; ++k) expected.push_back(QString("note %1").arg(k));
    expected.push_back("result");
    QCOMPARE(arrived, expected);
    QCOMPARE(job.delivered(), 1);
  }

  void aDeliveryMayDestroyItsJobWithMoreQueued() {
    // The result's delivery deletes the job while the worker's later notes wait in the same
    // queue: nothing of the deleted job runs afterwards (a crash or an ASan/TSan report if it did).
    auto* job = new DebouncedJob(0);
    QSignalSpy destroyed(job, &QObject::destroyed);
    auto notesAfter = std::make_shared<std::atomic<int>>(0);
    job->request([job, notesAfter](const JobContext& context) -> std::function<void()> {
      context.deliverPartial([job] { delete job; });
      // Posted after the partial result: they must never run.
      for (int k = 0; k < 20; ++k) context.post([notesAfter] { ++*notesAfter; });
      while (!context.control.cancelled()) std::this_thread::yield();
      return [notesAfter] { ++*notesAfter; };
    });
    QTRY_VERIFY_WITH_TIMEOUT(destroyed.count() == 1, kHangGuard);  // ~DebouncedJob cancelled the worker
    QVERIFY(passZeroTimers());
    QCOMPARE(notesAfter->load(), 0);
  }
};

QTEST_MAIN(TestGuiDebouncedJob)
#include "test_gui_debounced_job.moc"
