// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The record of one simulation run, one row per control step, with exactly the columns of the
/// trace CSV (docs/design.md section 4):
///   t, z, zdot, zddot, a1_des, a2_des, alpha0_des, a1, a2, alpha0, posture_error,
///   tip_x_des, tip_y_des, tip_x, tip_y, tip_error,
///   q_des_1…n, qdot_des_1…n, qddot_des_1…n, q_1…n, qdot_1…n, tau_ff_1…n, tau_1…n, collision,
///   contact_force, contact_links.
///
/// Row k (k = 0 … N, N = number of control steps) is time t = k·dt: the desired and the actual
/// state at t and the torque the controller computes at t, which is held over [t, t + dt).
/// The last row (k = N, t = N·dt = T) is the final state; its torque is what the controller
/// would apply next and is not applied. A complete run therefore has N + 1 rows.
/// (a1, a2, alpha0) = Jλ⁺·q; posture_error = ‖η(z_d) − Jλ⁺·q‖ [rad];
/// tip_error = ‖tip(q_d) − tip(q)‖ [m]; tau_ff is 0 for controllers without feedforward.
/// collision is 1 when the arm touches an obstacle in that row (engine/plant/contact.hpp: on the
/// Box2D plant a contact its solver held during the control step that ended at t, on the rigid
/// plant an overlap at t); contact_force is the total normal force of the obstacles on the arm
/// [N] (0 for an overlap on the rigid plant, which has no contact forces) and contact_links the
/// number of links in contact. The last two were added after `collision`, so every earlier
/// column keeps its index.
/// Every value in a trace is finite: the simulation stops before writing a non-finite state.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "posturelab/core/large_block_allocator.hpp"
#include "posturelab/plant/collision_monitor.hpp"

namespace posturelab {

/// Indices of the leading columns.
enum TraceColumn : int {
  kColT = 0, kColZ, kColZdot, kColZddot,
  kColA1Des, kColA2Des, kColAlpha0Des, kColA1, kColA2, kColAlpha0, kColPostureError,
  kColTipXDes, kColTipYDes, kColTipX, kColTipY, kColTipError,
  kTraceFixedColumns  ///< number of leading columns (16)
};

/// The per-joint column groups, in file order.
enum class JointGroup : int { QDes = 0, QdotDes, QddotDes, Q, Qdot, TauFf, Tau };
inline constexpr int kJointGroups = 7;
/// Columns after the joint groups: collision, contact_force, contact_links.
inline constexpr int kTraceContactColumns = 3;

/// A table of rows × columns doubles, preallocated for a capacity of rows.
/// Copies share their rows until one of them writes (copy on write): a run replayed against
/// new obstacles (engine/run/collision_replay.hpp) costs no copy of its trace when its contact
/// columns come out the same.
class Trace {
 public:
  Trace() = default;
  /// Empty trace for an n-link arm with room for `capacity` rows (allocated now); with
  /// `saturationColumn` (a scene with arm.torque_limit) one more column, `saturated`, last.
  Trace(int links, int capacity, bool saturationColumn = false);

