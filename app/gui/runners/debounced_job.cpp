// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/debounced_job.hpp"

#include <utility>

namespace posturelab::gui {

DebouncedJob::DebouncedJob(int debounceMilliseconds, QObject* parent) : QObject(parent) {
  pool_.setMaxThreadCount(1);
  debounce_.setSingleShot(true);
  debounce_.setInterval(debounceMilliseconds);
  connect(&debounce_, &QTimer::timeout, this, &DebouncedJob::start);
}

DebouncedJob::~DebouncedJob() {
  alive_->store(false);
  if (cancel_) cancel_->store(true);
  pool_.waitForDone();
}

void DebouncedJob::request(JobWork work) {
  const bool wasBusy = isBusy();
  work_ = std::move(work);
  debounce_.start();
  if (!wasBusy) emit busyChanged(true);
}

void DebouncedJob::start() {
  if (!work_) return;
  if (cancel_) cancel_->store(true);
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  const int generation = ++generation_;
  ++pending_;
  pool_.start([this, work = std::move(work_), cancel = cancel_, alive = alive_, generation] {
    JobContext context;
    context.generation = generation;
    context.cancel = cancel.get();
    context.progress = [this, alive, generation](int done, int total) {
      QMetaObject::invokeMethod(
          this,
          [this, alive, generation, done, total] {
            if (alive->load() && generation == generation_) emit progress(done, total);
          },
          Qt::QueuedConnection);
    };
    std::function<void()> deliver = work(context);
    QMetaObject::invokeMethod(
        this,
        [this, alive, generation, deliver = std::move(deliver)] {
          if (alive->load()) finish(generation, deliver);
        },
        Qt::QueuedConnection);
  });
  work_ = nullptr;
}

void DebouncedJob::finish(int generation, const std::function<void()>& deliver) {
  --pending_;
  // The newest job started is delivered even while a newer request waits out its debounce:
  // a drag then shows the result of the previous mouse position instead of nothing.
  if (generation == generation_) {
    ++delivered_;
    if (deliver) deliver();
  }
  if (!isBusy()) emit busyChanged(false);
}

}  // namespace posturelab::gui
