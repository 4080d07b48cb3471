// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/debounced_job.hpp"

#include <algorithm>
#include <climits>
#include <utility>

#include "app/gui/runners/job_clock.hpp"

namespace posturelab::gui {
namespace {

/// (done, total) for the progress signal's ints: as they are when total fits an int, else
/// the same fraction in millionths.
std::pair<int, int> narrowProgress(long long done, long long total) {
  if (total <= INT_MAX && done <= INT_MAX && done >= INT_MIN) return {static_cast<int>(done), static_cast<int>(total)};
  constexpr long long kUnits = RunControl::kFractionUnits;
  const long long scaled = total > 0 ? static_cast<long long>(static_cast<double>(done) / static_cast<double>(total) * kUnits) : 0;
  return {static_cast<int>(std::min(std::max(scaled, 0LL), kUnits)), static_cast<int>(kUnits)};
}

}  // namespace

DebouncedJob::DebouncedJob(int debounceMilliseconds, QObject* parent) : QObject(parent) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(debounceMilliseconds);
  connect(&debounce_, &QTimer::timeout, this, &DebouncedJob::start);
}

DebouncedJob::~DebouncedJob() {
  alive_->store(false);
  if (cancel_) cancel_->store(true);
  // Jobs not taken yet are dropped (their deliveries would be), outside the lock; the one in
  // flight reads its cancel flag.
  std::deque<std::function<void()>> dropped;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    dropped.swap(tasks_);
  }
  wake_.notify_one();
  if (worker_.joinable()) worker_.join();
}

void DebouncedJob::work() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
      if (stopping_) return;
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    task();
  }
}

void DebouncedJob::toGuiThread(std::function<void()> onGuiThread) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    outbox_.push_back(std::move(onGuiThread));
    if (drainPosted_) return;
    drainPosted_ = true;
  }
  // By name: the queued call is built inside Qt and holds nothing of ours to hand over.
  QMetaObject::invokeMethod(this, "drainOutbox", Qt::QueuedConnection);
}

void DebouncedJob::drainOutbox() {
  // One call runs the entries queued when it began, not those the worker adds meanwhile: they
  // get the next call, posted behind whatever else is queued, so a worker that posts faster
  // than the GUI thread runs its notes cannot keep the event loop from turning. An entry may
  // destroy this object (a delivery that closes its owner): then stop at once.
  const std::shared_ptr<std::atomic<bool>> alive = alive_;
  std::size_t queued = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    queued = outbox_.size();
  }
  for (std::size_t k = 0; k < queued && alive->load(); ++k) {
    std::function<void()> next;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      next = std::move(outbox_.front());  // only this function takes entries: still there
      outbox_.pop_front();
    }
    next();
  }
  if (!alive->load()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (outbox_.empty()) {
      drainPosted_ = false;
      return;
    }
  }
  QMetaObject::invokeMethod(this, "drainOutbox", Qt::QueuedConnection);
}

void DebouncedJob::request(JobWork work) {
  const bool wasBusy = isBusy();
  work_ = std::move(work);
  debounce_.start();
  if (!wasBusy) emit busyChanged(true);
}

DebouncedJob::Cancelled DebouncedJob::cancel() {
  const bool hadRequest = static_cast<bool>(work_) || debounce_.isActive();
  work_ = nullptr;
  debounce_.stop();
  // cancel_ is the newest started job's flag; an older job in flight was superseded already.
  const bool running = pending_ > 0 && cancel_ && !cancel_->exchange(true);
  if (!hadRequest && !running) return Cancelled::Nothing;
  ++cancelled_;
  if (!isBusy()) emit busyChanged(false);
  return running ? Cancelled::Running : Cancelled::Request;
}

void DebouncedJob::start() {
  if (!work_) return;
  if (pending_ == 0) {
    launch(false);
    return;
  }
  // A job is in flight (the newest started one): supersede it unless it superseded another
  // and has shown nothing yet; then the request waits for it (finish starts it).
  // A job the user cancelled ends soon and its result is of no use: supersede it anyway.
  const bool userCancelled = cancel_ && cancel_->load();
  if (newestSupersedes_ && partialGeneration_ != generation_ && !userCancelled) return;
  if (cancel_ && !cancel_->exchange(true)) ++superseded_;
  launch(!userCancelled);
}

void DebouncedJob::launch(bool supersedes) {
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  const int generation = ++generation_;
  newestSupersedes_ = supersedes;
  ++pending_;
  auto task = [this, work = std::move(work_), cancel = cancel_, alive = alive_, clock = jobClock(), generation] {
    JobContext context;
    context.generation = generation;
    context.control.cancel = cancel.get();
    // Progress only from jobs that last: a short job's bar would only flicker, and each
    // report costs the GUI thread a status-bar update.
    const auto startedAt = clock();
    context.control.progress = [this, alive, clock, generation, startedAt](long long wide, long long wideTotal) {
      if (clock() - startedAt < std::chrono::milliseconds(kProgressDelayMilliseconds)) return;
      const auto [done, total] = narrowProgress(wide, wideTotal);
      toGuiThread([this, alive, generation, done, total] {
        if (alive->load() && generation == generation_) emit progress(done, total);
      });
    };
    context.deliverPartial = [this, alive, generation](std::function<void()> deliver) {
      toGuiThread([this, alive, generation, deliver = std::move(deliver)] {
        if (!alive->load() || generation != generation_) return;
        partialGeneration_ = generation;
        if (deliver) deliver();
      });
    };
    context.post = [this, alive, generation](std::function<void()> onGuiThread) {
      toGuiThread([this, alive, generation, onGuiThread = std::move(onGuiThread)] {
        if (alive->load() && generation == generation_ && onGuiThread) onGuiThread();
      });
    };
    std::function<void()> deliver = work(context);
    toGuiThread([this, alive, generation, deliver = std::move(deliver)] {
      if (alive->load()) finish(generation, deliver);
    });
  };
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  wake_.notify_one();
  if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
  work_ = nullptr;
}

void DebouncedJob::finish(int generation, const std::function<void()>& deliver) {
  --pending_;
  // The newest job started is delivered even while a newer request waits (out its debounce,
  // or for this job): a drag then shows the result of a recent mouse position, not nothing.
  // Not a job the user cancelled, though: with a newer request waiting its "cancelled" would
  // be stale. (The newer request replaces it when its debounce timer fires; when the cancelled
  // job's end reached the event loop first, it used to be delivered.)
  const bool cancelledAndReplaced = generation == generation_ && cancel_ && cancel_->load() && work_;
  if (generation == generation_ && !cancelledAndReplaced) {
    ++delivered_;
    if (deliver) deliver();
  }
  // A request that waited for this job starts now.
  if (pending_ == 0 && work_ && !debounce_.isActive()) start();
  if (!isBusy()) emit busyChanged(false);
}

}  // namespace posturelab::gui
