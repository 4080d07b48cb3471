// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab --measure-drag SCENE [--compare] [--seconds S]`: how fast the workbench's
/// edit → simulate → draw loop answers an obstacle drag, measured with real mouse events.
///
/// Once the scene's first simulation, obstacle map and stability map are done, the measurement
/// presses the left button on the first obstacle of the scene in the
/// workspace view, moves the mouse along a circle (one move every kMouseIntervalMilliseconds,
/// as a 125 Hz mouse sends them) for S seconds, releases it and waits for the last result.
/// A *frame* is one screen state that is newer than the one before: the simulation result
/// (every compared controller) and the obstacle map (at its coarsest level or finer) both
/// computed for a mouse position at or after the previous frame's, drawn with the workspace
/// view repainted. A frame *includes* move m when both were computed for move m or a later one;
/// the latency of move m is the time from sending it to the first frame that includes it.

#include <optional>
#include <string>
#include <variant>

#include "posturelab/core/result.hpp"

namespace posturelab::gui {

class MainWindow;

/// What to measure.
struct DragMeasureOptions {
  double seconds = 5.0;  ///< length of the drag [s], > 0
  bool compare = false;  ///< run all controllers (Compare controllers on)
};

/// Interval between two mouse moves of the drag [ms] (a 125 Hz mouse).
inline constexpr int kMouseIntervalMilliseconds = 8;
/// Radius of the circle the mouse follows [px].
inline constexpr double kDragCirclePixels = 24.0;
/// Angle the mouse advances along the circle per move [rad] (2π/0.05 is irrational, so no
/// position repeats and every result names its move unambiguously).
inline constexpr double kDragAnglePerMove = 0.05;

/// What one measurement gives.
struct DragMeasurement {
  std::string scene;   ///< the scene file as given
  bool compare = false;
  int moves = 0;       ///< mouse moves sent that changed the scene (past the drag threshold)
  int frames = 0;      ///< frames that reached the screen during the drag (see @file)
  /// Simulation results for a newer move that reached the screen, whether or not the map had
  /// caught up (what the older dragFrameRateWithCompare test counted).
  int simulationFrames = 0;
  double seconds = 0.0;  ///< wall time from the first move to the last frame [s]
  double fps = 0.0;      ///< frames / seconds
  /// The frames that reached the screen before the release, over the drag's wall time from the
  /// first move to the release [1/s]: what the user saw while dragging, whatever came after.
  int dragFrames = 0;
  double dragFps = 0.0;
  /// Median and 95th percentile of move → frame latency over the moves that reached a frame [ms].
  std::optional<double> medianLatencyMs;
  std::optional<double> p95LatencyMs;
  /// CPU time of the whole process (all threads) and of the GUI thread alone per frame over
  /// the drag [ms]: what a frame costs whatever else the machine runs (on 2 free cores,
  /// 60 frames/s needs ≤ 33 ms of the first and ≤ 16.7 ms of the second).
  std::optional<double> cpuMsPerFrame;
  std::optional<double> guiCpuMsPerFrame;
  /// Longest time the GUI thread's event loop answered nothing during the drag [ms]: the
  /// largest gap between two ticks of a kHeartbeatMilliseconds timer, less that interval.
  double maxStallMs = 0.0;
  /// The GUI thread's CPU time over that same largest gap between two heartbeat ticks, and the
  /// largest over any gap [ms]: the work of the longest slice whatever else the machine runs
  /// (on a busy machine a stall can be mostly waiting for a core).
  double stallGuiCpuMs = 0.0;
  double maxSliceGuiCpuMs = 0.0;
};

/// Interval of the heartbeat timer that measures the event loop's stalls [ms].
inline constexpr int kHeartbeatMilliseconds = 2;

/// Runs the drag on `window` (shown, with its scene loaded and idle) and fills `out`. Fails
/// with one line when the scene has no obstacle, the obstacle is outside the workspace view,
/// or the press does not start an obstacle drag.
Result<std::monostate> measureDrag(MainWindow& window, const DragMeasureOptions& options,
                                   DragMeasurement& out);

/// The measurement as one JSON object: {"scene", "compare", "frames", "seconds", "fps",
/// "median_latency_ms", "p95_latency_ms"} (latencies null when no frame arrived), plus "moves",
/// "simulation_frames", "drag_frames", "drag_fps", "cpu_ms_per_frame", "gui_cpu_ms_per_frame", "max_stall_ms",
/// "stall_gui_cpu_ms" and "max_slice_gui_cpu_ms".
std::string toJson(const DragMeasurement& measurement);

}  // namespace posturelab::gui