  int links() const { return links_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  int capacity() const { return capacity_; }
  /// Column of joint i (0-based) in group g.
  int column(JointGroup group, int joint) const {
    return kTraceFixedColumns + static_cast<int>(group) * links_ + joint;
  }
  /// The collision column (0 or 1), after the joint groups.
  int collisionColumn() const { return kTraceFixedColumns + kJointGroups * links_; }
  /// Total normal contact force on the arm [N].
  int contactForceColumn() const { return collisionColumn() + 1; }
  /// Number of links in contact.
  int contactLinksColumn() const { return collisionColumn() + 2; }
  /// Whether the trace has the `saturated` column (scenes with arm.torque_limit only).
  bool hasSaturationColumn() const { return saturation_; }
  /// Number of joints whose applied torque is at its limit (clamped) in that row; the last
  /// column, after contact_links; only when hasSaturationColumn().
  int saturatedColumn() const { return collisionColumn() + kTraceContactColumns; }
  /// Column names exactly as in the CSV header.
  std::vector<std::string> header() const;

  double value(int row, int column) const { return base()[index(row, column)]; }
  /// The values of one row, columns() of them.
  const double* row(int k) const { return base() + index(k, 0); }
  /// One column as a vector of rows() values.
  std::vector<double> columnValues(int column) const;

  /// Opens the next row (zeroed) and returns it for writing; precondition rows() < capacity().
  double* appendRow();
  /// Opens the next row without zeroing it: the caller writes every one of its columns()
  /// values (the simulation's row loop); precondition rows() < capacity().
  double* appendRowUnset();
  /// Row k (k < rows()) for rewriting in place; the rows are copied first if another Trace
  /// shares them.
  double* mutableRow(int k);
  /// Drops the last row (used when a row turns out to be invalid before it is complete).
  void dropLastRow() { if (rows_ > 0) --rows_; }
  /// Forgets every row (the capacity stays): a streamed run reuses one block of rows.
  void clearRows() { rows_ = 0; }

 private:
  std::size_t index(int row, int column) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(column);
  }
  int links_ = 0;
  int columns_ = 0;
  int rows_ = 0;
  int capacity_ = 0;
  bool saturation_ = false;
  const double* base() const { return data_ ? data_->data() : nullptr; }
  /// Makes data_ this trace's own (a copy when it is shared).
  void unshare();
  /// Row-major values in huge pages when large (a copy of a long run's rows costs the copy,
  /// not one page fault per 4 KiB), shared between copies until one writes.
  using Values = std::vector<double, LargeBlockAllocator<double>>;
  std::shared_ptr<Values> data_ = std::make_shared<Values>();
};

/// How a run ended.
enum class RunStatus {
  Ok,         ///< reached t = T
  Diverged,   ///< stopped at a non-finite or runaway state
  Collision,  ///< the arm touched an obstacle (stops the run only when asked to)
  Cancelled,  ///< stopped by the caller's cancellation flag
};
/// "ok", "diverged", "collision", "cancelled".
std::string_view toString(RunStatus status);

/// Status with where and why.
struct RunOutcome {
  RunStatus status = RunStatus::Ok;
  int step = -1;        ///< control step k where it happened (−1 when ok)
  double time = 0.0;    ///< t = k·dt [s]
  int joint = 0;        ///< 1-based joint that ran away (diverged), 0 otherwise
  std::optional<Collision> collision;  ///< the first contact (status collision)
  std::string message;  ///< one line: what happened, where
  std::string hint;     ///< one line: what to try (diverged), may be empty
};

/// Statistics over every row of a trace.
struct TraceSummary {
  double maxPostureError = 0.0;  ///< max posture_error [rad]
  double rmsPostureError = 0.0;  ///< √(mean posture_error²) [rad]
  double maxTipError = 0.0;      ///< max tip_error [m]
  double rmsTipError = 0.0;      ///< √(mean tip_error²) [m]
  double maxAbsTorque = 0.0;     ///< max |tau_i| over rows and joints [N·m]
  double maxContactForce = 0.0;  ///< max contact_force over rows [N]
  /// Time in contact [s]: dt (t of row 1 − t of row 0) × the number of rows with collision = 1.
  double contactTime = 0.0;
};

/// Summary of a trace (all zero for an empty trace).
TraceSummary summarize(const Trace& trace);

/// The same statistics gathered row by row, for rows that are not all kept (a streamed run):
/// add every row in order, then summary(). The result is summarize()'s bit for bit (the same
/// sums in the same order).
class TraceSummaryAccumulator {
 public:
  /// Adds row `row` of `trace` (the row's time is remembered for the contact time's dt).
  void add(const Trace& trace, int row);
  /// The statistics of the rows added so far.
  TraceSummary summary() const;

 private:
  TraceSummary summary_;
  double postureSquares_ = 0.0;
  double tipSquares_ = 0.0;
  int rows_ = 0;
  int contactRows_ = 0;
  double firstTime_ = 0.0;
  double secondTime_ = 0.0;
};

/// Where a streamed run's rows go (SimulationOptions::traceSink): blocks of consecutive rows,
/// in order, each exactly once. E.g. engine/io/trace_csv.hpp's TraceCsvWriter.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  /// Rows 0 … block.rows() − 1 of `block` are rows firstRow … of the run (block.header() names
  /// the columns). Called from the simulating thread.
  virtual void write(const Trace& block, int firstRow) = 0;
};

}  // namespace posturelab
