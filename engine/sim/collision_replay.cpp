// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/collision_replay.hpp"

#include "engine/sim/arm_pose.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace posturelab {
namespace {

/// Rows between two looks at the cancel flag.
constexpr int kCancelCheckRows = 64;

/// As simulation.cpp formats a time in its messages (6 significant digits).
std::string number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

}  // namespace

bool motionIgnoresObstacles(const SimulationRun& run) {
  const bool reachedEnd = run.outcome.status == RunStatus::Ok || run.outcome.status == RunStatus::Collision;
  return run.plant == PlantType::Rigid && run.controlSubsteps == 1 && reachedEnd &&
         run.trace.rows() == run.steps + 1;
}

std::optional<SimulationRun> replayCollisions(const SimulationRun& run, const Eigen::VectorXd& linkLengths,
                                              const Eigen::Vector2d& base, CollisionMonitor* monitor,
                                              const std::atomic<bool>* cancel,
                                              const std::function<void(int, int)>& progress) {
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
  // The copy keeps every value; the rows are then reopened in place (appendRowUnset leaves
  // what is there) and only their contact columns rewritten — no second pass over the data.
  out.trace = from;
  out.trace.clearRows();
  out.contacts.reserve(rows);
  Eigen::VectorXd q(n);
  ArmPose pose(n);
  std::vector<ContactPoint> rowContacts;
  rowContacts.reserve(static_cast<std::size_t>(n) * 4 + 8);
  const int qColumn = from.column(JointGroup::Q, 0);
  bool collided = false;
  double maxContactForce = 0.0;
  int contactRows = 0;
  RunOutcome& outcome = out.outcome;
  for (int k = 0; k < rows; ++k) {
    if (cancel != nullptr && k % kCancelCheckRows == 0 && cancel->load(std::memory_order_relaxed)) return std::nullopt;
    double* row = out.trace.appendRowUnset();
    row[out.trace.collisionColumn()] = 0.0;
    row[out.trace.contactForceColumn()] = 0.0;
    row[out.trace.contactLinksColumn()] = 0.0;
    rowContacts.clear();
    bool overlaps = false;
    if (monitor != nullptr) {
      q = Eigen::Map<const Eigen::VectorXd>(row + qColumn, n);
      computeArmPose(linkLengths, q, base, pose);
      overlaps = monitor->collidesAt(q, pose.joints);
      if (overlaps) monitor->contactsAt(q, pose.joints, rowContacts);
    }
    out.contacts.appendRow(rowContacts);
    if (!overlaps) continue;
    // The row rule of simulate() on a plant without contact reports.
    row[out.trace.collisionColumn()] = 1.0;
    row[out.trace.contactForceColumn()] = totalNormalForce(rowContacts);
    row[out.trace.contactLinksColumn()] = std::max(1, linksInContact(rowContacts));
    maxContactForce = std::max(maxContactForce, row[out.trace.contactForceColumn()]);
    ++contactRows;
    if (!collided) {
      collided = true;
      std::optional<Collision> overlap = monitor->firstCollision(q);
      if (!overlap) overlap = Collision{};  // collidesAt and firstCollision agree; never taken
      const double t = k * run.dt;
      outcome.step = k;
      outcome.time = t;
      outcome.message = "collision at step " + std::to_string(k) + " (t = " + number(t) + " s): link " +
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
  if (progress) progress(out.steps, out.steps);
  return out;
}

}  // namespace posturelab
