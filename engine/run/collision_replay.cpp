// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"
#include "posturelab/run/collision_replay.hpp"

#include "posturelab/sim/arm_pose.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace posturelab {
namespace {

/// Rows between two looks at the cancel flag.
constexpr int kCancelCheckRows = 64;

/// a and b are the same double bit for bit (0.0 and −0.0 differ).
bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

}  // namespace

bool motionIgnoresObstacles(const SimulationRun& run) {
  const bool reachedEnd = run.outcome.status == RunStatus::Ok || run.outcome.status == RunStatus::Collision;
  return run.plant == PlantType::Rigid && run.controlSubsteps == 1 && reachedEnd &&
         run.trace.rows() == run.steps + 1;
}

std::optional<SimulationRun> replayCollisions(const SimulationRun& run, const Eigen::VectorXd& linkLengths,
                                              const Eigen::Vector2d& base, CollisionMonitor* monitor,
                                              const RunControl& control,
                                              const Eigen::Matrix2Xd* rowJoints) {
  SimulationRun out;
  // Everything but the trace, the contacts and the outcome is the same run's.
  out.controller = run.controller;
  out.plant = run.plant;
  out.integrator = run.integrator;
  out.dt = run.dt;
  out.controlSubsteps = run.controlSubsteps;
  out.steps = run.steps;
  out.spectralRadius = run.spectralRadius;
  out.stabilityLabel = run.stabilityLabel;
  out.pathStability = run.pathStability;
  out.stabilityNote = run.stabilityNote;
  out.pathStabilityNote = run.pathStabilityNote;
  out.simSeconds = run.simSeconds;
  out.simCpuSeconds = run.simCpuSeconds;

  const Trace& from = run.trace;
  const int n = from.links();
  const int rows = from.rows();
  // The copy shares the kept rows (copy on write, engine/sim/trace.hpp): only when a row's
  // contact columns come out different are the rows copied (once) and those columns rewritten.
  out.trace = from;
  const int collisionColumn = from.collisionColumn();
  const int forceColumn = from.contactForceColumn();
  const int linksColumn = from.contactLinksColumn();
  out.contacts.reserve(rows);
  ArmPose pose(n);
  const bool jointsKept = rowJoints != nullptr && rowJoints->cols() == static_cast<Eigen::Index>(rows) * (n + 1);
  std::vector<ContactPoint> rowContacts;
  rowContacts.reserve(static_cast<std::size_t>(n) * 4 + 8);
  const int qColumn = from.column(JointGroup::Q, 0);
  bool collided = false;
  double maxContactForce = 0.0;
  int contactRows = 0;
  RunOutcome& outcome = out.outcome;
  for (int k = 0; k < rows; ++k) {
    if (k % kCancelCheckRows == 0 && control.cancelled()) return std::nullopt;
    const double* row = from.row(k);
    rowContacts.clear();
    bool overlaps = false;
    const Eigen::Map<const Eigen::VectorXd> q(row + qColumn, n);
    if (monitor != nullptr) {
      if (jointsKept) {
        const auto joints = rowJoints->middleCols(static_cast<Eigen::Index>(k) * (n + 1), n + 1);
        overlaps = monitor->collidesAt(q, joints);
        if (overlaps) monitor->contactsAt(q, joints, rowContacts);
      } else {
        computeArmPose(linkLengths, q, base, pose);
        overlaps = monitor->collidesAt(q, pose.joints);
        if (overlaps) monitor->contactsAt(q, pose.joints, rowContacts);
      }
    }
    out.contacts.appendRow(rowContacts);
    // The row rule of simulate() on a plant without contact reports.
    const double collision = overlaps ? 1.0 : 0.0;
    const double force = overlaps ? totalNormalForce(rowContacts) : 0.0;
    const double links = overlaps ? static_cast<double>(std::max(1, linksInContact(rowContacts))) : 0.0;
    if (!sameBits(row[collisionColumn], collision) || !sameBits(row[forceColumn], force) ||
        !sameBits(row[linksColumn], links)) {
      double* own = out.trace.mutableRow(k);
      own[collisionColumn] = collision;
      own[forceColumn] = force;
      own[linksColumn] = links;
    }
    if (!overlaps) continue;
    maxContactForce = std::max(maxContactForce, force);
    ++contactRows;
    if (!collided) {
      collided = true;
      std::optional<Collision> overlap = monitor->firstCollision(q);
      if (!overlap) overlap = Collision{};  // collidesAt and firstCollision agree; never taken
      const double t = k * run.dt;
      outcome.step = k;
      outcome.time = t;
      outcome.message = "collision at step " + std::to_string(k) + " (t = " + formatNumber(t) + " s): link " +
                        std::to_string(overlap->link) + " touches " + overlap->obstacle;
      outcome.collision = std::move(overlap);
    }
  }
  outcome.status = collided ? RunStatus::Collision : RunStatus::Ok;
  // summarize(out.trace) without a second pass: every column but the contact ones is the
  // kept run's, so are its statistics; the contact ones as TraceSummaryAccumulator forms them.
  out.summary = run.summary;
  out.summary.maxContactForce = maxContactForce;
  out.summary.contactTime = rows > 1 ? (from.value(1, kColT) - from.value(0, kColT)) * contactRows : 0.0;
  control.report(out.steps, out.steps);
  return out;
}

Eigen::Matrix2Xd rowJointPositions(const Trace& trace, const Eigen::VectorXd& linkLengths, const Eigen::Vector2d& base) {
  const int n = trace.links();
  const int rows = trace.rows();
  Eigen::Matrix2Xd joints(2, static_cast<Eigen::Index>(rows) * (n + 1));
  ArmPose pose(n);
  const int qColumn = trace.column(JointGroup::Q, 0);
  for (int k = 0; k < rows; ++k) {
    computeArmPose(linkLengths, Eigen::Map<const Eigen::VectorXd>(trace.row(k) + qColumn, n), base, pose);
    joints.middleCols(static_cast<Eigen::Index>(k) * (n + 1), n + 1) = pose.joints;
  }
  return joints;
}

}  // namespace posturelab
