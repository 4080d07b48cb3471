// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one job class the workbench's background runners share (simulation, obstacle map):
/// requests are debounced (a drag sends one per mouse move), each started job gets a new
/// generation number and its own cancel flag, starting a job cancels the one in flight, and
/// only the newest started job's progress and result reach the GUI thread. One worker thread:
/// a superseded job stops at its next cancel check, so the queue stays short.

#include <atomic>
#include <functional>
#include <memory>

#include <QObject>
#include <QThreadPool>
#include <QTimer>

namespace posturelab::gui {

/// What a job's work sees on the worker thread.
struct JobContext {
  int generation = 0;                        ///< the job's generation (increasing from 1)
  const std::atomic<bool>* cancel = nullptr; ///< set when a newer job starts or on destruction
  /// Reports progress (done of total); thread-safe. Dropped unless the job is still the newest.
  std::function<void(int done, int total)> progress;
};

/// Runs on the worker thread and returns what to do with its result on the GUI thread (called
/// only when the job is still the newest started; may be empty).
using JobWork = std::function<std::function<void()>(const JobContext& context)>;

/// Debounced, cancellable, off-thread job with supersede-by-generation.
class DebouncedJob : public QObject {
  Q_OBJECT
 public:
  /// @param debounceMilliseconds delay between the last request and the start of its job.
  explicit DebouncedJob(int debounceMilliseconds, QObject* parent = nullptr);
  /// Cancels the job in flight and waits for the worker (no delivery happens afterwards).
  ~DebouncedJob() override;

  /// Replaces the pending work with `work` and restarts the debounce.
  void request(JobWork work);
  /// True from a request until the last started job has been delivered (or dropped).
  bool isBusy() const { return pending_ > 0 || debounce_.isActive(); }
  /// Generation of the newest started job (0 before the first).
  int generation() const { return generation_; }
  /// Jobs started so far whose result was delivered, i.e. not superseded.
  int delivered() const { return delivered_; }

 signals:
  /// Progress of the newest job (done of total). On the GUI thread.
  void progress(int done, int total);
  /// isBusy() changed.
  void busyChanged(bool busy);

 private:
  void start();
  void finish(int generation, const std::function<void()>& deliver);

  QThreadPool pool_;
  QTimer debounce_;
  JobWork work_;
  int generation_ = 0;
  int pending_ = 0;
  int delivered_ = 0;
  std::shared_ptr<std::atomic<bool>> cancel_;
  /// Cleared by the destructor so that queued deliveries of a dying job do nothing.
  std::shared_ptr<std::atomic<bool>> alive_ = std::make_shared<std::atomic<bool>>(true);
};

}  // namespace posturelab::gui
