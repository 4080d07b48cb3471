// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/drag_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTimer>

#include "app/gui/main_window.hpp"
#include "app/gui/stability_dock.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {
namespace {

/// How long to wait for the loop to settle before and after the drag [ms] (a hang guard).
constexpr int kSettleMilliseconds = 120000;

/// Where a pointer grabs the obstacle: the circle's or box's centre, a polygon's vertex mean [m].
Eigen::Vector2d grabPoint(const Obstacle& obstacle) {
  if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape)) return circle->center;
  if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) return box->center;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const auto& points = std::get<PolygonObstacle>(obstacle.shape).points;
  for (const auto& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector2d(sum / static_cast<double>(points.size()));
}

void sendMouse(QWidget* widget, QEvent::Type type, const QPointF& pixel, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, pixel, widget->mapToGlobal(pixel), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

/// CPU time of `clock` (CLOCK_PROCESS_CPUTIME_ID or CLOCK_THREAD_CPUTIME_ID) [s].
double cpuSeconds(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// Value at fraction p ∈ [0, 1] of sorted values (nearest rank).
double percentile(const std::vector<double>& sorted, double p) {
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

/// Follows which mouse move each result answers, and when the screen first shows each move.
class FrameWatch {
 public:
  /// Registers move m (0-based) that put the obstacle's grab point at `position` at `sentNs`.
  void moveSent(const Eigen::Vector2d& position, qint64 sentNs) {
    moveOf_[{position.x(), position.y()}] = static_cast<int>(sent_.size());
    sent_.push_back(sentNs);
    shownNs_.push_back(-1);
  }
  /// The move a scene answers (−1: the position before the drag, or unknown).
  int moveOf(const Scene& scene, int obstacle) const {
    if (obstacle >= static_cast<int>(scene.obstacles.size())) return -1;
    const Eigen::Vector2d p = grabPoint(scene.obstacles[static_cast<std::size_t>(obstacle)]);
    const auto it = moveOf_.find({p.x(), p.y()});
    return it == moveOf_.end() ? -1 : it->second;
  }
  void simulationShown(int move) {
    if (move > simulationMove_) ++simulationFrames_;
    simulationMove_ = std::max(simulationMove_, move);
  }
  int simulationFrames() const { return simulationFrames_; }
  void mapShown(int move) { mapMove_ = std::max(mapMove_, move); }
  /// The newest move both the simulation and the map on display include.
  int included() const { return std::min(simulationMove_, mapMove_); }
  /// A new frame including moves up to included() reached the screen at `nowNs`.
  void frameShown(qint64 nowNs) {
    for (int m = included(); m > lastFrameMove_; --m)
      if (shownNs_[static_cast<std::size_t>(m)] < 0) shownNs_[static_cast<std::size_t>(m)] = nowNs;
    lastFrameMove_ = included();
    ++frames_;
    lastFrameNs_ = nowNs;
  }
  int lastFrameMove() const { return lastFrameMove_; }
  int frames() const { return frames_; }
  qint64 lastFrameNs() const { return lastFrameNs_; }
  int moves() const { return static_cast<int>(sent_.size()); }
  /// Latencies [ms] of the moves that reached a frame.
  std::vector<double> latencies() const {
    std::vector<double> ms;
    for (std::size_t m = 0; m < sent_.size(); ++m)
      // Whole nanoseconds over 1e6 (one correctly rounded division): 8509999 ns prints as
      // 8.509999, where multiplying by 1e-6 gave 8.509998999999999.
      if (shownNs_[m] >= 0) ms.push_back(static_cast<double>(shownNs_[m] - sent_[m]) / 1e6);
    std::sort(ms.begin(), ms.end());
    return ms;
  }

 private:
  std::map<std::pair<double, double>, int> moveOf_;
  std::vector<qint64> sent_;
  std::vector<qint64> shownNs_;
  int simulationMove_ = -1;
  int simulationFrames_ = 0;
  int mapMove_ = -1;
  int lastFrameMove_ = -1;
  int frames_ = 0;
  qint64 lastFrameNs_ = 0;
};

}  // namespace

Result<std::monostate> measureDrag(MainWindow& window, const DragMeasureOptions& options,
                                   DragMeasurement& out) {
  if (!(options.seconds > 0.0) || !std::isfinite(options.seconds))
    return fail("--seconds: must be a positive number of seconds");
  window.setCompare(options.compare);
  if (!window.waitUntilIdle(kSettleMilliseconds)) return fail("the scene's first simulation did not finish");
  // The Stability dock's first map is no part of the drag loop (an obstacle drag keeps it):
  // let it finish so that it does not take the cores from the drag.
  if (const auto* stability = window.findChild<StabilityDock*>()) {
    QElapsedTimer settling;
    settling.start();
    while (stability->isComputing() && settling.elapsed() < kSettleMilliseconds)
      QApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  const Scene start = window.document()->scene();
  if (start.obstacles.empty()) return fail("the scene has no obstacle to drag");
  constexpr int kObstacle = 0;
  widgets::WorkspaceView* view = window.workspaceView();
  const Eigen::Vector2d grab = grabPoint(start.obstacles[kObstacle]);
  const QPointF pressAt = view->mapFromWorld(QPointF(grab.x(), grab.y()));
  if (!view->rect().contains(pressAt.toPoint()))
    return fail("the first obstacle is outside the workspace view");

  FrameWatch watch;
  QElapsedTimer clock;
  bool dragging = false;
  const auto onResult = [&] {
    if (!dragging || watch.included() <= watch.lastFrameMove()) return;
    // The presenters have updated the views (they were connected first): draw it now.
    view->repaint();
    window.postureSpaceView()->repaint();
    watch.frameShown(clock.nsecsElapsed());
  };
  QObject context;
  QObject::connect(window.simulationRunner(), &SimulationRunner::finished, &context,
                   [&](std::shared_ptr<const SimulationResult> result) {
                     if (std::getenv("PL_DBG")) std::fprintf(stderr, "DBG sim %.3f move %d of %d frames %d\n", clock.nsecsElapsed()/1e9, watch.moveOf(result->scene, kObstacle), watch.moves(), watch.frames());
                     watch.simulationShown(watch.moveOf(result->scene, kObstacle));
                     onResult();
                   });
  QObject::connect(window.obstacleMapRunner(), &ObstacleMapRunner::finished, &context,
                   [&](const PostureSlice& sl) {
                     if (std::getenv("PL_DBG")) std::fprintf(stderr, "DBG map %.3f n %d move %d of %d frames %d\n", clock.nsecsElapsed()/1e9, sl.spec.a1Count, watch.moveOf(window.obstacleMapRunner()->lastScene(), kObstacle), watch.moves(), watch.frames());
                     watch.mapShown(watch.moveOf(window.obstacleMapRunner()->lastScene(), kObstacle));
                     onResult();
                   });

  sendMouse(view, QEvent::MouseMove, pressAt, Qt::NoButton, Qt::NoButton);
  sendMouse(view, QEvent::MouseButtonPress, pressAt, Qt::LeftButton, Qt::LeftButton);
  QApplication::processEvents();
  dragging = true;
  const double processStart = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
  const double guiStart = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  clock.start();
  const qint64 endNs = static_cast<qint64>(options.seconds * 1e9);
  QTimer mouse;
  mouse.setTimerType(Qt::PreciseTimer);
  mouse.setInterval(kMouseIntervalMilliseconds);
  QPointF at = pressAt;
  bool moved = true;
  Eigen::Vector2d last = grab;
  int mouseMoves = 0;
  QObject::connect(&mouse, &QTimer::timeout, &context, [&] {
    if (clock.nsecsElapsed() >= endNs) {
      mouse.stop();
      return;
    }
    // Along a circle through the press point: p(θ) = press + r·(cos θ − 1, sin θ).
    const double theta = kDragAnglePerMove * ++mouseMoves;
    at = pressAt + QPointF(kDragCirclePixels * (std::cos(theta) - 1.0), kDragCirclePixels * std::sin(theta));
    const qint64 sent = clock.nsecsElapsed();
    sendMouse(view, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    const Scene& now = window.document()->scene();
    if (static_cast<int>(now.obstacles.size()) <= kObstacle) {
      moved = false;
      mouse.stop();
      return;
    }
    // A move that does not change the scene (inside the drag threshold) asks for no frame.
    const Eigen::Vector2d position = grabPoint(now.obstacles[kObstacle]);
    if (position != last) watch.moveSent(position, sent);
    last = position;
  });
  // The loop's stalls: a timer that should tick every kHeartbeatMilliseconds; a longer gap
  // between two ticks is time the loop spent on one slice of work (or waiting for the system).
  QTimer heartbeat;
  heartbeat.setTimerType(Qt::PreciseTimer);
  heartbeat.setInterval(kHeartbeatMilliseconds);
  qint64 lastBeatNs = 0;
  qint64 longestGapNs = 0;
  double lastBeatCpu = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  double longestGapCpu = 0.0;
  double largestSliceCpu = 0.0;
  QObject::connect(&heartbeat, &QTimer::timeout, &context, [&] {
    const qint64 now = clock.nsecsElapsed();
    const double cpu = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
    if (now - lastBeatNs > longestGapNs) {
      longestGapNs = now - lastBeatNs;
      longestGapCpu = cpu - lastBeatCpu;
    }
    largestSliceCpu = std::max(largestSliceCpu, cpu - lastBeatCpu);
    lastBeatNs = now;
    lastBeatCpu = cpu;
  });
  heartbeat.start();
  mouse.start();
  while (mouse.isActive()) QApplication::processEvents(QEventLoop::WaitForMoreEvents);
  const int dragFrames = watch.frames();
  const qint64 releaseNs = clock.nsecsElapsed();
  sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  if (std::getenv("PL_DBG")) std::fprintf(stderr, "DBG release %.3f\n", clock.nsecsElapsed()/1e9);
  // The frames still in flight for the last moves count: wait for them.
  window.waitUntilIdle(kSettleMilliseconds);
  heartbeat.stop();
  dragging = false;
  const double processCpu = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - processStart;
  const double guiCpu = cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - guiStart;
  if (!moved || watch.moves() == 0) return fail("pressing on the first obstacle did not start a drag");

  out.compare = options.compare;
  out.moves = watch.moves();  // the moves that changed the scene
  out.frames = watch.frames();
  out.simulationFrames = watch.simulationFrames();
  // Whole nanoseconds over 1e9, as the latencies: prints as few digits as the clock has.
  out.seconds = static_cast<double>(watch.frames() > 0 ? watch.lastFrameNs() : clock.nsecsElapsed()) / 1e9;
  out.fps = out.seconds > 0.0 ? out.frames / out.seconds : 0.0;
  out.dragFrames = dragFrames;
  out.dragFps = releaseNs > 0 ? dragFrames / (static_cast<double>(releaseNs) / 1e9) : 0.0;
  if (out.frames > 0) {
    out.cpuMsPerFrame = 1e3 * processCpu / out.frames;
    out.guiCpuMsPerFrame = 1e3 * guiCpu / out.frames;
  }
  out.maxStallMs = std::max(0.0, static_cast<double>(longestGapNs) / 1e6 - kHeartbeatMilliseconds);
  out.stallGuiCpuMs = 1e3 * longestGapCpu;
  out.maxSliceGuiCpuMs = 1e3 * largestSliceCpu;
  const std::vector<double> latencies = watch.latencies();
  if (!latencies.empty()) {
    out.medianLatencyMs = percentile(latencies, 0.5);
    out.p95LatencyMs = percentile(latencies, 0.95);
  }
  return std::monostate{};
}

std::string toJson(const DragMeasurement& m) {
  nlohmann::ordered_json json;
  json["scene"] = m.scene;
  json["compare"] = m.compare;
  json["frames"] = m.frames;
  json["seconds"] = m.seconds;
  json["fps"] = m.fps;
  json["median_latency_ms"] = m.medianLatencyMs ? nlohmann::ordered_json(*m.medianLatencyMs) : nullptr;
  json["p95_latency_ms"] = m.p95LatencyMs ? nlohmann::ordered_json(*m.p95LatencyMs) : nullptr;
  json["moves"] = m.moves;
  json["simulation_frames"] = m.simulationFrames;
  json["drag_frames"] = m.dragFrames;
  json["drag_fps"] = m.dragFps;
  json["cpu_ms_per_frame"] = m.cpuMsPerFrame ? nlohmann::ordered_json(*m.cpuMsPerFrame) : nullptr;
  json["gui_cpu_ms_per_frame"] = m.guiCpuMsPerFrame ? nlohmann::ordered_json(*m.guiCpuMsPerFrame) : nullptr;
  json["max_stall_ms"] = m.maxStallMs;
  json["stall_gui_cpu_ms"] = m.stallGuiCpuMs;
  json["max_slice_gui_cpu_ms"] = m.maxSliceGuiCpuMs;
  return json.dump();
}

}  // namespace posturelab::gui
