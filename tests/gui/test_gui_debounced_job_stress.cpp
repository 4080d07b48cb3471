// SPDX-License-Identifier: GPL-3.0-or-later
// DebouncedJob (app/gui/runners/debounced_job.hpp) under requests, cancels, partial results,
// progress reports and destruction arriving in every order, from many seeds: the order is drawn
// at random and the jobs sleep for random short times, so that the worker and the GUI thread
// interleave differently each time (run it under the tsan preset to look for data races).
// Checked: only the newest started job delivers (generations strictly increase, and a delivery
// is for DebouncedJob::generation() at that moment); a request that is neither cancelled nor
// superseded is delivered; nothing is delivered after the job object is destroyed.
#include <QtTest/QtTest>

#include <atomic>
#include <chrono>
#include <memory>
#include <random>
#include <thread>

#include "app/gui/runners/debounced_job.hpp"

using posturelab::gui::DebouncedJob;
using posturelab::gui::JobContext;

namespace {

/// A hang guard, not a timing limit [ms].
constexpr int kIdleWait = 60000;

/// What the deliveries of one job object saw.
struct Seen {
  int lastGeneration = 0;
  int deliveries = 0;
  int partials = 0;
  bool outOfOrder = false;
  bool notNewest = false;
};

}  // namespace

class TestGuiDebouncedJobStress : public QObject {
  Q_OBJECT

 private slots:
  void requestsCancelsAndResultsInEveryOrder_data() {
    QTest::addColumn<unsigned>("seed");
    for (unsigned seed = 1; seed <= 24; ++seed) QTest::addRow("seed %u", seed) << seed;
  }

  void requestsCancelsAndResultsInEveryOrder() {
    QFETCH(unsigned, seed);
    std::mt19937 random(seed);
    auto below = [&random](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
    auto job = std::make_unique<DebouncedJob>(below(3));
    auto seen = std::make_shared<Seen>();
    DebouncedJob* raw = job.get();
    int lastRequestGeneration = -1;  // the request to be delivered at the end, if not cancelled
    bool lastWasCancel = false;
    for (int step = 0; step < 200; ++step) {
      const int pick = below(10);
      if (pick < 6) {
        const int sleepMicroseconds = below(1500);
        const bool partial = below(3) == 0;
        job->request([seen, raw, sleepMicroseconds, partial](const JobContext& context) -> std::function<void()> {
          for (int k = 0; k < 4; ++k) {
            if (context.control.cancelled()) break;
            std::this_thread::sleep_for(std::chrono::microseconds(sleepMicroseconds / 4));
            context.control.report(k + 1, 4);
            if (partial && k == 1)
              context.deliverPartial([seen] { ++seen->partials; });
          }
          const int generation = context.generation;
          const bool cancelled = context.control.cancelled();
          return [seen, raw, generation, cancelled] {
            if (generation <= seen->lastGeneration) seen->outOfOrder = true;
            if (generation != raw->generation()) seen->notNewest = true;
            seen->lastGeneration = generation;
            if (!cancelled) ++seen->deliveries;
          };
        });
        lastWasCancel = false;
        lastRequestGeneration = 0;
      } else if (pick < 8) {
        job->cancel();
        lastWasCancel = true;
      } else {
        QTest::qWait(below(3));
      }
      if (below(4) == 0) QCoreApplication::processEvents();
    }
    QVERIFY(QTest::qWaitFor([&] { return !job->isBusy(); }, kIdleWait));
    QVERIFY2(!seen->outOfOrder, "a delivery of an older generation after a newer one");
    QVERIFY2(!seen->notNewest, "a delivery of a job that was not the newest started");
    if (!lastWasCancel && lastRequestGeneration == 0) {
      QCOMPARE(seen->lastGeneration, job->generation());  // the last request was delivered
    }
    // Destroyed with a job in flight: nothing arrives afterwards.
    auto late = std::make_shared<std::atomic<bool>>(false);
    job->request([late](const JobContext& context) -> std::function<void()> {
      while (!context.control.cancelled()) std::this_thread::sleep_for(std::chrono::microseconds(100));
      return [late] { *late = true; };
    });
    QTest::qWait(below(5));
    job.reset();
    QTest::qWait(10);
    QVERIFY2(!late->load(), "delivered after destruction");
  }
};

QTEST_MAIN(TestGuiDebouncedJobStress)
#include "test_gui_debounced_job_stress.moc"
