// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one job class the workbench's background runners share (simulation, obstacle map):
/// requests are debounced (requests within one pass of the event loop, e.g. a burst of mouse
/// moves, coalesce into one job), each started job gets a new generation number and its own
/// cancel flag, and only the newest started job's progress and results reach the GUI thread.
/// One worker thread.
///
/// Superseding: a newer request cancels the job in flight at once (it stops at its next
/// cancel check, its result is dropped) and starts in its place — except when the job in
/// flight itself superseded another and has delivered nothing yet: then it runs to the end
/// and only the newest request waits for it (older waiting ones are dropped). So a stream of
/// edits faster than one job (a drag on a big arm) still gets a new frame every job plus one
/// edit interval instead of none, and each frame wastes at most one edit interval of work.
/// A job that has delivered a partial result (JobContext::deliverPartial, e.g. a coarse map
/// before the fine one) is always superseded at once.
///
/// Cancelling (cancel(), the user's Cancel): the request not started yet is dropped and the
/// job in flight sees its cancel flag set. That job is still delivered when it ends (unless a
/// newer request supersedes it first, which it then does at once): its work sees the flag and
/// returns a delivery that says "cancelled" instead of a result.
///
/// Threads: the GUI thread hands a started job to the worker through mutex_ (tasks_), and
/// the worker hands progress, partial results and the result back the same way (outbox_),
/// waking the GUI thread with a queued call of drainOutbox() that carries no data. So every
/// hand-over is ordered by a std::mutex in this file (a happens-before that ThreadSanitizer
/// sees), not by the mutexes inside Qt's thread pool or event queue, which are futexes in a
/// library built without -fsanitize=thread (docs/reliability.md).

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "posturelab/core/run_control.hpp"

#include <QObject>
#include <QTimer>

namespace posturelab::gui {

/// What a job's work sees on the worker thread.
struct JobContext {
  int generation = 0;                        ///< the job's generation (increasing from 1)
  /// What the work hands the engine as it is. Cancel: set when a newer job supersedes it, when
  /// DebouncedJob::cancel() is called, or on destruction. Progress (done of total): thread-safe;
  /// dropped unless the job is still the newest and has run for
  /// DebouncedJob::kProgressDelayMilliseconds.
  RunControl control;
  /// Runs `deliver` on the GUI thread soon, if the job is then still the newest started: an
  /// intermediate result. Thread-safe.
  std::function<void(std::function<void()> deliver)> deliverPartial;
  /// Runs `onGuiThread` on the GUI thread soon, if the job is then still the newest started:
  /// a note for the GUI (an export's frame count) that, unlike deliverPartial, is not a partial
  /// result (the job is still superseded as if it had shown nothing). Thread-safe.
  std::function<void(std::function<void()> onGuiThread)> post;
};

/// Runs on the worker thread and returns what to do with its result on the GUI thread (called
/// only when the job is still the newest started; may be empty).
using JobWork = std::function<std::function<void()>(const JobContext& context)>;

/// Debounced, cancellable, off-thread job with supersede-by-generation.
class DebouncedJob : public QObject {
  Q_OBJECT
 public:
  /// A job's progress reports reach the GUI only once it has run this long [ms].
  static constexpr int kProgressDelayMilliseconds = 100;

  /// @param debounceMilliseconds delay between the last request and the start of its job
  /// (0: the next pass of the event loop).
  explicit DebouncedJob(int debounceMilliseconds, QObject* parent = nullptr);
  /// Cancels the job in flight and waits for the worker (no delivery happens afterwards).
  ~DebouncedJob() override;

  /// What cancel() found to cancel.
  enum class Cancelled {
    Nothing,  ///< idle: no request waited and no job was in flight
    Request,  ///< only a request not started yet (dropped; nothing will be delivered)
    Running,  ///< the job in flight (its delivery, when it ends, reports the cancellation)
  };

  /// Replaces the pending work with `work` and restarts the debounce.
  void request(JobWork work);
  /// Drops the request not started yet and cancels the job in flight (see the file comment).
  Cancelled cancel();
  /// True from a request until the last started job has been delivered (or dropped) and no
  /// request waits.
  bool isBusy() const { return pending_ > 0 || debounce_.isActive() || static_cast<bool>(work_); }
  /// Generation of the newest started job (0 before the first).
  int generation() const { return generation_; }
  /// Jobs started so far whose result was delivered, i.e. not superseded.
  int delivered() const { return delivered_; }
  /// Jobs cancelled by a newer request so far.
  int superseded() const { return superseded_; }
  /// cancel() calls so far that found something to cancel.
  int cancelled() const { return cancelled_; }

 signals:
  /// Progress of the newest job (done of total). On the GUI thread.
  void progress(int done, int total);
  /// isBusy() changed.
  void busyChanged(bool busy);

 private:
  void start();
  void launch(bool supersedes);
  void finish(int generation, const std::function<void()>& deliver);
  /// The worker thread: runs the started jobs of tasks_ in order until stopping_.
  void work();
  /// Queues `onGuiThread` in outbox_ for the GUI thread (any thread); the first entry of an
  /// empty outbox posts one queued drainOutbox().
  void toGuiThread(std::function<void()> onGuiThread);
  /// On the GUI thread: runs, in order and one at a time, the entries outbox_ held when it was
  /// called, then queues itself again if more came.
  Q_INVOKABLE void drainOutbox();

  std::mutex mutex_;  ///< orders every hand-over between the threads (the file comment)
  std::condition_variable wake_;                ///< tasks_ or stopping_ changed; with mutex_
  std::deque<std::function<void()>> tasks_;     ///< started jobs the worker has not taken; mutex_
  std::deque<std::function<void()>> outbox_;    ///< for the GUI thread, in order; mutex_
  bool drainPosted_ = false;                    ///< a drainOutbox() call is queued; mutex_
  bool stopping_ = false;                       ///< the destructor asks the worker to end; mutex_
  std::thread worker_;                          ///< started with the first job
  QTimer debounce_;
  JobWork work_;               ///< the newest request not started yet
  int generation_ = 0;
  int pending_ = 0;            ///< started jobs not finished (the cancelled ones included)
  int delivered_ = 0;
  int superseded_ = 0;
  int cancelled_ = 0;
  bool newestSupersedes_ = false;  ///< the newest started job cancelled another to start
  int partialGeneration_ = 0;      ///< the newest generation that delivered a partial result
  std::shared_ptr<std::atomic<bool>> cancel_;
  /// Cleared by the destructor so that queued deliveries of a dying job do nothing.
  std::shared_ptr<std::atomic<bool>> alive_ = std::make_shared<std::atomic<bool>>(true);
};

}  // namespace posturelab::gui
